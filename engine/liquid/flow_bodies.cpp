// Flowing bodies in the world (issue 19; docs/flow.md): adding and checking them, the stage
// "flow", their queries, and their part of the ledger and the state hash. The model itself
// is flow_body.cpp.
#include <cmath>
#include <string>

#include "liquid/liquid.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

constexpr int kMaxBodyCells = 1024;  // along each axis
constexpr std::size_t kMaxBodies = 64;
// All bodies' cells together (docs/sandbox.md, "Limits"): some 150 bytes each with a sub-
// step's scratch, so 40 MB and about 10 ms a step on one core at the cap.
constexpr std::size_t kMaxWorldBodyCells = std::size_t{1} << 18;

void check_region(const BodyRegion& r, const std::string& where) {
  if (!(std::isfinite(r.x0) && std::isfinite(r.x1) && std::isfinite(r.z0) && std::isfinite(r.z1)))
    throw LiquidError(where + ": region bounds must be finite");
  if (r.x0 > r.x1 || r.z0 > r.z1) throw LiquidError(where + ": region needs x0 <= x1 and z0 <= z1");
}

void check_body(const BodyDef& d, std::size_t kinds, const WorldDef& world) {
  const std::string where = "body '" + d.name + "'";
  const auto fail = [&](const std::string& what) { throw LiquidError(where + ": " + what); };
  if (!(world.gravity.y() < 0.0 && world.gravity.x() == 0.0 && world.gravity.z() == 0.0))
    fail("needs gravity along -y (the world's is not)");
  if (!(std::isfinite(d.origin.x()) && std::isfinite(d.origin.y()) && std::isfinite(d.origin.z())))
    fail("origin must be finite");
  if (d.nx < 1 || d.nz < 1 || d.nx > kMaxBodyCells || d.nz > kMaxBodyCells)
    fail("grid must be 1..1024 cells along each axis, got " + std::to_string(d.nx) + " x " + std::to_string(d.nz));
  if (!(std::isfinite(d.cell) && d.cell >= 0.01 && d.cell <= 1000.0)) fail("cell must be in [0.01, 1000] cm");
  const std::size_t n = static_cast<std::size_t>(d.nx) * static_cast<std::size_t>(d.nz);
  if (!d.bed.empty() && d.bed.size() != n)
    fail("bed has " + std::to_string(d.bed.size()) + " heights for " + std::to_string(n) + " cells");
  for (double b : d.bed)
    if (!(std::isfinite(b) && std::abs(b) <= 1e4)) fail("bed heights must be finite, within 1e4 cm");
  for (std::size_t i = 0; i < d.contents.size(); ++i) {
    const BodyFill& f = d.contents[i];
    const std::string at = where + " contents[" + std::to_string(i + 1) + "]";
    check_region(f.where, at);
    if (!(std::isfinite(f.level) && f.level >= 0.0 && f.level <= 1e4)) throw LiquidError(at + ": level must be in [0, 1e4] cm");
    if (f.kind >= kinds) throw LiquidError(at + ": no liquid kind " + std::to_string(f.kind));
  }
  for (std::size_t i = 0; i < d.inflows.size(); ++i) {
    const BodyInflow& in = d.inflows[i];
    const std::string at = where + " inflow '" + in.name + "'";
    check_region(in.where, at);
    if (!(std::isfinite(in.rate_cc_s) && in.rate_cc_s >= 0.0 && in.rate_cc_s <= 1e7))
      throw LiquidError(at + ": rate must be in [0, 1e7] cc/s");
    if (in.kind >= kinds) throw LiquidError(at + ": no liquid kind " + std::to_string(in.kind));
  }
}

const FlowBody& body_slot(const WorldData& w, BodyId id) {
  if (id.index >= w.bodies.size()) throw LiquidError("no such body (index " + std::to_string(id.index) + ")");
  return w.bodies[id.index];
}

}  // namespace

