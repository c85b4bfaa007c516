#pragma once
// Private to engine/tracker: writing records the way the device does. The simulator sends
// what this makes; the parser's tests and benchmarks feed it back.
#include <Eigen/Core>

#include <string>

#include "tracker/fake_isotrak.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

/// One record of `format` for `pose`, byte for byte as the device sends it (ASCII fields
/// printed "%7.2f"/"%7.4f" and clamped to 7 characters; binary per docs/tracker.md, "The parser").
std::string encode_record(const RecordFormat& format, int station, char status,
                          const DevicePose& pose);

}  // namespace pourlab::tracker
