// libFuzzer target for the record parser (built with clang -fsanitize=fuzzer,address,
// undefined when clang is found; see tests/tracker/CMakeLists.txt). Byte 0 picks the
// layout, byte 1 the chunk size; the rest is the line. Checked on every input:
//  * no crash, no undefined behaviour, no unbounded buffer (ASan/UBSan);
//  * every record yielded is plausible: finite, an accepted station and status, a unit
//    quaternion, positions within the device's range;
//  * feeding in chunks yields exactly the records that feeding all at once does;
//  * records x length never exceeds the bytes fed.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <vector>

#include "tracker/record_layout.hpp"
#include "tracker/tracker.hpp"

using namespace pourlab::tracker;

namespace {

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

RecordFormat pick(std::uint8_t b) {
  RecordFormat f;
  switch (b % 6) {
    case 0: f = euler_ascii(); break;
    case 1: f = quaternion_ascii(); break;
    case 2: f = quaternion_binary(); break;
    case 3: f = quaternion_ascii(); f.items = {2, 5, 6, 7, 1}; break;
    case 4: f = quaternion_ascii(); f.items = {2, 4, 11, 0}; break;
    default: f = euler_ascii(); f.units = Units::inches; break;
  }
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const RecordFormat format = pick(data[0]);
  const std::size_t chunk = 1 + data[1] % 64;
  data += 2;
  size -= 2;

  RecordParser whole(format);
  whole.push(data, size);
  std::vector<Record> a;
  while (auto r = whole.next()) a.push_back(*r);

  RecordParser pieces(format);
  std::vector<Record> b;
  for (std::size_t i = 0; i < size; i += chunk) {
    pieces.push(data + i, std::min(chunk, size - i));
    while (auto r = pieces.next()) b.push_back(*r);
  }

  check(a.size() == b.size(), "chunked feeding changed the number of records");
  check(a.size() * record_length(format) <= size, "more records than bytes allow");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Record& r = a[i];
    check(r.position == b[i].position && r.quaternion == b[i].quaternion, "chunked feeding changed a record");
    check(format.stations.find(static_cast<char>('0' + r.station)) != std::string::npos, "bad station");
    check(r.status == ' ' || r.status == '@' || r.status == '*', "bad status");
    double n2 = 0;
    for (double q : r.quaternion) {
      check(std::isfinite(q), "non-finite quaternion");
      n2 += q * q;
    }
    check(std::abs(n2 - 1.0) < 1e-9, "quaternion not normalised");
    check(r.quaternion[0] >= 0, "quaternion sign not canonical");
    for (double p : r.position) check(std::isfinite(p) && std::abs(p) <= kMaxPositionCm, "bad position");
  }
  return 0;
}
