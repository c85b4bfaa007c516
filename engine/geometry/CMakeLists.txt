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
pourlab_part_headers(pourlab_geometry
  PUBLIC
    geometry.hpp
  PRIVATE
    analytic_shapes.hpp
    composite.hpp
    convex_part.hpp
    gauss_legendre.hpp
    halfspace.hpp
    level_solver.hpp
    mesh_wall.hpp
    mouth.hpp
    obj_mesh.hpp
    obj_planes.hpp
    obj_text.hpp
    polyhedron.hpp
    revolved.hpp
    shape_string.hpp
    vessel.hpp
)
target_link_libraries(pourlab_geometry PUBLIC pourlab_core Eigen3::Eigen
                      PRIVATE tinyobjloader::tinyobjloader_double)
