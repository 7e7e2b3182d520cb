# One static library per stage, each from the .cpp files of its folder.
foldkit_area_library(foldkit_io ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/io)
foldkit_area_library(foldkit_mesh ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/mesh
  foldkit_io OpenMeshCore OpenMeshTools TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json CGAL::CGAL PNG::PNG JPEG::JPEG
  draco::draco meshoptimizer::meshoptimizer)
foldkit_area_library(foldkit_net ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/net
  foldkit_mesh nlohmann_json::nlohmann_json CGAL::CGAL)
# Installed, OMPL is found again by foldkitConfig.cmake, which defines foldkit::ompl_deps the
# same way (cmake/foldkitConfig.cmake.in); the build's own target stays out of the export.
foldkit_area_library(foldkit_fold ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/fold
  foldkit_net $<BUILD_INTERFACE:foldkit_ompl_deps> $<INSTALL_INTERFACE:foldkit::ompl_deps> TBB::tbb nlohmann_json::nlohmann_json)
# OMPL has no CMake targets (see ../shared/docs/dependencies.md); its Boost deps are undeclared.
foldkit_area_library(foldkit_ompl_deps ${CMAKE_CURRENT_SOURCE_DIR}/none
  ${OMPL_LIBRARIES} Boost::filesystem Boost::serialization Boost::system)
target_include_directories(foldkit_ompl_deps SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
foldkit_area_library(foldkit_unfold ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/unfold
  foldkit_fold foldkit_layout foldkit_learn Eigen3::Eigen TBB::tbb)  # layout: print_box, split_to_fit for nets that fit the page; learn: the genetic unfolder (unfolder.hpp)
# The founding paper's method (genetic unfolder, net features, CMA-ES learning, planner APPT).
foldkit_area_library(foldkit_learn ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/learn
  foldkit_fold Eigen3::Eigen TBB::tbb)
# Hinge simulation with Bullet (Debian's libbullet-dev, required: `foldkit simulate` and its
# tests have no Bullet-less variant).
foldkit_area_library(foldkit_simulate ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/simulate
  foldkit_fold PkgConfig::BULLET PkgConfig::CAIRO nlohmann_json::nlohmann_json)
foldkit_area_library(foldkit_layout ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/layout
  foldkit_net CGAL::CGAL nlohmann_json::nlohmann_json)
foldkit_area_library(foldkit_render ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/render
  foldkit_layout foldkit_fold PkgConfig::CAIRO)
foldkit_area_library(foldkit_kit ${CMAKE_CURRENT_SOURCE_DIR}/foldkit/kit
  foldkit_unfold foldkit_learn foldkit_render foldkit_plotter tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(foldkit ${cli_sources})
target_link_libraries(foldkit PRIVATE foldkit_kit foldkit_learn foldkit_simulate foldkit_unfold foldkit_render foldkit_plotter
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The templates' install folder, the CLI's last place to look (src/cli/templates_root.hpp).
target_compile_definitions(foldkit PRIVATE FOLDKIT_INSTALL_TEMPLATES="${CMAKE_INSTALL_FULL_DATADIR}/foldkit/templates")
# Its bash completion and manual pages, and the install rules (src/cli/CMakeLists.txt).
add_subdirectory(cli)

# foldkit serve: the local web app (docs/serve.md); adds cmd_serve.cpp to the foldkit executable.
add_subdirectory(serve)
