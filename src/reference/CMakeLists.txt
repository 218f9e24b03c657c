# hairlod_reference: the referees (exact CGAL here; FCL and libccd to come).
# The simulator never links it. One CGAL translation unit.
add_library(hairlod_reference STATIC exact_cgal.cpp)
target_include_directories(hairlod_reference PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hairlod_reference PUBLIC hairlod_core PRIVATE CGAL::CGAL hairlod_warnings)
