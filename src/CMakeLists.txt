# hairlod_threads: the pool every parallel loop runs on (core/parallel_for.h)
# with the busy processes of --contend and the memory bandwidth probe; below
# everything else.
find_package(Threads REQUIRED)
add_library(hairlod_threads STATIC
  core/busy_processes.cpp
  core/memory_bandwidth.cpp
  core/parallel_for.cpp
)
target_include_directories(hairlod_threads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairlod_threads PUBLIC Threads::Threads PRIVATE hairlod_warnings)

# hairlod_collision: our own collision methods, on Eigen alone (and
# header-only geometry types): the simulator's physics links only this.
add_library(hairlod_collision STATIC
  collision/ccd.cpp
  collision/hair_broad_phase.cpp
  collision/point_scalp.cpp
  collision/rough_rectangles.cpp
  collision/sdf_grid.cpp
  collision/segment_box.cpp
  collision/segment_segment.cpp
  collision/surface_crossings.cpp
  collision/swept_point_scalp.cpp
)
target_include_directories(hairlod_collision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairlod_collision PUBLIC hairlod_threads Eigen3::Eigen PRIVATE hairlod_warnings)
# segment_triangle.h's exactness needs fl(xy - zw) = -fl(zw - xy): no
# contraction into FMA, for every source that includes its headers (GCC
# contracts by default where the target has FMA: -march=native, ARM).
target_compile_options(hairlod_collision PUBLIC -ffp-contract=off)

# hairlod_core: geometry types, import, I/O. No CGAL here (it lives in
# scalp_tools/ and reference/).
add_library(hairlod_core STATIC
  core/interrupt.cpp
  core/sha256.cpp
  geometry/collapse_short_border_edges.cpp
  geometry/cross_sections.cpp
  gl/gl_buffers.cpp
  gl/hair_textures.cpp
  gl/read_gl_raw.cpp
  gl/read_glb.cpp
  gl/read_manifest.cpp
  gl/read_package.cpp
  gl/tiny_gltf.cpp
  gl/write_gl_raw.cpp
  gl/write_glb.cpp
  geometry/cut_level_set.cpp
  geometry/detect_units.cpp
  geometry/estimate_head_frame.cpp
  geometry/surface_samples.cpp
  geometry/hairline_model.cpp
  geometry/head_landmarks.cpp
  geometry/flip_to_improve_angles.cpp
  geometry/head_frame.cpp
  geometry/mesh_topology.cpp
  geometry/select_skin.cpp
  geometry/triangle_quality.cpp
  geometry/vertex_normals.cpp
  geometry/weld_vertices.cpp
  io/atomic_write.cpp
  io/import_mesh.cpp
  io/precheck_file.cpp
  io/read_face_list.cpp
  io/read_groom.cpp
  io/read_hair.cpp
  io/read_usc_hair.cpp
  io/read_image.cpp
  io/run_plot.cpp
  io/staged_folder.cpp
  io/stb_image.cpp
  io/write_hair.cpp
  io/write_obj.cpp
  io/write_png.cpp
  io/write_usda.cpp
  synth/synthetic_head.cpp
)
target_include_directories(hairlod_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairlod_core
  PUBLIC hairlod_collision Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp PkgConfig::STB hairlod_warnings)
target_compile_definitions(hairlod_core PRIVATE
  HAIRLOD_PLOT_SCRIPT_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/plot/plot.py")

add_subdirectory(reference)
add_subdirectory(render)
