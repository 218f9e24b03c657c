# scalp_tools: the CGAL scalp pipeline and its executable. CGAL stays in this
# folder (and the exact referee) because it is slow to compile.
# CGAL lives in two translation units under cgal/ (each costs ~30 s to compile).
add_library(scalp_cgal STATIC
  cgal/remesh_scalp.cpp
  cgal/sample_surface.cpp
)
target_include_directories(scalp_cgal PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(scalp_cgal PUBLIC hairlod_core PRIVATE CGAL::CGAL Threads::Threads hairlod_warnings)

add_library(scalp_tools_commands STATIC
  builtin_head.cpp
  ccd_benchmark_command.cpp
  ccd_queries.cpp
  collision_queries.cpp
  collision_study.cpp
  compare_collision_command.cpp
  frame_options.cpp
  hair_textures_command.cpp
  inspect_command.cpp
  isolate_head.cpp
  package.cpp
  place_roots.cpp
  poisson_disk.cpp
  plausibility.cpp
  preprocess.cpp
  batch_command.cpp
  character_helpers.cpp
  contact_sheet.cpp
  preprocess_command.cpp
  preprocess_options.cpp
  quality_report.cpp
  render_command.cpp
  root_uniformity.cpp
  separate_scalp.cpp
  study_roots.cpp
  study_roots_command.cpp
  variant_command.cpp
  synth_head_command.cpp
)
target_include_directories(scalp_tools_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scalp_tools_commands
  PUBLIC hairlod_core hairlod_reference hairlod_render scalp_cgal CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE gmp mpfr hairlod_warnings)
target_compile_definitions(scalp_tools_commands PRIVATE HAIRLOD_ASSETS_DEFAULT="${HAIRLOD_ASSETS_DEFAULT}")

add_executable(scalp_tools main.cpp)
target_link_libraries(scalp_tools PRIVATE scalp_tools_commands hairlod_warnings)

# The built-in default head, made by our own code at build time.
set(HAIRLOD_SYNTHETIC_HEAD ${PROJECT_BINARY_DIR}/assets/synthetic_head.obj CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${HAIRLOD_SYNTHETIC_HEAD}
  COMMAND scalp_tools synth-head --out ${HAIRLOD_SYNTHETIC_HEAD}
  DEPENDS scalp_tools
  COMMENT "Generating the synthetic head")
add_custom_target(synthetic_head ALL DEPENDS ${HAIRLOD_SYNTHETIC_HEAD})
