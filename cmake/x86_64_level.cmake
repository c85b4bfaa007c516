# The x86-64 level the code is compiled for: POURLAB_X86_64_LEVEL = auto (default), baseline
# or v3. "auto" takes x86-64-v3 (AVX2, FMA, BMI2: Haswell and Zen on) when the compiler
# accepts it and the machine that builds has it, as a game built where it is played does;
# "baseline" makes a binary for any x86-64 (a package, or a build copied to other machines),
# and is what "auto" gives when cross-compiling (the building machine says nothing then).
#
# Results do not depend on the level: -ffp-contract=off (top CMakeLists.txt) keeps every
# a * b + c two roundings, so the same IEEE operations run in the same order and the state
# hashes, and so the replay suite, are the same at both levels (docs/liquid.md, "Determinism"). Only
# speed does: the wider vectors and three-operand forms make the `rain` step 5-10 % faster
# (docs/liquid.md).
set(POURLAB_X86_64_LEVEL auto CACHE STRING "x86-64 level to compile for: auto, baseline or v3")
set_property(CACHE POURLAB_X86_64_LEVEL PROPERTY STRINGS auto baseline v3)

set(pourlab_x86_64_v3 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=x86-64-v3 POURLAB_COMPILER_HAS_X86_64_V3)
  if(POURLAB_X86_64_LEVEL STREQUAL "v3")
    if(NOT POURLAB_COMPILER_HAS_X86_64_V3)
      message(FATAL_ERROR "POURLAB_X86_64_LEVEL=v3: the compiler does not take -march=x86-64-v3")
    endif()
    set(pourlab_x86_64_v3 ON)
  elseif(POURLAB_X86_64_LEVEL STREQUAL "auto" AND POURLAB_COMPILER_HAS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
    # Does this machine run v3 code? Asked of the CPU by a program built at the baseline.
    set(probe ${CMAKE_BINARY_DIR}/CMakeFiles/pourlab_x86_64_v3.cpp)
    file(WRITE ${probe} [=[
int main() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2") &&
                 __builtin_cpu_supports("movbe") && __builtin_cpu_supports("f16c") ? 0 : 1;
}
]=])
    try_run(pourlab_v3_runs pourlab_v3_compiles ${CMAKE_BINARY_DIR}/CMakeFiles/pourlab_x86_64_v3 ${probe})
    if(pourlab_v3_compiles AND pourlab_v3_runs EQUAL 0)
      set(pourlab_x86_64_v3 ON)
    endif()
  elseif(NOT POURLAB_X86_64_LEVEL MATCHES "^(auto|baseline)$")
    message(FATAL_ERROR "POURLAB_X86_64_LEVEL=${POURLAB_X86_64_LEVEL}: must be auto, baseline or v3")
  endif()
endif()

if(pourlab_x86_64_v3)
  add_compile_options(-march=x86-64-v3)
  message(STATUS "pourlab: compiling for x86-64-v3 (POURLAB_X86_64_LEVEL=${POURLAB_X86_64_LEVEL})")
else()
  message(STATUS "pourlab: compiling for the baseline of the target (POURLAB_X86_64_LEVEL=${POURLAB_X86_64_LEVEL})")
endif()
