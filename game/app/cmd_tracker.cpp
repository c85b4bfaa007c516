// `pourlab tracker PORT`: prints the ISOTRAK II's valid records as they arrive -- to check
// the device, the cable and the settings before playing. Exits 0 after --count records, 1
// (saying why: nothing there, a dead line, or garbage = wrong baud or format) when no
// valid record has come for 3 s.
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
#include "core/errors.hpp"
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
};

constexpr const char* kHelp =
    "Prints one line per valid record: t (s since start), station, position (x, y, z in cm) and\n"
    "quaternion (w, x, y, z), both in the tracker's own frame (source frame, +z down). With\n"
    "--json one object per line: {\"t\", \"station\", \"position\", \"quaternion\"}.\n"
    "Exit 0 after --count records (0: run until interrupted); 1 when no valid record comes for\n"
    "--silence seconds, with what it looks like: nothing there (no port), a dead line (no\n"
    "byte), or garbage (bytes but no record: wrong --baud or --format); 2 for bad arguments.\n"
    "No tracker at hand? tools/fake-isotrak prints the port of a simulated one.";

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
  if (!(a.silence > 0 && a.silence < 3600)) throw InputError("tracker: --silence must be in (0, 3600) seconds");
  if (!(a.reinit_wait >= 0 && a.reinit_wait < 600)) throw InputError("tracker: --reinit-wait must be in [0, 600) seconds");
  c.reinit_wait = std::chrono::milliseconds(static_cast<long>(a.reinit_wait * 1000));
  c.queue_capacity = 4096;
  tracker::validate(c);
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

int run_tracker(const TrackerArgs& a) {
  const tracker::TrackerConfig config = config_of(a);
  const auto t0 = tracker::Clock::now();
  tracker::Tracker device(config);
  const auto silence = std::chrono::duration<double>(a.silence);
  auto last_valid = t0;
  tracker::TrackerStatus at_last_valid = device.status();
  long printed = 0;
  std::vector<tracker::Sample> samples;
  while (true) {
    samples.clear();
    if (device.take_all(samples) > 0) {
      for (const auto& s : samples) {
        print(s, t0, a.json);
        if (a.count > 0 && ++printed >= a.count) return 0;
      }
      last_valid = tracker::Clock::now();
      at_last_valid = device.status();
    } else if (tracker::Clock::now() - last_valid >= silence) {
      const tracker::Silence why = tracker::diagnose_silence(config, at_last_valid, device.status(), a.silence);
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
  CLI::App* cmd = app.add_subcommand("tracker", "print the records of a Polhemus ISOTRAK II on a serial port");
  cmd->footer(kHelp);
  cmd->add_option("PORT", args->port, "serial port, e.g. /dev/ttyUSB0")->required();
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
  cmd->callback([args, &selected] { selected.run = [args] { return run_tracker(*args); }; });
}

}  // namespace pourlab::app
