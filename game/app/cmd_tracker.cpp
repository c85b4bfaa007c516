// `pourlab tracker PORT`: prints the valid records of the ISOTRAK II (a serial PORT) or of
// opentrack's UDP output (PORT = opentrack[:UDP]) as they arrive -- to check the device, the
// cable or network and the settings before playing. Exits 0 after --count records, 1
// (saying why: nothing there, a dead line, or garbage = wrong baud, format or sender) when
// no valid record has come for 3 s. --latency measures the line instead of printing.
#include <algorithm>
#include <chrono>
#include <limits>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "app/support_tracker.hpp"
#include "core/errors.hpp"
#include "tracker/opentrack.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::app {
namespace {

struct TrackerArgs {
  std::string port;
  int baud = 19200;
  std::string format = "ascii";
  bool euler = false;
  bool polled = false;
  bool flow_control = false;
  int station = 1;
  long count = 0;
  double silence = 3.0;
  double reinit_wait = 15.0;
  bool json = false;
  bool latency = false;
};

constexpr const char* kHelp =
    "Prints one line per valid record: t (s since start), station, position (x, y, z in cm) and\n"
    "quaternion (w, x, y, z), both in the tracker's own frame (source frame, +z down). With\n"
    "--json one object per line: {\"t\", \"station\", \"position\", \"quaternion\"}.\n"
    "Exit 0 after --count records (0: run until interrupted); 1 when no valid record comes for\n"
    "--silence seconds, with what it looks like: nothing there (no port), a dead line (no\n"
    "byte), or garbage (bytes but no record: wrong --baud or --format); 2 for bad arguments.\n"
    "PORT opentrack[:UDP] (default 4242) listens for opentrack's \"UDP over network\" output\n"
    "(add ,bind=127.0.0.1 to take datagrams from this machine only); the serial options do not apply.\n"
    "--latency: takes --count records (default 300) and prints the line's latency: the record's\n"
    "time on the wire, the spacing of arrivals, and the mean age of the newest record at a frame.\n"
    "No tracker at hand? tools/fake-isotrak prints the port of a simulated one; tools/fake-opentrack\n"
    "sends opentrack datagrams.";

tracker::TrackerConfig config_of(const TrackerArgs& a) {
  tracker::TrackerConfig c;
  c.port = a.port;
  c.baud = a.baud;
  c.flow_control = a.flow_control;
  if (a.format == "binary") {
    if (a.euler) throw InputError("tracker: --euler needs --format ascii (binary records carry a quaternion)");
    c.format = tracker::quaternion_binary();
  } else {
    c.format = a.euler ? tracker::euler_ascii() : tracker::quaternion_ascii();
  }
  c.continuous = !a.polled;
  c.station = a.station;
  if (!(a.reinit_wait >= 0 && a.reinit_wait < 600)) throw InputError("tracker: --reinit-wait must be in [0, 600) seconds");
  c.reinit_wait = std::chrono::milliseconds(static_cast<long>(a.reinit_wait * 1000));
  return c;
}

void print(const tracker::Sample& s, tracker::Clock::time_point t0, bool json) {
  const double t = std::chrono::duration<double>(s.arrival - t0).count();
  const auto& r = s.record;
  if (json) {
    nlohmann::json j;
    j["t"] = t;
    j["station"] = r.station;
    j["position"] = {r.position[0], r.position[1], r.position[2]};
    j["quaternion"] = {r.quaternion[0], r.quaternion[1], r.quaternion[2], r.quaternion[3]};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%9.3f s  station %d  position %8.2f %8.2f %8.2f cm  quaternion %7.4f %7.4f %7.4f %7.4f", t,
                r.station, r.position[0], r.position[1], r.position[2], r.quaternion[0], r.quaternion[1],
                r.quaternion[2], r.quaternion[3]);
    if (r.has_euler) std::printf("  az el roll %7.2f %7.2f %7.2f deg", r.euler_deg[0], r.euler_deg[1], r.euler_deg[2]);
    std::printf("\n");
  }
  std::fflush(stdout);
}

