# Vessel shapes and their functions v, h, Vm, F, v+ (exact and tabled).
add_library(pourlab_geometry STATIC
  orientation.cpp
)
target_link_libraries(pourlab_geometry PUBLIC pourlab_common)
