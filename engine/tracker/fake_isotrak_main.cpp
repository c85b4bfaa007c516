// fake-isotrak: the ISOTRAK II simulator as a program. Prints the pseudo terminal's path
// (alone, on stdout) and runs until interrupted or --seconds pass, so a developer with no
// tracker can run `pourlab tracker $(...)` or play with the "real" cup.
#include <CLI/CLI.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <thread>

#include "core/errors.hpp"
#include "tracker/fake_isotrak.hpp"

int main(int argc, char** argv) {
  using namespace pourlab::tracker;
  CLI::App app{"fake-isotrak: a Polhemus ISOTRAK II simulator on a pseudo terminal.\n"
               "Prints the port to open, answers the commands, streams a pose path, and injects\n"
               "the trouble a real line has. Probabilities are per record.",
               "fake-isotrak"};
  FakeIsotrakConfig c;
  double seconds = 0;
  long reinit_ms = 3000, dead_for_ms = -1;
  app.add_option("--baud", c.baud, "the device's baud rate; a line set to another reads garbage")->capture_default_str();
  app.add_option("--rate", c.rate_hz, "records per second per station")->capture_default_str();
  app.add_option("--stations", c.stations, "receivers streaming (1 or 2)")->capture_default_str();
  app.add_flag("--streaming", c.streaming_at_start, "continuous output already on at start (and after Ctrl-Y)");
  app.add_flag("--wedged", c.wedged, "ignore S until re-initialised with Ctrl-Y");
  app.add_option("--reinit-ms", reinit_ms, "silence after Ctrl-Y (ms)")->capture_default_str();
  app.add_option("--motion", c.motion_file, "pose path: one 'x y z az el roll' (cm, degrees) per record, looped");
  app.add_option("--garbage", c.noise.garbage, "probability of random bytes before a record");
  app.add_option("--truncate", c.noise.truncate, "probability of a record cut short");
  app.add_option("--bad-station", c.noise.bad_station, "probability of a record from station 7");
  app.add_option("--corrupt", c.noise.corrupt, "probability of a damaged byte in a record");
  app.add_option("--jitter", c.noise.jitter_cm, "position noise, sigma in cm");
  app.add_option("--jitter-deg", c.noise.jitter_deg, "angle noise, sigma in degrees");
  app.add_flag("--wrong-baud", c.wrong_baud, "send only garbage, as a line at the wrong baud rate does");
  app.add_option("--dead-after", c.dead_after, "the line dies after this many records");
  app.add_option("--dead-for-ms", dead_for_ms, "... and comes back after this long (ms)");
  app.add_option("--seconds", seconds, "quit after this long (0: run until interrupted)");
  app.add_option("--seed", c.seed, "seed of the noise")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  c.reinit_time = std::chrono::milliseconds(reinit_ms);
  c.dead_for = std::chrono::milliseconds(dead_for_ms);

  // Wait for SIGINT/SIGTERM synchronously (no handler, no global flag).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    FakeIsotrak device(c);
    std::printf("%s\n", device.path().c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "fake-isotrak: ISOTRAK II at %d baud on %s (Ctrl-C to stop)\n", c.baud, device.path().c_str());
    timespec wait{0, 200 * 1000 * 1000};
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (seconds <= 0 || std::chrono::steady_clock::now() < end)
      if (sigtimedwait(&signals, nullptr, &wait) > 0) break;
    const FakeIsotrakStats s = device.stats();
    std::fprintf(stderr, "fake-isotrak: sent %ld records, answered %ld polls and %ld status requests\n", s.records,
                 s.polls, s.status_replies);
  } catch (const pourlab::InputError& e) {
    std::fprintf(stderr, "fake-isotrak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake-isotrak: %s\n", e.what());
    return 1;
  }
  return 0;
}
