#pragma once
// A closed convex polyhedron, cut exactly by a plane (MODEL.md section 5): each face is
// clipped against the half-space below the plane and the volume is the sum of the pyramids
// from a reference point ON the plane to the clipped faces (divergence theorem; the lid
// then adds nothing). The lid area, dV/dH, comes from the cut segments. O(edges), no
// allocation per cut.
#include <vector>

#include "geometry/convex_part.hpp"

namespace pourlab::geometry {

class ConvexPolyhedron final : public ConvexPart {
 public:
  /// faces: vertex loops, counter-clockwise seen from outside. The caller has checked that
  /// the faces are planar and close a convex body (obj_mesh.cpp does this for files).
  ConvexPolyhedron(std::vector<Vec3> vertices, const std::vector<std::vector<int>>& faces);
  /// An axis-aligned box [lo, hi].
  static ConvexPolyhedron box(const Vec3& lo, const Vec3& hi);

  Cut cut(const Vec3& u, double H) const override;
  double lowest(const Vec3& u) const override;
  double highest(const Vec3& u) const override;
  double volume() const override { return volume_; }
  bool contains(const Vec3& p) const override;
  double reach() const override;
  void append_mesh(Mesh& mesh, bool open) const override;

  const std::vector<Vec3>& vertices() const { return vertices_; }
  struct Face {
    Vec3 normal;      // outward unit normal
    double offset;    // normal . p for p on the face
    int first, count; // the loop in loops_
    int input;        // its number among the constructor's faces
  };
  const std::vector<Face>& faces() const { return faces_; }
  const std::vector<int>& loops() const { return loops_; }
  /// The face left out of meshes with `open` (the mouth); -1 for none. Faces are numbered
  /// as given to the constructor.
  void set_open_face(int face) { open_face_ = face; }

 private:
  std::vector<Vec3> vertices_;
  std::vector<Face> faces_;
  std::vector<int> loops_;  // faces' vertex indices, concatenated
  double volume_ = 0;
  int open_face_ = -1;
  double tolerance_ = 0;    // length tolerance of contains(): 1e-12 x size
};

}  // namespace pourlab::geometry
