// The `?` overlay's lines (view.hpp, controls_help): what each input's hand does, then the
// keys every screen shares. A tab splits a line into its key and what it does (the renderer
// draws them as two columns). The mouse and gamepad figures are window_input.hpp's gains.
#include <string>
#include <vector>

#include "view/view.hpp"

namespace pourlab::view {

std::vector<std::string> controls_help(const std::string& kind) {
  std::vector<std::string> out;
  if (kind == "mouse") {
    out = {"Controls: mouse",
           "left-drag\tmove the cup over the bench (0.05 cm per pixel)",
           "wheel, PageUp/PageDown\traise and lower it (0.5 cm per notch)",
           "right-drag, arrow keys\ttilt it to pour (left/right: sideways, up/down: to and fro)",
           "l\tstand it level again"};
  } else if (kind == "gamepad") {
    out = {"Controls: gamepad",
           "left stick\tmove the cup (20 cm/s at full deflection)",
           "right stick\ttilt it to pour",
           "triggers\traise and lower it",
           "A\tstand it level again; on a screen: go on",
           "Start / Back / B\tpause / start again / esc"};
  } else if (kind == "tracker" || kind == "opentrack") {
    out = {"Controls: " + kind,
           "the real cup\tthe cup on screen follows it",
           "c\tcalibrate: hold it level, then on two marks",
           "a lost tracker\tpauses the exercise until it is back"};
  } else if (kind == "demo") {
    out = {"Controls: demo",
           "the cup\tthe exercise's own demonstration moves it: watch",
           "to play yourself\tpourlab play TASK --input mouse (or gamepad, tracker:PORT)"};
  } else if (kind == "replay") {
    out = {"Controls: replay", "the cup\ta recorded session moves it: watch"};
  } else {
    out = {"Controls"};
  }
  out.insert(out.end(), {"",
                         "space\tpause and go on",
                         "r\tstart the exercise again",
                         "esc\tstop it and see the result",
                         "?\tshow or hide this help",
                         "F3\tdeveloper figures (frame times, steps, the ledger)"});
  return out;
}

}  // namespace pourlab::view
