# What every part shares: errors, hashing, progress, frame pacing, strict numbers, quoting, UTF-8 decoding, safe file
# reading and writing, digests. Depends on nothing of the project; every header is public.
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
add_library(pourlab_core STATIC
  digest.cpp
  file_io.cpp
  frame_pacer.cpp
  strict_number.cpp
  text_quote.cpp
  utf8.cpp
)
pourlab_part_headers(pourlab_core PUBLIC
  angles.hpp
  digest.hpp
  errors.hpp
  file_io.hpp
  frame_pacer.hpp
  hash.hpp
  progress.hpp
  random.hpp
  strict_number.hpp
  text_quote.hpp
  utf8.hpp
)
target_link_libraries(pourlab_core PRIVATE OpenSSL::Crypto)
