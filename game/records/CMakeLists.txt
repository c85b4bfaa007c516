# game/records: training records (issue 15) -- the SQLite store of attempts (pourlab_records:
# schema and migrations, checks on open, queries; needs no Lua) and the bridge from a played
# session to an attempt (pourlab_records_session: the pour curve, the attempt's fields).
# Self-contained: it links itself into the pourlab command's support library from here.
find_package(SQLite3 REQUIRED)
find_package(CURL REQUIRED)  # records export --lrs URL

add_library(pourlab_records STATIC
  attempt.cpp
  attempt_id.cpp
  lrs_client.cpp
  records_schema.cpp
  html_text.cpp
  records_store.cpp
  report_site.cpp
  replay_files.cpp
  sqlite_db.cpp
  svg_plot.cpp
  trainee_name.cpp
  xapi_statement.cpp
)
target_include_directories(pourlab_records PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(pourlab_records PUBLIC pourlab_core SQLite::SQLite3 CURL::libcurl nlohmann_json::nlohmann_json)

add_library(pourlab_records_session STATIC
  attempt_recording.cpp
  pour_curve.cpp
  rescore.cpp
)
target_link_libraries(pourlab_records_session PUBLIC pourlab_records pourlab_task pourlab_common)

if(TARGET pourlab_app_support)
  target_link_libraries(pourlab_app_support PUBLIC pourlab_records_session)
endif()
