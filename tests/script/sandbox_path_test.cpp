// The sandbox's path rule (game/script/sandbox_path.hpp, issue 23 finding 2): one test per
// trick a task file could use to name a file outside its folder and assets/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "script/sandbox_path.hpp"

namespace fs = std::filesystem;
using pourlab::script::resolve_script_path;

namespace {

struct Folders {
  fs::path root, assets, task, outside;
  Folders() {
    root = fs::temp_directory_path() / ("pourlab_sandbox_path_" + std::to_string(::getpid()));
    assets = root / "assets";
    task = root / "tasks";
    outside = root / "outside";
    for (const auto& d : {assets / "meshes", task, outside}) fs::create_directories(d);
    std::ofstream(assets / "meshes" / "cup.obj") << "o cup\n";
    std::ofstream(task / "own.obj") << "o own\n";
    std::ofstream(outside / "secret.obj") << "o secret\n";
    fs::create_symlink(outside / "secret.obj", assets / "meshes" / "link_out.obj");
    fs::create_symlink(outside, task / "dir_out");
    fs::create_symlink(assets / "meshes" / "cup.obj", task / "link_in.obj");
  }
  ~Folders() { fs::remove_all(root); }
  std::vector<fs::path> both() const { return {assets, task}; }
};

std::string refused(const std::string& name, const Folders& f) { return resolve_script_path(name, f.both()).refused; }

}  // namespace

TEST(SandboxPath, PlainNamesResolveInAssetsThenTheTaskFolder) {
  const Folders f;
  auto p = resolve_script_path("meshes/cup.obj", f.both());
  EXPECT_TRUE(p.found && p.refused.empty()) << p.refused;
  EXPECT_EQ(p.file, fs::canonical(f.assets / "meshes" / "cup.obj"));
  p = resolve_script_path("own.obj", f.both());
  EXPECT_TRUE(p.found && p.refused.empty()) << p.refused;
  EXPECT_EQ(p.file, fs::canonical(f.task / "own.obj"));
  p = resolve_script_path("./meshes/../meshes/cup.obj", f.both());
  EXPECT_FALSE(p.refused.empty());  // ".." even when it would stay inside
  p = resolve_script_path("missing.obj", f.both());
  EXPECT_FALSE(p.found);
  EXPECT_TRUE(p.refused.empty());
  EXPECT_EQ(p.file, f.assets / "missing.obj");
}

TEST(SandboxPath, DotDotIsRefused) {
  const Folders f;
  EXPECT_NE(refused("../outside/secret.obj", f).find("'..'"), std::string::npos);
  EXPECT_NE(refused("meshes/../../outside/secret.obj", f).find("'..'"), std::string::npos);
}

TEST(SandboxPath, AbsoluteIsRefused) {
  const Folders f;
  EXPECT_NE(refused((f.outside / "secret.obj").string(), f).find("absolute"), std::string::npos);
  EXPECT_NE(refused("/etc/passwd", f).find("absolute"), std::string::npos);
}

TEST(SandboxPath, ColonAndSchemeLikePrefixesAreRefused) {
  const Folders f;
  // The trick of issue 23: a ':' made the old rule treat the path as a shape string.
  for (const char* name : {"/sys/devices/pci0000:00/../../../etc/passwd", "file:///etc/passwd", "file:meshes/cup.obj",
                           "C:/meshes/cup.obj", "meshes/cup.obj:0", "http://example.org/cup.obj"})
    EXPECT_NE(refused(name, f).find("':'"), std::string::npos) << name;
}

TEST(SandboxPath, SymlinksOutAreRefusedAndSymlinksInAreNot) {
  const Folders f;
  auto p = resolve_script_path("meshes/link_out.obj", f.both());
  EXPECT_TRUE(p.found);
  EXPECT_NE(p.refused.find("leads outside"), std::string::npos) << p.refused;
  p = resolve_script_path("dir_out/secret.obj", f.both());
  EXPECT_NE(p.refused.find("leads outside"), std::string::npos) << p.refused;
  p = resolve_script_path("link_in.obj", f.both());  // the task folder to assets/: both allowed
  EXPECT_TRUE(p.found && p.refused.empty()) << p.refused;
}

TEST(SandboxPath, NulControlCharactersAndBackslashesAreRefused) {
  const Folders f;
  EXPECT_NE(refused(std::string("meshes/cup.obj\0/../../x", 24), f).find("NUL"), std::string::npos);
  EXPECT_NE(refused("meshes/cup\n.obj", f).find("control character"), std::string::npos);
  EXPECT_NE(refused("meshes\\cup.obj", f).find("backslash"), std::string::npos);
}

TEST(SandboxPath, VeryLongAndEmptyAreRefused) {
  const Folders f;
  EXPECT_NE(refused(std::string(100000, 'a') + ".obj", f).find("over the limit of 255"), std::string::npos);
  std::string deep;
  for (int i = 0; i < 60; ++i) deep += "meshes/";
  EXPECT_NE(refused(deep + "cup.obj", f).find("over the limit"), std::string::npos);
  EXPECT_NE(refused("", f).find("empty"), std::string::npos);
}

TEST(SandboxPath, NoFoldersMeansNoFiles) {
  EXPECT_FALSE(resolve_script_path("meshes/cup.obj", {}).refused.empty());
}
