# Fuzz targets (libFuzzer), built by the fuzz preset only (clang: `make fuzz`):
# fuzz_NAME for every target of fuzz_targets.cpp, and fuzz_seeds, which
# writes their seed corpus. The same checks run on every committed input of
# regressions/ in the unit tests (test_fuzz_regressions.cpp).
set(HAIRLOD_FUZZ_TARGETS scene manifest package gl_raw mask face_list hair usc_hair)

add_library(hairlod_fuzz_checks STATIC fuzz_targets.cpp)
target_include_directories(hairlod_fuzz_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairlod_fuzz_checks PUBLIC hairlod_scene hairlod_core PRIVATE hairlod_warnings)

add_custom_target(fuzz_all)
foreach(t IN LISTS HAIRLOD_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_main.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE HAIRLOD_FUZZ_TARGET="${t}")
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE hairlod_fuzz_checks)
  add_dependencies(fuzz_all fuzz_${t})
endforeach()

add_executable(fuzz_seeds make_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE hairlod_core PkgConfig::STB hairlod_warnings)
add_dependencies(fuzz_all fuzz_seeds)
