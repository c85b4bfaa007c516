# Vessel shapes and their functions v, h, Vm, F, v+ (exact and tabled). The public header
# is geometry.hpp; everything else here is private to the part (docs/geometry.md).
find_package(tinyobjloader REQUIRED)
add_library(pourlab_geometry STATIC
  analytic_shapes.cpp
  composite.cpp
  halfspace.cpp
  mesh_wall.cpp
  convex_part.cpp
  mouth.cpp
  obj_mesh.cpp
  obj_planes.cpp
  obj_text.cpp
  orientation.cpp
  polyhedron.cpp
  revolved.cpp
  shape_string.cpp
  tabled.cpp
  vessel.cpp
)
target_link_libraries(pourlab_geometry PUBLIC pourlab_common PRIVATE tinyobjloader::tinyobjloader_double)
