# Unit tests mirror the source tree (tests/src/... for src/..., tests/scalp_tools
# for scalp_tools/); CLI tests run the executables through tests/cli/expect.sh.
include(GoogleTest)

add_executable(hairlod_tests
  fuzz/fuzz_targets.cpp
  fuzz/test_fuzz_regressions.cpp
  src/collision/test_approximate_point_scalp.cpp
  src/collision/test_ccd.cpp
  src/collision/test_exact_agreement.cpp
  src/collision/test_hair_broad_phase.cpp
  src/collision/test_point_scalp.cpp
  src/collision/test_segment_segment.cpp
  src/collision/test_surface_crossings.cpp
  src/collision/test_swept_point_scalp.cpp
  src/reference/test_fcl_ccd_referees.cpp
  src/core/test_memory_bandwidth.cpp
  src/core/test_parallel_for.cpp
  src/core/test_sha256.cpp
  src/geometry/test_cut_level_set.cpp
  src/gl/test_hair_textures.cpp
  src/gl/test_package_readers.cpp
  src/geometry/test_detect_units.cpp
  src/geometry/test_estimate_head_frame.cpp
  src/geometry/test_head_frame.cpp
  src/geometry/test_hairline_model.cpp
  src/geometry/test_head_landmarks.cpp
  src/geometry/test_mesh_cleanup.cpp
  src/geometry/test_mesh_topology.cpp
  src/geometry/test_weld_vertices.cpp
  src/io/test_import_mesh.cpp
  src/io/test_atomic_write.cpp
  src/io/test_read_face_list.cpp
  src/io/test_read_hair.cpp
  src/render/test_render_scene.cpp
  src/synth/test_synthetic_head.cpp
  scalp_tools/test_inspect_json.cpp
  scalp_tools/test_groom_hairline.cpp
  scalp_tools/test_hausdorff.cpp
  scalp_tools/test_helper_geometry.cpp
  scalp_tools/test_package.cpp
  scalp_tools/test_plausibility.cpp
  scalp_tools/test_preprocess_heads.cpp
  scalp_tools/test_root_uniformity.cpp
  sim/lod/test_guide_interpolation.cpp
  sim/lod/test_hair_surface.cpp
  sim/lod/test_lod_geometry.cpp
  sim/lod/test_lod_select.cpp
  sim/scene/test_combed_hair.cpp
  sim/scene/test_grow_skeletons.cpp
  sim/scene/test_groom.cpp
  sim/scene/test_head_motion.cpp
  sim/scene/test_lift_roots.cpp
  sim/scene/test_run_scene.cpp
  sim/scene/test_scene.cpp
  sim/scene/test_scene_format.cpp
  sim/scene/test_stepper.cpp
  sim/scene/test_thread_choice.cpp
  sim/studies/test_stability.cpp
)
target_include_directories(hairlod_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairlod_tests PRIVATE scalp_tools_commands hairlod_reference hairlod_sim_cli GTest::gtest_main hairlod_warnings)
target_compile_definitions(hairlod_tests PRIVATE
  HAIRLOD_ASSETS_DEFAULT="${HAIRLOD_ASSETS_DEFAULT}"
  HAIRLOD_ASSIMP_MODELS_DEFAULT="${HAIRLOD_ASSIMP_MODELS}"
  HAIRLOD_SYNTHETIC_HEAD_OBJ="${HAIRLOD_SYNTHETIC_HEAD}"
  HAIRLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAIRLOD_VALIDATE_GLTF_JS="${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate_gltf.js"
  HAIRLOD_GLTF_VALIDATOR_DIR="${PROJECT_BINARY_DIR}/tools/node_modules/gltf-validator")
add_dependencies(hairlod_tests synthetic_head)
gtest_discover_tests(hairlod_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The simulator's physics on its own: linked with nothing but hairlod_physics
# (Eigen, src/collision, OpenMP) and GoogleTest, so it builds and runs where
# GL, GLFW and OpenMesh are not installed; the test after it checks that.
add_executable(hairlod_physics_tests
  sim/physics/test_accuracy.cpp
  sim/physics/test_block_band.cpp
  sim/physics/test_forces.cpp
  sim/physics/test_hair_contact.cpp
  sim/physics/test_hair_crossings.cpp
  sim/physics/test_integrators.cpp
  sim/physics/test_scalp_contact.cpp
)
target_link_libraries(hairlod_physics_tests PRIVATE hairlod_physics GTest::gtest_main hairlod_warnings)
gtest_discover_tests(hairlod_physics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# The collision headers' exactness in a -march=native build (FMA where the
# CPU has it), with the -ffp-contract=off that hairlod_collision pins.
add_executable(hairlod_native_tests src/collision/test_shared_edge_native.cpp)
target_compile_options(hairlod_native_tests PRIVATE -march=native)
target_link_libraries(hairlod_native_tests PRIVATE hairlod_collision GTest::gtest_main hairlod_warnings)
gtest_discover_tests(hairlod_native_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# `make PRESET=asan test` builds and tests in the preset's own folder (it
# built build-asan/ and tested build/).
add_test(NAME make.presets_build_and_test_in_their_own_folder
         COMMAND sh -c "cd '${PROJECT_SOURCE_DIR}' && for p in asan dev; do make -n test PRESET=$p > /dev/null 2>&1 || exit 1; make -n test PRESET=$p | grep -q \"cmake --build build-$p \" && make -n test PRESET=$p | grep -q \"cd build-$p && ctest\" || exit 1; done")

add_test(NAME physics.links_no_gl_glfw_openmesh_assimp
         COMMAND sh -c "! ldd \"$<TARGET_FILE:hairlod_physics_tests>\" | grep -Ei 'libGL|libEGL|glfw|OpenMesh|assimp'")

include(cli/cli_tests.cmake)
