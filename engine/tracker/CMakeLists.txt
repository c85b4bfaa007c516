# engine/tracker: the Polhemus ISOTRAK II on a serial line and opentrack's UDP output -- record parser, serial line
# (libserialport), protocol, the reader thread with its watchdog, calibration -- and the
# device simulator on a pseudo terminal (tools/fake-isotrak, the tests, the benchmarks).
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)

add_library(pourlab_tracker STATIC
  record_format.cpp
  record_parser.cpp
  record_encoder.cpp
  serial_line.cpp
  protocol.cpp
  tracker.cpp
  fake_isotrak.cpp
  calibration.cpp
  pose_average.cpp
  hemisphere.cpp
  calibration_file.cpp
  silence.cpp
  opentrack_packet.cpp
  opentrack_tracker.cpp
  pose_filter.cpp
)
pourlab_part_headers(pourlab_tracker
  PUBLIC
    tracker.hpp
    fake_isotrak.hpp
    opentrack.hpp
    pose_filter.hpp
  PRIVATE
    protocol.hpp
    record_encoder.hpp
    record_layout.hpp
    sample_handoff.hpp
    seqlock.hpp
    serial_line.hpp
)
target_link_libraries(pourlab_tracker PUBLIC pourlab_core pourlab_geometry Threads::Threads
  PRIVATE PkgConfig::LIBSERIALPORT nlohmann_json::nlohmann_json)

# The device simulator (tools/fake-isotrak builds and runs it).
add_executable(fake-isotrak fake_isotrak_main.cpp)
target_link_libraries(fake-isotrak PRIVATE pourlab_tracker CLI11::CLI11)

# The opentrack sender (tools/fake-opentrack builds and runs it).
add_executable(fake-opentrack fake_opentrack_main.cpp)
target_link_libraries(fake-opentrack PRIVATE pourlab_tracker CLI11::CLI11)
