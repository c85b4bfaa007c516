#pragma once
// A closed convex polyhedron, cut exactly by a plane (docs/model.md section 5): each face is
// clipped against the half-space below the plane and the volume is the sum of the pyramids
// from a reference point ON the plane to the clipped faces (divergence theorem; the lid
// then adds nothing). O(edges), no allocation per cut.
//
// Speed (the level solver cuts several times per query, the liquid world every step):
// * the vertex heights u.p are computed once per query, not once per face corner;
// * a face wholly below the plane adds its stored area times its pyramid height, a face
//   wholly above adds nothing -- only the faces the plane crosses are clipped;
// * a crossed face is clipped in its own 2-D frame (precomputed coordinates per corner), and
//   its clipped area is the shoelace sum relative to the clipped polygon's first point
//   (small clipped pieces stay exact: no large, cancelling terms);
// * the lid area dV/dH comes from the same clipped areas: the clipped body is closed, so its
//   area vectors sum to zero and the lid's area is -sum over faces (u . n) x clipped area.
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
  /// h of this part alone (exact cubic pieces between vertex heights; level_solver.hpp).
  double solve_level(const Vec3& u, double target, double lo, double hi, double v_hi,
                     double a_hi) const override;
  bool lid_moment(const Vec3& u, double H, Vec3& moment) const override;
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
    double area2;     // twice its area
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
  std::vector<double> loop_xy_;  // per loop entry: (x, y) of the corner in its face's frame
  double volume_ = 0;
  int open_face_ = -1;
  double tolerance_ = 0;    // length tolerance of contains(): 1e-12 x size

  // Up to this many vertices the heights live in a stack buffer; larger parts compute each
  // corner's height where it is used (still no allocation).
  static constexpr std::size_t kStackVertices = 512;
  /// Index of the lowest vertex for up u (the reference point's anchor).
  int lowest_vertex(const Vec3& u) const;
  /// h[i] = u . vertex i for every vertex; returns the lowest one's index.
  int fill_heights(const Vec3& u, double* h) const;
  /// The cut at level H with the vertex heights `height(i)` = u . vertex i; `low` is the
  /// lowest vertex.
  template <class Height>
  Cut cut_heights(const Vec3& u, double H, const Height& height, int low) const;
};

}  // namespace pourlab::geometry
