cmake_minimum_required(VERSION 3.25)
project(hairlod VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Level-of-detail hair: scalp preprocessing, simulation, collision studies")

# C++20 everywhere. FCL's pkg-config file adds -std=c++11, so FCL comes in
# through its CMake config (no -std flag) and the standard is set here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# ---------------------------------------------------------------------------
# Dependencies. Each missing one stops configure with the Debian package that
# provides it (`make deps` installs them all; the list lives in the Makefile).
function(hairlod_missing what debian_package)
  message(FATAL_ERROR
    "hairlod: ${what} was not found. Install the Debian package "
    "'${debian_package}' (sudo apt-get install ${debian_package}), "
    "or run 'make deps' to install every dependency.")
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  hairlod_missing("Eigen3" "libeigen3-dev")
endif()
find_package(assimp QUIET)
if(NOT TARGET assimp::assimp)
  hairlod_missing("assimp" "libassimp-dev")
endif()
find_package(nlohmann_json 3 QUIET)
if(NOT TARGET nlohmann_json::nlohmann_json)
  hairlod_missing("nlohmann_json" "nlohmann-json3-dev")
endif()
find_package(CLI11 QUIET)
if(NOT TARGET CLI11::CLI11)
  hairlod_missing("CLI11" "libcli11-dev")
endif()
find_package(GTest QUIET)
if(NOT TARGET GTest::gtest_main)
  hairlod_missing("GoogleTest" "libgtest-dev")
endif()
find_package(OpenMesh QUIET)
if(NOT TARGET OpenMeshCore)
  hairlod_missing("OpenMesh" "libopenmesh-dev")
endif()
find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  hairlod_missing("pkg-config" "pkg-config")
endif()
pkg_check_modules(CCD QUIET IMPORTED_TARGET ccd)
if(NOT CCD_FOUND)
  hairlod_missing("libccd" "libccd-dev")
endif()
pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet)
if(NOT BULLET_FOUND)
  hairlod_missing("Bullet (the soft-body peer of hairsim bench bullet)" "libbullet-dev")
endif()
pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
if(NOT STB_FOUND)
  hairlod_missing("stb" "libstb-dev")
endif()
find_package(TinyGLTF QUIET CONFIG)
if(NOT TARGET TinyGLTF::TinyGLTF)
  hairlod_missing("tinygltf" "libtinygltf-dev")
endif()
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
if(NOT TARGET OpenGL::EGL OR NOT TARGET OpenGL::OpenGL)
  hairlod_missing("OpenGL and EGL (libglvnd)" "libegl-dev libopengl-dev libgl-dev")
endif()
find_package(glfw3 3.3 QUIET CONFIG)
if(NOT TARGET glfw)
  hairlod_missing("GLFW 3.3 (hairsim view's window)" "libglfw3-dev")
endif()
find_package(fcl 0.7 QUIET CONFIG)
if(NOT TARGET fcl)
  hairlod_missing("FCL 0.7" "libfcl-dev")
endif()
# CGAL is header-only but needs GMP and MPFR for its exact kernels.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 QUIET)
if(NOT TARGET CGAL::CGAL)
  hairlod_missing("CGAL 5.5" "libcgal-dev")
endif()
find_path(HAIRLOD_MPFR_INCLUDE mpfr.h)
if(NOT HAIRLOD_MPFR_INCLUDE)
  hairlod_missing("MPFR (for CGAL's exact kernel)" "libmpfr-dev")
endif()

# ---------------------------------------------------------------------------
# Warnings as an interface target, linked by every project target.
add_library(hairlod_warnings INTERFACE)
target_compile_options(hairlod_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough)

# Where the real test data is: ../shared/assets beside the checkout unless
# HAIRLOD_ASSETS says otherwise (also overridable at test time).
set(HAIRLOD_ASSETS_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Folder holding heads/lee_perry_smith.obj (shared test data)")
set(HAIRLOD_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH
    "Debian's assimp-testmodels folder")

add_subdirectory(src)
add_subdirectory(scalp_tools)
add_subdirectory(sim)

# The fuzz preset (clang, libFuzzer): only the fuzz targets are built (`make fuzz`).
option(HAIRLOD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(HAIRLOD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Our own switch: a dependency's config sets BUILD_TESTING off behind our back.
option(HAIRLOD_TESTS "Build the test suite" ON)
if(HAIRLOD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
