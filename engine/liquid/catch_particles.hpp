#pragma once
// The catch test of the particle pass (particle_pass.cpp), one particle at a time, and the
// stage "catch" that settles what the pass caught.
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

/// One particle's state in the particle arrays (modified in place by a run-off). Kind and
/// quanta by reference too: only a removal reads them, so a test that keeps the particle in
/// flight does not touch those arrays.
struct ParticleRef {
  float &x, &y, &z, &px, &py, &pz;
  const KindId& kind;
  const Quanta& quanta;
};

/// Once per step, before the pass: the broad phase over the vessels' bounds at this step's
/// poses, the removal heights, and zeroed per-vessel catch counts.
void prepare_catch(WorldData& w);

/// The catch test of one moved particle: caught (counted for its vessel), run off a wall
/// (moved), drained or spilled. Returns true when the particle leaves the flight. The pass
/// sends it the particles its filter found may touch a vessel's cell (BroadPhase::
/// cell_may_touch4); the broad phase's query then decides exactly which vessels it tests
/// (one that can touch none gets none, so a second, coarser look first -- may_touch -- only
/// repeated the query's own cell walk for every particle that went on to be tested).
bool catch_particle(WorldData& w, const ParticleRef& p);

/// The end of catch_particle on its own, for a particle that can touch no vessel: drained
/// below the kill height, spilled if it crossed the floor from above; true if removed.
bool remove_below(WorldData& w, const ParticleRef& p);

/// Stage "catch": adds what the pass caught to each vessel's contents and flows.
void settle_catches(WorldData& w);

}  // namespace pourlab::liquid
