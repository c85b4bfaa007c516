# Warnings and sanitizers for every target of the project.
#
# -Wshadow and -Wconversion on top of -Wall -Wextra: a shadowed name and an int or double
# silently narrowed to float are the two mistakes that have cost time here. -Wconversion
# in GCC's C++ mode leaves signed/unsigned alone (-Wsign-conversion, off: it would flag every
# size_t index and pays nothing). POURLAB_WERROR (ON in CI: .ci/run, and tools/test and
# tools/test-baseline when CI=true) makes any warning fail the build, so none accumulate.
option(POURLAB_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
add_compile_options(-Wall -Wextra -Wshadow -Wconversion)
if(POURLAB_WERROR)
  add_compile_options(-Werror)
endif()

# POURLAB_SANITIZE=ON: AddressSanitizer (with its leak checker) and UndefinedBehaviorSanitizer
# in every compile and link; any report aborts the test that caused it. .ci/run builds
# build-asan/ with it and runs the unit tests and the replay suite there. Same optimisation
# as the default build, so the replays' recorded hashes must come out the same.
option(POURLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(POURLAB_SANITIZE)
  set(pourlab_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${pourlab_sanitize_flags} -g)
  add_link_options(${pourlab_sanitize_flags})
endif()
