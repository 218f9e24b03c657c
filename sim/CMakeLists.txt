# hairsim: skeletons, forces, integrators, LOD geometry. Never links CGAL.
add_library(hairlod_sim STATIC
  bench_stability.cpp
  bench_table1.cpp
  cluster_surface.cpp
  forces.cpp
  grow_skeletons.cpp
  guides_command.cpp
  guide_interpolation.cpp
  hair_contact.cpp
  hair_geometry.cpp
  hair_view.cpp
  head_motion.cpp
  integrators.cpp
  lod_geometry.cpp
  lod_plan.cpp
  lod_select.cpp
  plan_command.cpp
  run_command.cpp
  run_scene.cpp
  scalp_contact.cpp
  scene.cpp
  scene_sim.cpp
  stability_command.cpp
  strip_surface.cpp
  table1_command.cpp
  view_command.cpp
)
target_include_directories(hairlod_sim PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairlod_sim PUBLIC hairlod_core hairlod_render CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE hairlod_warnings OpenMP::OpenMP_CXX OpenMeshCore glfw OpenGL::OpenGL)

add_executable(hairsim main.cpp)
target_link_libraries(hairsim PRIVATE hairlod_sim CLI11::CLI11 hairlod_warnings)
