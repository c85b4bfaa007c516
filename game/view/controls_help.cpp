// The `?` overlay's lines (view.hpp, controls_help): what each input's hand does, then the
// keys every screen shares. A tab splits a line into its key and what it does (the renderer
// draws them as two columns). The mouse and gamepad figures are window_input.hpp's gains.
#include <string>
#include <vector>

#include "view/view.hpp"

namespace pourlab::view {

namespace {

// The bindings of the task's controls (window_input.hpp): the n-th analog one and the n-th
// button, by the declared order.
void task_control_lines(const std::string& kind, const std::vector<task::ControlDecl>& controls,
                        std::vector<std::string>& out) {
  static const char* analog_mouse[] = {"] / [ (shift: faster), ctrl+wheel", "' / ; (shift: faster), shift+wheel"};
  static const char* analog_pad[] = {"right trigger (or ] / [)", "left trigger (or ' / ;)"};
  static const char* button_mouse[] = {"b, middle button", "n", "m"};
  static const char* button_pad[] = {"X (or b)", "Y (or n)", "d-pad right (or m)"};
  std::size_t analog = 0, button = 0;
  for (const auto& c : controls) {
    if (kind == "demo" || kind == "replay") {
      out.push_back(c.name + "\tturned by the " + kind);
    } else if (c.button && button < 3) {
      out.push_back(std::string(kind == "gamepad" ? button_pad[button] : button_mouse[button]) + "\thold: " + c.name);
      ++button;
    } else if (!c.button && analog < 2) {
      out.push_back(std::string(kind == "gamepad" ? analog_pad[analog] : analog_mouse[analog]) + "\topen / close: " +
                    c.name + " (0.02 a press)");
      ++analog;
    }
  }
  if (kind == "gamepad" && analog > 0)
    out.push_back("shoulder buttons\traise and lower the cup (the triggers turn the controls above)");
}

}  // namespace

std::vector<std::string> controls_help(const std::string& kind, const std::vector<task::ControlDecl>& task_controls) {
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
  if (kind != "tracker") task_control_lines(kind, task_controls, out);
  out.insert(out.end(), {"",
                         "space\tpause and go on",
                         "r\tstart the exercise again",
                         "esc\tstop it and see the result",
                         "?\tshow or hide this help",
                         "F3\tdeveloper figures (frame times, steps, the ledger)"});
  return out;
}

}  // namespace pourlab::view
