# The liquid world: particles, taps, vessels' state, the world step, the ledger (issue 3).
# Public face: liquid.hpp; everything else here is private to the part.
add_library(pourlab_liquid STATIC
  broad_phase.cpp
  catch_particles.cpp
  catch_shape.cpp
  column_particles.cpp
  dip_solver.cpp
  dip_vessels.cpp
  move_particles.cpp
  overflow_vessels.cpp
  particle_pass.cpp
  lip_flow.cpp
  pour_model.cpp
  run_taps.cpp
  step.cpp
  vessel_cache.cpp
  world.cpp
)
target_link_libraries(pourlab_liquid PUBLIC pourlab_common pourlab_geometry)
