# hairsim: skeletons, forces, integrators, LOD geometry. Never links CGAL.
add_library(hairlod_sim STATIC
  forces.cpp
  grow_skeletons.cpp
  integrators.cpp
  scalp_contact.cpp
)
target_include_directories(hairlod_sim PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairlod_sim PUBLIC hairlod_core PRIVATE hairlod_warnings)

add_executable(hairsim main.cpp)
target_link_libraries(hairsim PRIVATE hairlod_sim CLI11::CLI11 hairlod_warnings)
