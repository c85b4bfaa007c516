// Issue 23 through the command line, findings 1-5 and 10: a bad mesh is a message wherever
// it comes from (pourlab vessel, sim --set shape=, a task), endless and blocking files are
// refused without reading, a task's mesh stays inside its folder and assets/, the engine's
// limits hold with a message naming the line, 10,000 vessels check in seconds, and the pour
// scene's default fill fits its vessel.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace fs = std::filesystem;

namespace pourlab {
namespace {

const std::string kStrict = std::string(POURLAB_SOURCE_ROOT) + "/tests/geometry/data/strict";

bool one_line(const std::string& s) { return !s.empty() && std::count(s.begin(), s.end(), '\n') == 1 && s.back() == '\n'; }

// A bad input: exit 2, one line saying `says`, quickly, never a crash.
void expect_refused(const std::vector<std::string>& args, const std::string& says, double seconds = 2.0) {
  const auto r = testing::run_pourlab(args);
  EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args[1] << ": " << r.out << r.err;
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, seconds) << args[1];
}

// A task whose setup is `body` (line 3 on), in a fresh folder of its own.
std::string task_with(const std::string& name, const std::string& body) {
  return testing::write_temp_task(name, "local task = { title = 't', brief = 'b', time_limit = 2 }\n"
                                        "function task.setup(scene)\n" +
                                            body +
                                            "\nend\n"
                                            "function task.score(scene) return { score = 0, passed = false } end\n"
                                            "return task\n");
}

struct Fifo {
  fs::path path;
  explicit Fifo(const fs::path& p) : path(p) { EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0); }
  ~Fifo() { fs::remove(path); }
};

}  // namespace

TEST(HardenedInputs, BadObjIndicesAreMessagesThroughEveryCommand) {
  for (const char* file : {"index_past.obj", "index_negative.obj"}) {
    const std::string mesh = kStrict + "/" + file;
    expect_refused({"vessel", mesh}, mesh + ":5: vertex index");
    expect_refused({"sim", "pour", "--set", "shape=" + mesh, "--steps", "1"}, mesh + ":5: vertex index");
    // A task's mesh beside it, in its own folder.
    const std::string task = task_with("obj_index", "scene:add_vessel { name = 'a', shape = 'bad.obj' }");
    fs::copy_file(mesh, fs::path(task).parent_path() / "bad.obj");
    expect_refused({"check", task}, ":5: vertex index");
  }
  expect_refused({"vessel", kStrict + "/comma.obj"}, "'2,5' is not a finite number");
}