BodyId World::add_body(const BodyDef& def) {
  check_body(def, d_->def.kinds.size(), d_->def);
  if (find_body(def.name).valid()) throw LiquidError("body '" + def.name + "': a body of that name exists already");
  if (d_->bodies.size() >= kMaxBodies)
    throw LimitError("body '" + def.name + "': a world holds at most " + std::to_string(kMaxBodies) + " bodies (the limit)",
                     LimitError::Source::none, 0);
  std::size_t cells = static_cast<std::size_t>(def.nx) * static_cast<std::size_t>(def.nz);
  for (const FlowBody& o : d_->bodies) cells += o.total.size();
  if (cells > kMaxWorldBodyCells)
    throw LimitError("body '" + def.name + "': a world's bodies hold at most " + std::to_string(kMaxWorldBodyCells) +
                         " cells together (the limit; this one would make " + std::to_string(cells) + ")",
                     LimitError::Source::none, 0);
  std::vector<Quanta> initial(d_->def.kinds.size(), 0);
  FlowBody b = make_flow_body(def, d_->def.kinds.size(), d_->def.dt, initial);
  for (std::size_t k = 0; k < initial.size(); ++k) d_->flows[k].initial += initial[k];
  d_->body_names.emplace(def.name, static_cast<std::uint32_t>(d_->bodies.size()));
  d_->bodies.push_back(std::move(b));
  return BodyId{static_cast<std::uint32_t>(d_->bodies.size() - 1)};
}

void World::set_body_inflow(BodyId id, std::size_t inflow, bool on, double rate) {
  if (id.index >= d_->bodies.size()) throw LiquidError("no such body (index " + std::to_string(id.index) + ")");
  FlowBody& b = d_->bodies[id.index];
  if (inflow >= b.inflows.size())
    throw LiquidError("body '" + b.def.name + "': no inflow " + std::to_string(inflow + 1));
  if (!(std::isfinite(rate) && rate >= 0.0 && rate <= 1e7))
    throw LiquidError("body '" + b.def.name + "' inflow '" + b.inflows[inflow].def.name + "': rate must be in [0, 1e7] cc/s");
  b.inflows[inflow].def.on = on;
  b.inflows[inflow].def.rate_cc_s = rate;
  b.inflows[inflow].per_step = to_quanta(rate * d_->def.dt);
}

std::size_t World::body_count() const { return d_->bodies.size(); }
BodyId World::body_id(std::size_t i) const {
  if (i >= d_->bodies.size()) throw LiquidError("no body " + std::to_string(i));
  return BodyId{static_cast<std::uint32_t>(i)};
}
BodyId World::find_body(const std::string& name) const {
  const auto it = d_->body_names.find(name);
  return it == d_->body_names.end() ? BodyId{} : BodyId{it->second};
}

BodyState World::body(BodyId id) const {
  const FlowBody& b = body_slot(*d_, id);
  BodyState s;
  s.name = b.def.name;
  s.nx = b.nx;
  s.nz = b.nz;
  s.cell = b.cell;
  s.origin = b.def.origin;
  std::vector<Quanta> by_kind(b.kinds, 0);
  Quanta total = 0;
  for (std::size_t c = 0; c < b.total.size(); ++c) {
    for (std::size_t k = 0; k < b.kinds; ++k) by_kind[k] += b.q[c * b.kinds + k];
    total += b.total[c];
    s.max_depth = std::max(s.max_depth, b.depth(c));
  }
  s.volume_cc = to_cc(total);
  for (Quanta q : by_kind) s.volume_by_kind_cc.push_back(to_cc(q));
  s.substeps = b.substeps;
  return s;
}

BodyDef World::body_def(BodyId id) const {
  const FlowBody& b = body_slot(*d_, id);
  BodyDef d = b.def;
  for (std::size_t i = 0; i < b.inflows.size(); ++i) d.inflows[i] = b.inflows[i].def;
  return d;
}

BodySample World::sample_body(BodyId id, double x, double z) const {
  const FlowBody& b = body_slot(*d_, id);
  if (!std::isfinite(x) || !std::isfinite(z)) throw LiquidError("body '" + b.def.name + "': sample point must be finite");
  BodySample s;
  s.fractions.assign(b.kinds, 0.0);
  const long c = b.cell_at(x, z);
  if (c < 0) return s;
  const auto i = static_cast<std::size_t>(c);
  s.inside = true;
  s.depth = b.depth(i);
  s.surface = b.def.origin.y() + b.bed[i] + s.depth;
  if (s.depth >= kBodyDryDepth) {
    s.u = b.hu[i] / s.depth;
    s.w = b.hw[i] / s.depth;
  }
  if (b.total[i] > 0)
    for (std::size_t k = 0; k < b.kinds; ++k)
      s.fractions[k] = static_cast<double>(b.q[i * b.kinds + k]) / static_cast<double>(b.total[i]);
  return s;
}

