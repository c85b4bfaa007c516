# The sound of the liquid (issue 18): the synthesiser, the cues it reads from a world, WAV,
# and the ring the window's audio callback reads. No SDL here (the device is game/app's).
# Public face: audio.hpp; the filters are private. docs/audio.md.
add_library(pourlab_audio STATIC
  sample_ring.cpp
  synth.cpp
  wav_file.cpp
  world_cues.cpp
)
pourlab_part_headers(pourlab_audio
  PUBLIC
    audio.hpp
  PRIVATE
    biquad.hpp
    grains.hpp
)
target_link_libraries(pourlab_audio PUBLIC pourlab_core pourlab_geometry pourlab_liquid)
