# The liquid world: particles, taps, vessels' state, the world step, the ledger (issue 3).
# Public face: liquid.hpp; everything else here is private to the part.
add_library(pourlab_liquid STATIC
  broad_phase.cpp
  catch_particles.cpp
  catch_shape.cpp
  column_particles.cpp
  dip_solver.cpp
  dip_vessels.cpp
  draw_from_bodies.cpp
  flow_bodies.cpp
  flow_body.cpp
  move_particles.cpp
  overflow_vessels.cpp
  particle_pass.cpp
  kinds.cpp
  lip_flow.cpp
  pour_model.cpp
  run_taps.cpp
  slosh.cpp
  slosh_vessels.cpp
  step.cpp
  vessel_cache.cpp
  world.cpp
)
pourlab_part_headers(pourlab_liquid
  PUBLIC
    liquid.hpp
  PRIVATE
    broad_phase.hpp
    catch_particles.hpp
    catch_shape.hpp
    dip_solver.hpp
    flow_body.hpp
    lip_flow.hpp
    move_particles.hpp
    particles.hpp
    pour_model.hpp
    random.hpp
    slosh.hpp
    vessel_cache.hpp
    vessel_set.hpp
    world_data.hpp
)
target_link_libraries(pourlab_liquid PUBLIC pourlab_core pourlab_geometry)