std::vector<double> World::body_depths(BodyId id) const {
  const FlowBody& b = body_slot(*d_, id);
  std::vector<double> out(b.total.size());
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = b.depth(c);
  return out;
}

Quanta World::body_quanta(BodyId id, KindId k) const {
  const FlowBody& b = body_slot(*d_, id);
  Quanta q = 0;
  if (k >= b.kinds) return 0;
  for (std::size_t c = 0; c < b.total.size(); ++c) q += b.q[c * b.kinds + k];
  return q;
}

void flow_bodies(WorldData& w) {
  const std::size_t nk = w.def.kinds.size();
  const double g = -w.def.gravity.y();
  for (FlowBody& b : w.bodies) {
    w.scratch_emitted.assign(nk, 0);
    w.scratch_drained.assign(nk, 0);
    step_flow_body(b, w.def.dt, g, w.scratch_emitted, w.scratch_drained);
    for (std::size_t k = 0; k < nk; ++k) {
      w.flows[k].emitted += w.scratch_emitted[k];
      w.flows[k].drained += w.scratch_drained[k];
      w.step_drained += w.scratch_drained[k];
    }
  }
  // After the bodies moved: the vessels dipped in them draw from where the liquid now is.
  if (!w.vessels.empty()) draw_from_bodies(w);
}

bool join_body(WorldData& w, float x, float y, float z, float dx, float dz, KindId kind, Quanta quanta) {
  for (FlowBody& b : w.bodies) {
    const long at = b.cell_at(x, z);
    if (at < 0) continue;
    const auto c = static_cast<std::size_t>(at);
    if (static_cast<double>(y) > b.def.origin.y() + b.bed[c] + b.depth(c)) continue;
    b.q[c * b.kinds + kind] += quanta;
    b.total[c] += quanta;
    b.caught_by_kind[kind] += quanta;
    // Its horizontal momentum joins the cell's (the vertical is the splash, not modelled):
    // a stream poured slantwise pushes the water it lands in.
    const double h = to_cc(quanta) / b.area, dt = w.def.dt;
    b.hu[c] += h * static_cast<double>(dx) / dt;
    b.hw[c] += h * static_cast<double>(dz) / dt;
    return true;
  }
  return false;
}

void count_bodies(const WorldData& w, Ledger& l) {
  for (const FlowBody& b : w.bodies) {
    for (std::size_t c = 0; c < b.total.size(); ++c)
      for (std::size_t k = 0; k < b.kinds; ++k) l.kinds[k].in_bodies += b.q[c * b.kinds + k];
    BodyFlow f;
    f.inflow_by_kind = b.inflow_by_kind;
    f.outflow_by_kind = b.outflow_by_kind;
    f.caught_by_kind = b.caught_by_kind;
    f.drawn_by_kind = b.drawn_by_kind;
    for (std::size_t k = 0; k < b.kinds; ++k) {
      f.inflow += b.inflow_by_kind[k];
      f.outflow += b.outflow_by_kind[k];
      f.caught += b.caught_by_kind[k];
      f.drawn += b.drawn_by_kind[k];
    }
    l.bodies.push_back(std::move(f));
  }
}

void hash_bodies(const WorldData& w, Hasher& h) {
  if (w.bodies.empty()) return;
  h.add(w.bodies.size());
  for (const FlowBody& b : w.bodies) {
    for (Quanta q : b.q) h.add(q);
    for (double m : b.hu) h.add(m);
    for (double m : b.hw) h.add(m);
    for (const FlowBody::Inflow& in : b.inflows) {
      h.add(static_cast<int>(in.def.on));
      h.add(in.per_step);
    }
    for (Quanta q : b.inflow_by_kind) h.add(q);
    for (Quanta q : b.outflow_by_kind) h.add(q);
    for (Quanta q : b.caught_by_kind) h.add(q);
    for (Quanta q : b.drawn_by_kind) h.add(q);
  }
}

}  // namespace pourlab::liquid
