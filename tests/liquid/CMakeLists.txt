# Tests of the liquid world (issue 3): the ledger, catching, dipping, pouring, the hard cases,
# and the built-in scenes of `pourlab sim`.
# White-box: the tests of the world's stages include the part's private headers.
add_executable(liquid_tests
  broad_phase_test.cpp
  catch_test.cpp
  column_particles_test.cpp
  determinism_test.cpp
  dip_solver_test.cpp
  dip_test.cpp
  flow_body_test.cpp
  flow_closed_forms_test.cpp
  hard_cases_test.cpp
  ledger_test.cpp
  lip_flow_test.cpp
  overflow_test.cpp
  particle_pass_test.cpp
  particles_test.cpp
  run_off_test.cpp
  sleep_test.cpp
  scenes_test.cpp
  taps_test.cpp
  vessel_cache_test.cpp
  slosh_test.cpp
  kinds_test.cpp
)
target_link_libraries(liquid_tests PRIVATE pourlab_liquid_internals pourlab_scenes GTest::gtest_main)
gtest_discover_tests(liquid_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS liquid)
