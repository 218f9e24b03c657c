# hairsim, in folders by the data's path; each folder a library with only
# what it needs. Never links CGAL.
#   physics  state, forces, integrators, contacts: Eigen and src/collision only
#   scene    the scene file, head motion, growing skeletons, the stepper
#   lod      levels of detail: geometry, selection, guides, how hair is drawn
#   studies  Table 1, the stability study, the level plan, scale
#   cli      the commands and hairsim's main
set(HAIRLOD_SIM_INCLUDES ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)

add_library(hairlod_physics STATIC
  physics/accuracy.cpp
  physics/block_band.cpp
  physics/contact_passes.cpp
  physics/forces.cpp
  physics/hair_contact.cpp
  physics/hair_crossings.cpp
  physics/hair_support.cpp
  physics/integrators.cpp
  physics/rest_shape.cpp
  physics/scalp_contact.cpp
)
target_include_directories(hairlod_physics PUBLIC ${HAIRLOD_SIM_INCLUDES})
target_link_libraries(hairlod_physics PUBLIC hairlod_collision Eigen3::Eigen PRIVATE hairlod_warnings)

add_library(hairlod_scene STATIC
  scene/bind_groom.cpp
  scene/blow_up.cpp
  scene/comb_field.cpp
  scene/grow_skeletons.cpp
  scene/head_motion.cpp
  scene/lift_roots.cpp
  scene/run_scene.cpp
  scene/scene.cpp
  scene/scene_keys.cpp
  scene/scene_sim.cpp
  scene/stepper.cpp
)
target_include_directories(hairlod_scene PUBLIC ${HAIRLOD_SIM_INCLUDES})
target_link_libraries(hairlod_scene PUBLIC hairlod_physics hairlod_core nlohmann_json::nlohmann_json
  PRIVATE hairlod_warnings)

add_library(hairlod_lod STATIC
  lod/cluster_surface.cpp
  lod/guide_interpolation.cpp
  lod/hair_geometry.cpp
  lod/hair_view.cpp
  lod/lod_geometry.cpp
  lod/lod_select.cpp
  lod/strip_surface.cpp
)
target_include_directories(hairlod_lod PUBLIC ${HAIRLOD_SIM_INCLUDES})
target_link_libraries(hairlod_lod PUBLIC hairlod_scene hairlod_render PRIVATE OpenMeshCore hairlod_warnings)

add_library(hairlod_studies STATIC
  studies/bench_stability.cpp
  studies/bench_bullet.cpp
  studies/bench_scale.cpp
  studies/bench_table1.cpp
  studies/lod_plan.cpp
)
target_include_directories(hairlod_studies PUBLIC ${HAIRLOD_SIM_INCLUDES})
target_link_libraries(hairlod_studies PUBLIC hairlod_lod hairlod_scene hairlod_physics PRIVATE PkgConfig::BULLET hairlod_warnings)

add_library(hairlod_sim_cli STATIC
  cli/bullet_command.cpp
  cli/groom_command.cpp
  cli/guides_command.cpp
  cli/hair_export.cpp
  cli/plan_command.cpp
  cli/run_command.cpp
  cli/scale_command.cpp
  cli/stability_command.cpp
  cli/table1_command.cpp
  cli/view_command.cpp
)
target_include_directories(hairlod_sim_cli PUBLIC ${HAIRLOD_SIM_INCLUDES})
target_link_libraries(hairlod_sim_cli PUBLIC hairlod_studies CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE glfw OpenGL::OpenGL hairlod_warnings)

add_executable(hairsim cli/main.cpp)
target_link_libraries(hairsim PRIVATE hairlod_sim_cli CLI11::CLI11 hairlod_warnings)
