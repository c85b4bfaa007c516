# game/records: training records (issue 15) -- the SQLite store of attempts (pourlab_records:
# schema and migrations, checks on open, queries, xAPI; needs no Lua and no GL) and the
# bridge from a played session to an attempt (pourlab_records_session: the pour curve, the
# attempt's fields, re-scoring). The pourlab command links both (game/app).
find_package(SQLite3 REQUIRED)
find_package(CURL REQUIRED)  # records export --lrs URL

add_library(pourlab_records STATIC
  attempt.cpp
  attempt_id.cpp
  course.cpp
  curve_target.cpp
  display_width.cpp
  lrs_client.cpp
  html_text.cpp
  records_schema.cpp
  records_store.cpp
  report_site.cpp
  replay_files.cpp
  sqlite_db.cpp
  svg_plot.cpp
  trainee_name.cpp
  xapi_statement.cpp
)
pourlab_part_headers(pourlab_records
  PUBLIC
    attempt.hpp
    attempt_id.hpp
    course.hpp
    curve_target.hpp
    display_width.hpp
    html_text.hpp
    lrs_client.hpp
    records_schema.hpp
    records_store.hpp
    replay_files.hpp
    report_site.hpp
    sqlite_db.hpp
    svg_plot.hpp
    trainee_name.hpp
    xapi_statement.hpp
)
target_link_libraries(pourlab_records PUBLIC pourlab_core nlohmann_json::nlohmann_json
                      PRIVATE SQLite::SQLite3 CURL::libcurl pourlab_version)

add_library(pourlab_records_session STATIC
  attempt_recording.cpp
  attempt_signing.cpp
  course_script.cpp
  pour_curve.cpp
  rescore.cpp
)
pourlab_part_headers(pourlab_records_session
  PUBLIC
    attempt_recording.hpp
    attempt_signing.hpp
    course_script.hpp
    pour_curve.hpp
    rescore.hpp
)
target_link_libraries(pourlab_records_session
  PUBLIC pourlab_records pourlab_task pourlab_replay pourlab_script pourlab_liquid pourlab_geometry
  PRIVATE pourlab_data_dir pourlab_version)
