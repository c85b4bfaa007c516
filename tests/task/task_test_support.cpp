#include "task_test_support.hpp"

#include <fstream>
#include <random>

#include "script/script_error.hpp"

namespace pourlab::task::testing {

std::filesystem::path scripts_dir() { return std::filesystem::path(POURLAB_SOURCE_ROOT) / "scripts"; }

std::filesystem::path write_task(const std::string& name, const std::string& source) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pourlab_task_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".lua");
  std::ofstream(path) << source;
  return path;
}

std::unique_ptr<Session> make_session(const std::string& name, const std::string& source) {
  SessionOptions o;
  o.task = write_task(name, source);
  o.scripts_dir = scripts_dir();
  auto s = std::make_unique<Session>(o);
  if (s->has_demo()) s->set_input(s->demo_input());
  return s;
}

std::optional<std::string> error_of(const std::string& name, const std::string& source, double seconds) {
  try {
    auto s = make_session(name, source);
    s->run_steps(static_cast<int>(seconds * 120));
    s->score();
    return std::nullopt;
  } catch (const script::ScriptError& e) {
    return std::string(e.what());
  }
}

const char* const kBusySetup = R"(
  scene:settings { kill_height = -20, floor = -5 }
  scene:add_vessel { name = "cup", shape = "cylinder:r=2,h=2", position = { 0, 0, 0 } }
  scene:add_tap { name = "over cup", position = { 0, 6, 0 }, rate = 200 }
  scene:add_tap { name = "over floor", position = { 40, 6, 0 }, rate = 50 }
  scene:add_vessel { name = "pot", shape = "cylinder:r=10,h=10", position = { -30, 30, 0 },
                     contents = { water = 2000 } }
  scene:add_vessel { name = "ladle", shape = "hemisphere:r=3,wall=0.2", position = { -30, 30, 0 }, held = true }
)";

}  // namespace pourlab::task::testing
