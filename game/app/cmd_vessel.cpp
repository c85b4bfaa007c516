// `pourlab vessel SHAPE`: capacity, level, volume, depth and pour point of a vessel at an
// orientation, from the exact geometry (never tables). Authors size their vessels with it.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "geometry/geometry.hpp"

namespace pourlab::app {
namespace {

struct VesselArgs {
  std::string shape;
  double theta = 0, phi = 0, psi = 0;  // degrees
  std::optional<double> volume, depth;
  bool json = false;
};

constexpr const char* kHelp =
    "Capacity, level, volume and pour point of a vessel at an orientation (exact values).\n"
    "\n"
    "SHAPE: hemisphere:r=5 | box:w=30,h=30,d=30 (w along x, h along y, d along z) |\n"
    "  cylinder:r=4,h=12 | frustum:r0=3,r1=4,h=10 (r0 at the bottom), each with an optional\n"
    "  ,wall=T; stack:PART;PART;... (a composite, parts bottom to top); or a path to an OBJ\n"
    "  mesh (one object per convex part, one part left open at the mouth), optionally\n"
    "  PATH.obj,wall=T (every face but the mouth pushed out by T). docs/geometry.md.\n"
    "Units cm and cc. Vessel frame y up; C = centre of the bounding sphere (box and cylinder\n"
    "  centre, hemisphere rim centre, mid-height of a frustum or stack, bounding-box centre of\n"
    "  a mesh). Orientation R = Rz(theta) Rx(phi) Ry(psi), degrees: phi tilts about x, then\n"
    "  theta about z; psi spins about the vessel's own axis.\n"
    "level = height of the surface above C (world y); depth = height above the cavity's\n"
    "  lowest point; pour_point = lowest rim point relative to C, world axes;\n"
    "  capacity_outer = Vm+, what the vessel displaces when dipped to its pour point.\n"
    "With neither --volume nor --depth: the full vessel.";

double finite_or_throw(double x, const char* name) {
  if (!std::isfinite(x)) throw InputError(std::string("vessel: ") + name + " must be a finite number");
  return x;
}

int run_vessel(const VesselArgs& a) {
  // A bad shape string throws GeometryError, an InputError: exit 2 with its message.
  const std::shared_ptr<const geometry::Shape> shape = geometry::parse_shape(a.shape);
  const geometry::Orientation o{finite_or_throw(a.theta, "--theta") * kDegree,
                                finite_or_throw(a.phi, "--phi") * kDegree,
                                finite_or_throw(a.psi, "--psi") * kDegree};
  const double capacity = shape->capacity(o);
  const double lowest = shape->lowest(o);
  const geometry::Vec3 F = shape->pour_point(o);
  double volume = capacity, level = std::max(F.y(), lowest), overflow = 0;
  if (a.volume) {
    const double v = finite_or_throw(*a.volume, "--volume");
    if (v < 0) throw InputError("vessel: --volume must be >= 0 cc");
    volume = std::min(v, capacity);
    overflow = v - volume;
    level = shape->level(o, volume);
  } else if (a.depth) {
    const double d = finite_or_throw(*a.depth, "--depth");
    if (d < 0) throw InputError("vessel: --depth must be >= 0 cm");
    level = std::min(lowest + d, std::max(F.y(), lowest));
    volume = shape->volume(o, level);
  }
  const double depth = level - lowest;
  const double area = shape->surface_area(o, level);
  const double tilt = geometry::tilt_angle(o) / kDegree;
  const double capacity_outer = shape->capacity_outer(o);
  if (a.json) {
    nlohmann::json j;
    j["shape"] = shape->describe();
    j["theta"] = a.theta;
    j["phi"] = a.phi;
    j["psi"] = a.psi;
    j["tilt"] = tilt;
    j["capacity"] = capacity;
    j["depth"] = depth;
    j["volume"] = volume;
    j["level"] = level;
    j["pour_point"] = {F.x(), F.y(), F.z()};
    j["capacity_outer"] = capacity_outer;
    j["lowest"] = lowest;
    j["surface_area"] = area;
    j["radius"] = shape->radius();
    j["overflow"] = overflow;
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::printf("vessel          %s\n", shape->describe().c_str());
  std::printf("orientation     theta %g, phi %g, psi %g deg (tilt %.6g deg)\n", a.theta, a.phi,
              a.psi, tilt);
  std::printf("capacity        %.10g cc\n", capacity);
  std::printf("volume          %.10g cc\n", volume);
  if (overflow > 0) std::printf("overflow        %.10g cc (more than it holds: pours out)\n", overflow);
  std::printf("depth           %.10g cm\n", depth);
  std::printf("level           %.10g cm above C\n", level);
  std::printf("surface area    %.10g cm^2\n", area);
  std::printf("pour point      (%.10g, %.10g, %.10g) cm from C\n", F.x(), F.y(), F.z());
  std::printf("capacity outer  %.10g cc\n", capacity_outer);
  std::printf("radius          %.10g cm (bounding sphere about C)\n", shape->radius());
  return 0;
}

}  // namespace

void register_vessel(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<VesselArgs>();
  CLI::App* cmd = app.add_subcommand("vessel", "capacity, level, volume and pour point of a vessel at a tilt");
  cmd->footer(kHelp);
  cmd->add_option("SHAPE", args->shape, "shape string or OBJ path (see below)")->required();
  add_number_option(*cmd, "--theta", args->theta, "rotation about world z, degrees (applied last)");
  add_number_option(*cmd, "--phi", args->phi, "rotation about x, degrees");
  add_number_option(*cmd, "--psi", args->psi, "spin about the vessel's own axis, degrees");
  auto* vol = add_number_option(*cmd, "--volume", args->volume, "liquid volume, cc (more than capacity pours out)");
  auto* dep = add_number_option(*cmd, "--depth", args->depth, "liquid depth above the lowest point, cm");
  vol->excludes(dep);
  cmd->add_flag("--json", args->json, "one JSON object instead of the human form");
  cmd->callback([args, &selected] { selected.run = [args] { return run_vessel(*args); }; });
}

}  // namespace pourlab::app
