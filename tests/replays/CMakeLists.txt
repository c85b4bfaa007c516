# tests/replays: the replay format's unit tests and the replay suite (recorded sessions of
# every exercise, each replayed and compared with its expected result).
add_executable(replay_format_tests
  replay_values_test.cpp
  replay_file_test.cpp
  replay_pause_test.cpp
  replay_pose_age_test.cpp
  replay_input_test.cpp
  replay_dump_test.cpp
  replay_outcome_test.cpp
)
target_link_libraries(replay_format_tests PRIVATE pourlab_replay GTest::gtest_main)
target_compile_definitions(replay_format_tests PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(replay_format_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS replays)

# The replay suite: every TASK/CASE.replay here is replayed under the current
# scripts/tasks/TASK.lua and must give its CASE.expected.json (tools/rebless rewrites those
# after an intended change; record-suite re-records the sessions themselves).
file(GLOB suite_replays CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.replay)
foreach(replay IN LISTS suite_replays)
  get_filename_component(dir ${replay} DIRECTORY)
  get_filename_component(task ${dir} NAME)
  get_filename_component(case ${replay} NAME_WE)
  add_test(NAME replay.${task}.${case}
           COMMAND pourlab replay ${replay} --task ${CMAKE_SOURCE_DIR}/scripts/tasks/${task}.lua
                   --expected ${dir}/${case}.expected.json)
  set_tests_properties(replay.${task}.${case} PROPERTIES LABELS replays TIMEOUT 120)
endforeach()
# Record then replay on this binary, for every exercise, and the command's bad input.
foreach(task catch pour_to_mark skim share_stock dilution titration fill_line carry_soup ladle_soup)
  add_test(NAME replay.record_then_replay.${task}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/record_then_replay.sh $<TARGET_FILE:pourlab>
                   ${CMAKE_SOURCE_DIR}/scripts/tasks/${task}.lua)
  set_tests_properties(replay.record_then_replay.${task} PROPERTIES LABELS replays TIMEOUT 120)
endforeach()
# A session played with the mouse in a window on a virtual X server replays the same.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME replay.mouse_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/mouse_under_xvfb.sh
                   $<TARGET_FILE:pourlab> ${CMAKE_SOURCE_DIR}/scripts/tasks/catch.lua)
  set_tests_properties(replay.mouse_under_xvfb PROPERTIES LABELS replays TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
add_test(NAME replay.bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_bad_input.sh $<TARGET_FILE:pourlab> ${CMAKE_SOURCE_DIR})
set_tests_properties(replay.bad_input PROPERTIES LABELS replays TIMEOUT 120)
