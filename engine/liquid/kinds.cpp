// The built-in liquid kinds and their physics at 20 C (docs/slosh.md, "Liquid kinds", cites
// the sources). Viscosity in mPa s, density in g/cm^3, colour linear RGB for drawing.
#include "liquid/liquid.hpp"

namespace pourlab::liquid {

namespace {

const std::vector<LiquidKind>& builtins() {
  static const std::vector<LiquidKind> kinds = {
      {"water", {0.35f, 0.55f, 0.95f}, 1.002, 0.998},   // CRC Handbook
      {"milk", {0.95f, 0.95f, 0.92f}, 2.0, 1.030},      // whole milk (Fox and McSweeney)
      {"oil", {0.95f, 0.85f, 0.25f}, 84.0, 0.910},      // olive oil (CRC Handbook)
      {"syrup", {0.80f, 0.45f, 0.10f}, 147.0, 1.317},   // 65 % sucrose (CRC Handbook)
      {"honey", {0.90f, 0.60f, 0.05f}, 10000.0, 1.420}, // 18 % water (Yanniotis et al.)
  };
  return kinds;
}

}  // namespace

std::optional<LiquidKind> builtin_kind(const std::string& name) {
  for (const LiquidKind& k : builtins())
    if (k.name == name) return k;
  return std::nullopt;
}

const std::vector<std::string>& builtin_kind_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const LiquidKind& k : builtins()) n.push_back(k.name);
    return n;
  }();
  return names;
}

}  // namespace pourlab::liquid
