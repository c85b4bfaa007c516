// A flowing body's surface as triangles (docs/flow.md, docs/rendering.md): the height field
// of its wet cells, each cell two triangles between its corners, a corner's height the mean
// of the wet cells around it (so the surface is continuous where the water is and ends at
// the last wet cell), smooth normals from the corner heights' differences; and the liquid's
// sides down to the floor where a wet cell is on the grid's edge.
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/mesh_build.hpp"
#include "render/render.hpp"

namespace pourlab::render {

namespace {

void push(Triangles& out, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  out.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                 static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
}

}  // namespace

void add_body_surface(const BodyDraw& b, Triangles& out) {
  const int nx = b.nx, nz = b.nz;
  if (nx <= 0 || nz <= 0 || b.surface.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz)) return;
  const auto wet = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nx && j < nz && std::isfinite(b.surface[static_cast<std::size_t>(i + nx * j)]);
  };
  const auto cell_y = [&](int i, int j) { return b.surface[static_cast<std::size_t>(i + nx * j)]; };
  // Corner (i, j) is shared by cells (i-1..i, j-1..j).
  std::vector<double> corner(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(nz + 1), 0.0);
  std::vector<std::uint8_t> touched(corner.size(), 0);  // a corner of some wet cell
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i) {
      double sum = 0;
      int n = 0;
      for (int dj = -1; dj <= 0; ++dj)
        for (int di = -1; di <= 0; ++di)
          if (wet(i + di, j + dj)) {
            sum += cell_y(i + di, j + dj);
            ++n;
          }
      corner[static_cast<std::size_t>(i + (nx + 1) * j)] = n > 0 ? sum / n : b.origin.y();
      touched[static_cast<std::size_t>(i + (nx + 1) * j)] = n > 0;
    }
  const auto at = [&](int i, int j) {
    return Eigen::Vector3d(b.origin.x() + i * b.cell, corner[static_cast<std::size_t>(i + (nx + 1) * j)],
                           b.origin.z() + j * b.cell);
  };
  const auto normal = [&](int i, int j) {
    // A neighbour past the grid or of no wet cell counts as level with this corner.
    const double own = corner[static_cast<std::size_t>(i + (nx + 1) * j)];
    const auto h = [&](int a, int c) {
      if (a < 0 || c < 0 || a > nx || c > nz) return own;
      const auto k = static_cast<std::size_t>(a + (nx + 1) * c);
      return touched[k] ? corner[k] : own;
    };
    const double dx = (h(i + 1, j) - h(i - 1, j)) / (2 * b.cell), dz = (h(i, j + 1) - h(i, j - 1)) / (2 * b.cell);
    return Eigen::Vector3d(-dx, 1.0, -dz).normalized();
  };
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!wet(i, j)) continue;
      // Counter-clockwise seen from above (+y): (i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j).
      const int ci[4] = {i, i, i + 1, i + 1}, cj[4] = {j, j + 1, j + 1, j};
      for (int t : {0, 1, 2, 0, 2, 3}) push(out, at(ci[t], cj[t]), normal(ci[t], cj[t]));
      // The sides: a wet cell's face on the grid's edge, down to the floor (a round pot's
      // curved wall is not drawn: its vessel, if the task draws one, is).
      const double y = cell_y(i, j), floor = b.origin.y();
      const auto side = [&](double x0, double z0, double x1, double z1, const Eigen::Vector3d& n) {
        const Eigen::Vector3d a(x0, floor, z0), c(x1, floor, z1), d(x1, y, z1), e(x0, y, z0);
        for (const auto* p : {&a, &c, &d, &a, &d, &e}) push(out, *p, n);
      };
      const double x0 = b.origin.x() + i * b.cell, x1 = x0 + b.cell, z0 = b.origin.z() + j * b.cell, z1 = z0 + b.cell;
      if (i == 0) side(x0, z1, x0, z0, -Eigen::Vector3d::UnitX());
      if (i + 1 == nx) side(x1, z0, x1, z1, Eigen::Vector3d::UnitX());
      if (j == 0) side(x0, z0, x1, z0, -Eigen::Vector3d::UnitZ());
      if (j + 1 == nz) side(x1, z1, x0, z1, Eigen::Vector3d::UnitZ());
    }
}

}  // namespace pourlab::render
