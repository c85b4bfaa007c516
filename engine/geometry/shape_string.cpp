// parse_shape: shape strings (docs/geometry.md) to exact vessels.
//   hemisphere:r=5   box:w=30,h=30,d=30   cylinder:r=4,h=12   frustum:r0=3,r1=4,h=10
//   each with an optional ,wall=T;  stack:PART;PART;... (a composite, bottom to top);
//   or a path to an OBJ file (obj_mesh.cpp).
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "geometry/analytic_shapes.hpp"
#include "geometry/composite.hpp"
#include "geometry/obj_mesh.hpp"
#include "geometry/shape_string.hpp"
#include "geometry/vessel.hpp"

namespace pourlab::geometry {
namespace {

// Dimensions outside this range (cm) are refused rather than computed badly: 10 um to 100 m
// covers the 1 mm to 10 m the engine is tested for, with margin.
constexpr double kMinSize = 1e-3, kMaxSize = 1e4;

std::string format_number(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

std::string wall_suffix(double wall) { return wall > 0 ? ",wall=" + format_number(wall) : ""; }

struct Params {
  std::string spec;
  std::string kind;
  std::vector<std::string> keys;  // the keys the kind takes, in their canonical order
  std::map<std::string, double> values;

  double get(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end()) throw GeometryError(spec + ": " + kind + " needs " + key + "=...");
    return it->second;
  }
  double wall() const {
    const auto it = values.find("wall");
    return it == values.end() ? 0.0 : it->second;
  }
  /// The canonical form describe() gives, "box:w=30,h=30,d=30,wall=0.2": every key in the
  /// kind's order, numbers in their shortest exact form, the wall only when there is one.
  std::string canonical() const {
    std::string out = kind + ":";
    const char* sep = "";
    for (const auto& k : keys) {
      if (k == "wall") continue;
      out += sep + k + "=" + format_number(get(k));
      sep = ",";
    }
    return out + wall_suffix(wall());
  }
};

Params parse_params(std::string_view spec, std::string_view kind, std::string_view body,
                    const std::vector<std::string>& allowed) {
  Params p;
  p.spec = std::string(spec);
  p.kind = std::string(kind);
  p.keys = allowed;
  std::string expected;
  for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
  std::size_t pos = 0;
  while (pos <= body.size()) {
    const std::size_t end = std::min(body.find(',', pos), body.size());
    const std::string_view item = body.substr(pos, end - pos);
    const std::size_t eq = item.find('=');
    if (item.empty() || eq == std::string_view::npos)
      throw GeometryError(p.spec + ": expected key=value, got '" + std::string(item) +
                          "' (" + p.kind + " takes " + expected + ")");
    const std::string key(item.substr(0, eq));
    const std::string_view text = item.substr(eq + 1);
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known)
      throw GeometryError(p.spec + ": unknown parameter '" + key + "' for " + p.kind +
                          " (expected " + expected + ")");
    if (p.values.count(key)) throw GeometryError(p.spec + ": " + key + " given twice");
    double v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
      throw GeometryError(p.spec + ": " + key + "='" + std::string(text) + "' is not a number");
    if (key == "wall") {
      if (v < 0 || v > kMaxSize)
        throw GeometryError(p.spec + ": wall=" + std::string(text) + " must be >= 0 and <= " +
                            format_number(kMaxSize) + " cm");
    } else if (v < kMinSize || v > kMaxSize) {
      throw GeometryError(p.spec + ": " + key + "=" + std::string(text) + " must be between " +
                          format_number(kMinSize) + " and " + format_number(kMaxSize) + " cm");
    }
    p.values[key] = v;
    pos = end + 1;
  }
  return p;
}

}  // namespace

VesselParts analytic_parts(std::string_view spec, std::string_view whole, Placement at) {
  const std::size_t colon = spec.find(':');
  const std::string_view kind = spec.substr(0, colon);
  const std::string_view body = colon == std::string_view::npos ? "" : spec.substr(colon + 1);
  const std::string where(whole);
  // Every analytic kind: its parts, its wall, and its canonical name from its parameters.
  const auto named = [](VesselParts v, const Params& p) {
    v.wall = p.wall();
    v.describe = p.canonical();
    return v;
  };
  if (kind == "hemisphere") {
    const Params p = parse_params(whole, kind, body, {"r", "wall"});
    return named(hemisphere_parts(p.get("r"), p.wall(), at), p);
  }
  if (kind == "box") {
    const Params p = parse_params(whole, kind, body, {"w", "h", "d", "wall"});
    return named(box_parts(p.get("w"), p.get("h"), p.get("d"), p.wall(), at), p);
  }
  if (kind == "cylinder") {
    const Params p = parse_params(whole, kind, body, {"r", "h", "wall"});
    return named(frustum_parts(p.get("r"), p.get("r"), p.get("h"), p.wall(), at), p);
  }
  if (kind == "frustum") {
    const Params p = parse_params(whole, kind, body, {"r0", "r1", "h", "wall"});
    return named(frustum_parts(p.get("r0"), p.get("r1"), p.get("h"), p.wall(), at), p);
  }
  throw GeometryError(where + ": unknown shape '" + std::string(kind) +
                      "' (expected hemisphere, box, cylinder, frustum, stack, or a path to an "
                      ".obj file)");
}

std::shared_ptr<const Shape> parse_shape(std::string_view spec) {
  return parse_shape(spec, [](const std::string& path) { return path; });
}

std::shared_ptr<const Shape> parse_shape(std::string_view spec, const MeshResolver& resolve) {
  if (spec.empty()) throw GeometryError("empty shape string (expected e.g. cylinder:r=4,h=12)");
  if (spec.starts_with("stack:")) return std::make_shared<Vessel>(stack_parts(spec));
  const bool is_path = spec.find(':') == std::string_view::npos || spec.ends_with(".obj") ||
                       spec.find(".obj,") != std::string_view::npos ||
                       spec.find('/') != std::string_view::npos;
  if (is_path) {
    // PATH or PATH,wall=T (docs/geometry.md): the options follow the last ".obj,".
    const std::size_t obj = spec.rfind(".obj,");
    if (obj == std::string_view::npos) {
      VesselParts v = obj_parts(resolve(std::string(spec)));
      v.describe = std::string(spec);
      return std::make_shared<Vessel>(std::move(v));
    }
    const std::string path(spec.substr(0, obj + 4));
    const Params p = parse_params(spec, "mesh", spec.substr(obj + 5), {"wall"});
    VesselParts v = obj_parts(resolve(path), p.wall());
    v.describe = path + wall_suffix(p.wall());
    return std::make_shared<Vessel>(std::move(v));
  }
  return std::make_shared<Vessel>(analytic_parts(spec, spec));
}

}  // namespace pourlab::geometry
