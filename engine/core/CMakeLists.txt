# What every part shares: errors, hashing, progress, strict numbers, quoting, safe file
# reading and writing, digests. Depends on nothing of the project.
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
add_library(pourlab_core STATIC
  digest.cpp
  file_io.cpp
  strict_number.cpp
  text_quote.cpp
)
target_include_directories(pourlab_core PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(pourlab_core PRIVATE OpenSSL::Crypto)
