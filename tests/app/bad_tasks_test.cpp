// Every bad-input case of issue 4 through `pourlab check`: exit 2, one line on stderr that
// starts with file:line (when there is a line) and says what is wrong, within 2 s, never a
// crash.
#include <gtest/gtest.h>

#include "run_command.hpp"

namespace pourlab {
namespace {

struct BadTask {
  const char* name;
  const char* body;      // Lua placed in setup (or the whole file when whole_file)
  const char* expected;  // part of the message
  int line;              // expected line (0: the message names only the file)
  bool whole_file = false;
};

// Lines 1-2 are the header; the body starts on line 3.
std::string source_for(const BadTask& t) {
  if (t.whole_file) return t.body;
  return std::string("local task = { title = 't', brief = 'b', time_limit = 2 }\n"
                     "function task.setup(scene)\n") +
         t.body +
         "\nend\n"
         "function task.score(scene) return { score = 0, passed = false } end\n"
         "return task\n";
}

class BadTaskCheck : public ::testing::TestWithParam<BadTask> {};

TEST_P(BadTaskCheck, ExitsTwoWithFileLineMessage) {
  const BadTask& t = GetParam();
  const auto path = testing::write_temp_task(t.name, source_for(t));
  const auto r = testing::run_pourlab({"check", path});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_LT(r.seconds, 2.0);
  const std::string where = t.line > 0 ? path + ":" + std::to_string(t.line) + ":" : path + ":";
  EXPECT_EQ(r.err.rfind(where, 0), 0u) << "stderr should start with " << where << ": " << r.err;
  EXPECT_NE(r.err.find(t.expected), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

const BadTask kBadTasks[] = {
    {"syntax", "local x = = 1", "", 3},
    {"returns_nothing", "local task = { title = 't' }\n", "returned nothing", 0, true},
    {"runtime_setup", "error('no scene today')", "no scene today", 3},
    {"unknown_shape", "scene:add_vessel { name = 'a', shape = 'teapot:r=3' }", "shape", 3},
    {"wrong_type", "scene:add_vessel('cup')", "scene:add_vessel: argument 2 'vessel'", 3},
    {"score_range",
     "local task = { title = 't', brief = 'b', time_limit = 2 }\nfunction task.setup(scene) end\n"
     "function task.score(scene) return { score = 101, passed = true } end\nreturn task\n",
     "between 0 and 100", 3, true},
    {"endless_loop", "while true do end", "budget", 3},
    {"memory_bomb", "local t = {} for i = 1, 1e9 do t[i] = {i, i, i, i} end", "memory", 3},
    {"backtracking", "string.find(string.rep('a', 30000), '(.-)(.-)(.-)(.-)b')", "pattern", 3},
    {"io", "io.open('/etc/passwd')", "io", 3},
    {"os", "os.execute('true')", "os", 3},
    {"require", "require('os')", "require", 3},
    {"require_path", "require('../../etc/passwd')", "require", 3},
    {"dofile", "dofile('/etc/passwd')", "dofile", 3},
    {"bytecode", "assert(load(string.char(27) .. 'LuaT'))", "", 3},
    // Issue 23, finding 2: every trick for naming a file outside the task's folder and
    // assets/ meets the one path rule (game/script/sandbox_path.hpp).
    {"mesh_colon_trick", "scene:add_vessel { name = 'a', shape = '/sys/devices/pci0000:00/../../../etc/passwd' }",
     "holds ':'", 3},
    {"mesh_scheme", "scene:add_vessel { name = 'a', shape = 'file:///etc/passwd.obj' }", "holds ':'", 3},
    {"mesh_absolute", "scene:add_vessel { name = 'a', shape = '/etc/passwd.obj' }", "is absolute", 3},
    {"mesh_dotdot", "scene:add_vessel { name = 'a', shape = 'meshes/../../../etc/passwd.obj' }", "holds '..'", 3},
    {"mesh_nul", "scene:add_vessel { name = 'a', shape = 'meshes/cup64.obj\\0/../../x.obj' }", "NUL", 3},
    {"mesh_long", "scene:add_vessel { name = 'a', shape = string.rep('a/', 50000) .. 'x.obj' }", "over the limit of 255", 3},
    // Finding 3: limits a task cannot pass, at the line that passes them.
    {"kill_height", "scene:settings { kill_height = -1e300 }", "field 'kill_height' must be between -1000 and 1000", 3},
    {"time_limit",
     "local task = { title = 't', brief = 'b', time_limit = 1e6 }\nfunction task.setup(scene) end\n"
     "function task.score(scene) return { score = 0, passed = false } end\nreturn task\n",
     "over the limit of 3600 s", 0, true},
    {"particles_in_flight",
     "scene:settings { particles_per_cc = 1000 }\nscene:add_tap { name = 'flood', position = {0, 50, 0}, rate = 100000 }",
     "tap 'flood' would make more than 2000000 particles in flight", 4},
};

INSTANTIATE_TEST_SUITE_P(Issue4, BadTaskCheck, ::testing::ValuesIn(kBadTasks),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace pourlab