TEST(HardenedInputs, EndlessAndBlockingFilesAreRefusedWithoutReading) {
  expect_refused({"check", "/dev/zero"}, "not a regular file");
  expect_refused({"vessel", "/dev/zero"}, "not a regular file");
  const fs::path dir = fs::path(task_with("fifo_holder", "")).parent_path();
  const Fifo task(dir / "blocking.lua"), mesh(dir / "blocking.obj");
  expect_refused({"check", task.path.string()}, "a FIFO");
  expect_refused({"vessel", mesh.path.string()}, "a FIFO");
  const std::string uses_fifo = task_with("fifo_mesh", "scene:add_vessel { name = 'a', shape = 'blocking.obj' }");
  const Fifo beside(fs::path(uses_fifo).parent_path() / "blocking.obj");
  expect_refused({"check", uses_fifo}, "a FIFO");
  // A mesh whose mtllib names /dev/zero loads: materials are never read.
  const auto r = testing::run_pourlab({"vessel", kStrict + "/mtllib_dev_zero.obj", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["capacity"].get<double>(), 1.0, 1e-12);
}

TEST(HardenedInputs, RequiredModuleThatIsAFifoIsRefused) {
  const fs::path root = fs::path(task_with("lib_root", "")).parent_path() / "scripts";
  fs::create_directories(root / "tasks");
  fs::create_directories(root / "lib");
  const Fifo lib(root / "lib" / "stuck.lua");
  const std::string task = (root / "tasks" / "t.lua").string();
  std::ofstream(task) << "local stuck = require('stuck')\n"
                         "return { title = 't', brief = 'b', time_limit = 2, setup = function() end,\n"
                         "         score = function() return { score = 0, passed = false } end }\n";
  expect_refused({"check", task}, "a FIFO");
}

TEST(HardenedInputs, TaskMeshesStayInsideTheirFolderAndAssets) {
  const std::string good = task_with("own_mesh", "scene:add_vessel { name = 'a', shape = 'box.obj' }");
  const fs::path dir = fs::path(good).parent_path();
  fs::copy_file(std::string(POURLAB_SOURCE_ROOT) + "/tests/geometry/data/open_box.obj", dir / "box.obj");
  const auto r = testing::run_pourlab({"check", good});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The shipped meshes under assets/ as before.
  const auto shipped = testing::run_pourlab(
      {"check", task_with("assets_mesh", "scene:add_vessel { name = 'a', shape = 'meshes/cup64.obj' }")});
  EXPECT_EQ(shipped.exit_code, 0) << shipped.err;
  // A symbolic link out of the task's folder.
  const std::string out = task_with("link_out", "scene:add_vessel { name = 'a', shape = 'out.obj' }");
  const fs::path elsewhere = fs::path(task_with("elsewhere", "")).parent_path() / "secret.obj";
  fs::copy_file(std::string(POURLAB_SOURCE_ROOT) + "/tests/geometry/data/open_box.obj", elsewhere);
  fs::create_symlink(elsewhere, fs::path(out).parent_path() / "out.obj");
  expect_refused({"check", out}, "leads outside");
}

TEST(HardenedInputs, SimParticlesInFlightAreCapped) {
  expect_refused({"sim", "paper", "--set", "tap_cc_s=10000", "--set", "particles_per_cc=1000"},
                 "particles in flight", 60.0);
}

TEST(HardenedInputs, TenThousandVesselsCheckInSeconds) {
  // 100 x 100 cups on a grid: setup and three seconds of the world, once quadratic in the
  // count (11 minutes); the bound here is generous for a loaded machine.
  const std::string task = task_with(
      "ten_thousand", "for i = 0, 9999 do\n"
                      "  scene:add_vessel { name = 'v' .. i, shape = 'cylinder:r=1,h=2',\n"
                      "                     position = { (i % 100) * 3, 0, (i // 100) * 3 } }\n"
                      "end");
  const auto r = testing::run_pourlab({"check", task, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["vessels"].get<int>(), 10000);
  EXPECT_LT(r.seconds, 60.0);
}

TEST(HardenedInputs, MoreVesselsThanTheLimitAreRefusedAtTheirLine) {
  const std::string task = task_with(
      "too_many", "for i = 0, 10000 do\n"
                  "  scene:add_vessel { name = 'v' .. i, shape = 'cylinder:r=1,h=2', position = { i * 3, 0, 0 } }\n"
                  "end");
  const auto r = testing::run_pourlab({"check", task});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind(task + ":4:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("at most 10000 vessels"), std::string::npos) << r.err;
}

TEST(HardenedInputs, PourSceneDefaultFillFitsTheVessel) {
  // hemisphere:r=5 holds 261.8 cc: the default fill is then the vessel full, not 300 cc.
  const auto r = testing::run_pourlab({"sim", "pour", "--set", "shape=hemisphere:r=5", "--steps", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double capacity = 2.0 / 3.0 * 3.14159265358979323846 * 125;
  EXPECT_LE(j["ledger"]["initial"].get<double>(), capacity + 1e-6) << r.out;
  // A fill given explicitly is checked against the same capacity, as before.
  expect_refused({"sim", "pour", "--set", "shape=hemisphere:r=5", "--set", "fill=300"}, "fill");
}

}  // namespace pourlab
