# hairlod_core: geometry types, import, I/O. No CGAL here (it lives in
# scalp_tools/ and the exact referee); the simulator links only this.
add_library(hairlod_core STATIC
  geometry/detect_units.cpp
  geometry/head_frame.cpp
  geometry/mesh_topology.cpp
  geometry/weld_vertices.cpp
  io/atomic_write.cpp
  io/import_mesh.cpp
  io/precheck_file.cpp
  io/write_obj.cpp
  synth/synthetic_head.cpp
)
target_include_directories(hairlod_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairlod_core
  PUBLIC Eigen3::Eigen
  PRIVATE assimp::assimp hairlod_warnings)
