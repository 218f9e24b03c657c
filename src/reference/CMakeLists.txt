# hairlod_reference: the referees (exact CGAL, FCL, libccd).
# The simulator never links it. One CGAL translation unit.
add_library(hairlod_reference STATIC ccd_referee.cpp exact_cgal.cpp fcl_continuous.cpp fcl_referee.cpp)
target_include_directories(hairlod_reference PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairlod_reference PUBLIC hairlod_core PRIVATE CGAL::CGAL fcl PkgConfig::CCD hairlod_warnings)