/// The line's latency from the arrival times of `samples` (docs/tracker.md, "Latency").
int print_latency(const std::vector<tracker::Sample>& samples, double transfer, bool json) {
  std::vector<double> gaps;
  for (std::size_t i = 1; i < samples.size(); ++i)
    gaps.push_back(std::chrono::duration<double>(samples[i].arrival - samples[i - 1].arrival).count());
  if (gaps.empty()) {
    std::fprintf(stderr, "pourlab tracker: --latency needs at least two records\n");
    return 1;
  }
  double sum = 0, sum2 = 0;
  for (double g : gaps) {
    sum += g;
    sum2 += g * g;
  }
  std::sort(gaps.begin(), gaps.end());
  const double mean = sum / static_cast<double>(gaps.size());
  const double p95 = gaps[std::min(gaps.size() - 1, gaps.size() * 95 / 100)];
  // A frame falls anywhere between two arrivals: the newest record is then on average
  // E[g^2] / (2 E[g]) old (the inspection paradox), plus its time on the wire.
  const double mean_age = sum2 / (2 * sum);
  const double latency = transfer + mean_age;
  if (json) {
    nlohmann::json j;
    j["records"] = samples.size();
    j["rate_hz"] = 1.0 / mean;
    j["transfer_ms"] = transfer * 1e3;
    j["interval_ms"] = {{"mean", mean * 1e3}, {"p95", p95 * 1e3}, {"max", gaps.back() * 1e3}};
    j["mean_age_ms"] = mean_age * 1e3;
    j["latency_ms"] = latency * 1e3;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("records      %zu at %.1f Hz\n", samples.size(), 1.0 / mean);
    std::printf("on the wire  %.2f ms a record\n", transfer * 1e3);
    std::printf("interval     mean %.2f ms, p95 %.2f ms, max %.2f ms\n", mean * 1e3, p95 * 1e3, gaps.back() * 1e3);
    std::printf("latency      %.2f ms: the newest record's mean age at a frame, %.2f ms, plus its time on the wire\n",
                latency * 1e3, mean_age * 1e3);
  }
  return 0;
}

int run_tracker(const TrackerArgs& a) {
  if (!(a.silence > 0 && a.silence < 3600)) throw InputError("tracker: --silence must be in (0, 3600) seconds");
  const auto t0 = tracker::Clock::now();
  OpenedTracker opened = open_tracker(a.port, tracker::is_opentrack_spec(a.port) ? tracker::TrackerConfig{} : config_of(a), 4096);
  tracker::PoseSource* device = opened.device.get();
  const auto silence = std::chrono::duration<double>(a.silence);
  auto last_valid = t0;
  tracker::TrackerStatus at_last_valid = device->status();
  long printed = 0;
  const long wanted = a.count > 0 ? a.count : (a.latency ? 300 : 0);
  std::vector<tracker::Sample> samples, kept;
  while (true) {
    samples.clear();
    if (device->take_all(samples) > 0) {
      for (const auto& s : samples) {
        if (a.latency)
          kept.push_back(s);
        else
          print(s, t0, a.json);
        if (wanted > 0 && ++printed >= wanted)
          return a.latency ? print_latency(kept, device->transfer_seconds(), a.json) : 0;
      }
      last_valid = tracker::Clock::now();
      at_last_valid = device->status();
    } else if (tracker::Clock::now() - last_valid >= silence) {
      const tracker::Silence why = opened.diagnose(at_last_valid, a.silence);
      if (a.json) {
        nlohmann::json j;
        j["error"] = why.kind;
        j["message"] = why.message;
        std::printf("%s\n", j.dump().c_str());
      }
      std::fprintf(stderr, "pourlab tracker: %s\n", why.message.c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

void register_tracker(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<TrackerArgs>();
  CLI::App* cmd = app.add_subcommand("tracker", "print the records of a Polhemus ISOTRAK II on a serial port, or of opentrack's UDP output");
  cmd->footer(kHelp);
  cmd->add_option("PORT", args->port, "serial port, e.g. /dev/ttyUSB0, or opentrack[:UDP][,bind=ADDR]")->required();
  add_whole_option(*cmd, "--baud", args->baud, "baud rate (the device's switches: 19200 or 115200)", 1, std::numeric_limits<int>::max());
  cmd->add_option("--format", args->format, "record encoding")->check(CLI::IsMember({"ascii", "binary"}))->capture_default_str();
  cmd->add_flag("--euler", args->euler, "ASCII position + Euler angles (output list 2,4,1) instead of the quaternion");
  cmd->add_flag("--polled", args->polled, "ask for each record (P) instead of continuous output");
  cmd->add_flag("--flow-control", args->flow_control, "hardware RTS/CTS flow control");
  add_whole_option(*cmd, "--station", args->station, "receiver to show (1, 2; 0 = any)", 0, 99);
  add_whole_option(*cmd, "--count", args->count, "exit 0 after this many records (0: until interrupted)", 0,
                   std::numeric_limits<long>::max());
  add_number_option(*cmd, "--silence", args->silence, "seconds without a valid record before giving up", 0, 3600);
  add_number_option(*cmd, "--reinit-wait", args->reinit_wait, "seconds to wait after re-initialising (Ctrl-Y)", 0, 600);
  cmd->add_flag("--json", args->json, "one JSON object per record");
  cmd->add_flag("--latency", args->latency, "measure the line's latency over --count records (default 300) instead");
  cmd->callback([args, &selected] { selected.run = [args] { return run_tracker(*args); }; });
}

}  // namespace pourlab::app
