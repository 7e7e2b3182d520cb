cmake_minimum_required(VERSION 3.25)
project(foldkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(FOLDKIT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FOLDKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOLDKIT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# CI builds with FOLDKIT_WERROR=ON (scripts/build.sh reads $FOLDKIT_WERROR, .ci/run sets it) so
# that a new warning fails the job; off by default, since another compiler's new warnings should
# not stop someone building foldkit.
option(FOLDKIT_WERROR "Treat compiler warnings in foldkit's own code as errors (CI)" OFF)

# ccache (when installed) makes rebuilds in a second build directory of the same tree, and CI
# runs on a machine that keeps its cache, cheap; it never changes what is built.
find_program(FOLDKIT_CCACHE ccache)
if(FOLDKIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FOLDKIT_CCACHE}")
endif()

find_package(PkgConfig REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(draco CONFIG REQUIRED)          # KHR_draco_mesh_compression (libdraco-dev)
find_package(meshoptimizer CONFIG REQUIRED)  # EXT_meshopt_compression (libmeshoptimizer-dev)
find_package(PNG REQUIRED)   # texture images (libpng-dev)
find_package(JPEG REQUIRED)  # texture images (libjpeg62-turbo-dev)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem serialization system)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg cairo-png)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)  # foldkit simulate (libbullet-dev)
pkg_check_modules(UMOCKDEV IMPORTED_TARGET umockdev-1.0)

# Warnings and sanitizers live on this interface target; every foldkit target links it.
add_library(foldkit_options INTERFACE)
target_compile_options(foldkit_options INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
target_compile_definitions(foldkit_options INTERFACE
  FOLDKIT_VERSION="${PROJECT_VERSION}"
  FOLDKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOLDKIT_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
if(FOLDKIT_WERROR)
  target_compile_options(foldkit_options INTERFACE -Werror)
endif()
if(FOLDKIT_SANITIZE)
  target_compile_options(foldkit_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(foldkit_options INTERFACE -fsanitize=address,undefined)
  # GCC's -Wmaybe-uninitialized is unreliable on sanitizer-instrumented code (its manual says
  # -fsanitize=address may cause false positives): at -O1 GCC 12 reports CGAL's Epic_converter
  # and libstdc++ internals here that the plain -O3 build never reports. Only this one warning
  # is off, and only in the sanitized build, so -Werror can hold for every other warning there.
  target_compile_options(foldkit_options INTERFACE -Wno-maybe-uninitialized)
endif()

include(GNUInstallDirs)
# foldkit_area_library(NAME DIR DEPS...): a static library from every .cpp in DIR.
function(foldkit_area_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    # Warnings and the source-tree paths are for foldkit's own build, not for its users.
    target_link_libraries(${name} PUBLIC $<BUILD_INTERFACE:foldkit_options> ${ARGN})
  else()  # a stage not written yet: headers only
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${name} INTERFACE $<BUILD_INTERFACE:foldkit_options> ${ARGN})
  endif()
endfunction()

add_subdirectory(src)
add_subdirectory(plotter)

# The Python module (python/, docs/python.md): skipped with a message when pybind11 is missing,
# and in the sanitizer build (an instrumented module cannot be loaded by an uninstrumented python).
if(NOT FOLDKIT_SANITIZE)
  add_subdirectory(python)
endif()
# cmake --install: binary, templates, web page, public headers, libraries, CMake package.
include(cmake/FoldkitInstall.cmake)

if(FOLDKIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  # The installed package, used from a clean folder (tests/install), and the Python module.
  if(NOT FOLDKIT_SANITIZE)
    add_subdirectory(tests/install)
    if(TARGET foldkit_python)
      add_subdirectory(tests/python)
    endif()
  endif()
endif()
if(FOLDKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(tools)
