// Issue 23, findings 1, 4 and 5 for meshes: strict OBJ text (a number is a whole finite
// token, an index is within the list, counts are capped), mtllib never followed, files read
// under the mesh cap, and large meshes checked by the non-quadratic passes with the same
// answers as the quadratic ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include "bowl_obj.hpp"
#include "closed_forms.hpp"
#include "shape_checks.hpp"

using namespace pourlab::geometry;
using namespace pourlab::geometry::testing;

namespace {
const std::string kStrict = std::string(POURLAB_GEOMETRY_DATA) + "/strict";

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("pourlab_obj_strict_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}
}  // namespace

TEST(ObjStrict, EachBadFileNamesFileLineAndProblem) {
  struct Case {
    const char* file;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {"index_past.obj", 5, "vertex index 100000000 is past the vertex list"},
      {"index_negative.obj", 5, "vertex index -100 reaches before the first vertex"},
      {"index_zero.obj", 5, "OBJ counts from 1"},
      {"comma.obj", 4, "'2,5' is not a finite number"},
      {"nan.obj", 4, "'nan' is not a finite number"},
      {"junk.obj", 4, "'zero' is not a finite number"},
      {"short_face.obj", 5, "a face needs at least 3 vertices"},
      {"short_vertex.obj", 2, "a vertex takes x y z"},
      {"unknown_statement.obj", 2, "unknown OBJ statement 'hello'"},
  };
  for (const Case& c : cases) {
    const std::string path = kStrict + "/" + c.file;
    const std::string e = error_of(path);
    EXPECT_EQ(e.rfind(path + ":" + std::to_string(c.line) + ": ", 0), 0u) << c.file << ": " << e;
    EXPECT_NE(e.find(c.says), std::string::npos) << c.file << ": " << e;
  }
}

TEST(ObjStrict, MtllibIsNeverFollowed) {
  // The file names ../../../../dev/zero as its material library; read, it would never end.
  const auto m = parse_shape(kStrict + "/mtllib_dev_zero.obj");
  EXPECT_NEAR(m->capacity({}), 1.0, 1e-12);
}

TEST(ObjStrict, FaceBeforeItsVerticesIsStillAllowed) {
  // OBJ lets a face name vertices defined further down; only indices past the end are wrong.
  const std::string path = write_temp("forward.obj",
                                      "o box\nf 1 5 7 3\nf 2 4 8 6\nf 1 2 6 5\nf 1 3 4 2\nf 5 6 8 7\n"
                                      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n");
  EXPECT_NEAR(parse_shape(path)->capacity({}), 1.0, 1e-12);
  std::filesystem::remove(path);
}

TEST(ObjStrict, NotARegularFileIsRefusedWithoutReading) {
  for (const char* dev : {"/dev/zero", "/dev/null"}) {
    const std::string e = error_of(dev);
    EXPECT_NE(e.find("cannot read the OBJ file"), std::string::npos) << e;
    EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
  }
  const auto fifo = std::filesystem::temp_directory_path() / ("pourlab_obj_fifo_" + std::to_string(::getpid()) + ".obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string e = error_of(fifo.string());  // would block in open() before
  EXPECT_NE(e.find("a FIFO"), std::string::npos) << e;
  std::filesystem::remove(fifo);
}

TEST(ObjStrict, LargeConvexBowlLoadsWithItsCapacity) {
  // 60,000 triangles: past the size where every vertex is checked against every plane, so
  // the neighbourhood check runs; the bowl's capacity approaches the hemisphere's.
  const std::string path = write_temp("bowl.obj", bowl_obj(100, 300));
  const auto m = parse_shape(path);
  const double hemisphere = 2.0 / 3.0 * kPi * 125;
  EXPECT_NEAR(m->capacity({}), hemisphere, 0.002 * hemisphere);
  EXPECT_LT(m->capacity({}), hemisphere);
  std::filesystem::remove(path);
}

TEST(ObjStrict, LargeDentedBowlIsRefusedAsNotConvex) {
  const std::string path = write_temp("dented.obj", bowl_obj(100, 300, 0.05));
  const std::string e = error_of(path);
  EXPECT_NE(e.find("is not convex"), std::string::npos) << e;
  std::filesystem::remove(path);
}

TEST(ObjStrict, PourPointOfALargeRimIsItsLowestVertex) {
  // A rim of 3000 vertices: its table of walk starts is built by the one-turn walk; the pour
  // point must still be the very minimum a scan finds, at every orientation.
  const std::string path = write_temp("wide_rim.obj", bowl_obj(2, 3000));
  const auto m = parse_shape(path);
  ASSERT_EQ(m->rim().size(), 3000u);
  expect_pour_point_is_lowest_rim_vertex(*m, 500, 5);
  std::filesystem::remove(path);
}
