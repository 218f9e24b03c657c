# hairsim: skeletons, forces, integrators, LOD geometry. Never links CGAL.
add_executable(hairsim main.cpp)
target_include_directories(hairsim PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairsim PRIVATE hairlod_core CLI11::CLI11 hairlod_warnings)
