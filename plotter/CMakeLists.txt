# foldkit_plotter: cut jobs, path planning, GPGL/HPGL encoders, transports, mock device.
include(GNUInstallDirs)
file(GLOB plotter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foldkit_plotter STATIC ${plotter_sources})
target_include_directories(foldkit_plotter PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foldkit_plotter PUBLIC $<BUILD_INTERFACE:foldkit_options> foldkit_io
  PRIVATE PkgConfig::LIBUSB PkgConfig::CAIRO nlohmann_json::nlohmann_json)
# Where `make install` puts the templates; find_templates_dir() looks there last.
target_compile_definitions(foldkit_plotter PRIVATE
  FOLDKIT_INSTALL_TEMPLATES="${CMAKE_INSTALL_FULL_DATADIR}/foldkit/templates")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/materials
  DESTINATION ${CMAKE_INSTALL_DATADIR}/foldkit/templates)
