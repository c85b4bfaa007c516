#pragma once
// A 64-bit hash of a sequence of values (FNV-1a over their bytes). The world's state hash
// and the replay checksums use it: same bytes, same hash, on every platform we build for
// (little-endian, IEEE 754 doubles). Hash -0.0 and +0.0 alike so that a sign of zero that
// means nothing does not break a replay.
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>

namespace pourlab {

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ULL;
    }
  }
  void add(double x) {
    if (x == 0.0) x = 0.0;  // fold -0.0 into +0.0
    bytes(&x, sizeof x);
  }
  void add(float x) { add(static_cast<double>(x)); }
  template <class T>
    requires std::is_integral_v<T>
  void add(T x) {
    const auto v = static_cast<std::uint64_t>(x);
    bytes(&v, sizeof v);
  }
  void add(std::string_view s) {
    add(s.size());
    bytes(s.data(), s.size());
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

/// Plain FNV-1a 64 of a byte string (no length prefix): a task file's hash and a replay
/// block's checksum, as replays store them.
inline std::uint64_t hash_bytes(std::string_view bytes) {
  Hasher h;
  h.bytes(bytes.data(), bytes.size());
  return h.value();
}

}  // namespace pourlab
