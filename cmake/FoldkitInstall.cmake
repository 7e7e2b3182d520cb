# What `cmake --install BUILD --prefix P` puts in P besides the binary, its completion and man
# pages (src/cli/CMakeLists.txt) and the material templates (plotter/CMakeLists.txt):
#   include/foldkit/<stage>/*.hpp     the public headers (cmake/FoldkitPublicHeaders.cmake)
#   lib/libfoldkit_<stage>.a          one static library per stage
#   lib/cmake/foldkit/                foldkitConfig.cmake, its version file, the exported targets
#   share/foldkit/templates/          paper presets and kits (materials come from plotter/)
#   share/foldkit/examples/           the example meshes the kits name
#   share/foldkit/web/                foldkit serve's page, with the parts of three.js it loads
# Users write find_package(foldkit CONFIG REQUIRED) and link foldkit::foldkit (docs/library.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(${CMAKE_CURRENT_LIST_DIR}/FoldkitPublicHeaders.cmake)

# foldkit::foldkit: every stage, for users who do not want to pick (the per-stage targets are
# exported too, as foldkit::mesh, foldkit::unfold, ...).
set(FOLDKIT_STAGE_LIBRARIES foldkit_io foldkit_mesh foldkit_net foldkit_fold foldkit_unfold foldkit_learn
  foldkit_simulate foldkit_layout foldkit_render foldkit_plotter foldkit_kit)
add_library(foldkit_library INTERFACE)
target_link_libraries(foldkit_library INTERFACE ${FOLDKIT_STAGE_LIBRARIES})
set_target_properties(foldkit_library PROPERTIES EXPORT_NAME foldkit)
add_library(foldkit::foldkit ALIAS foldkit_library)
foreach(lib ${FOLDKIT_STAGE_LIBRARIES})
  string(REPLACE "foldkit_" "" stage ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${stage})
  # Position-independent, so that the Python module (a shared object, python/) and users' own
  # shared libraries can link them. Not in the sanitizer build, which builds no module.
  # -fno-semantic-interposition: nothing interposes a static library's functions, and without
  # it -fPIC stops GCC inlining them within the library (PIE, the default before, did not).
  if(NOT FOLDKIT_SANITIZE)
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()

install(TARGETS ${FOLDKIT_STAGE_LIBRARIES} foldkit_library EXPORT foldkitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(header ${FOLDKIT_PUBLIC_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
endforeach()
foreach(header ${FOLDKIT_PUBLIC_PLOTTER_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/plotter/include/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
endforeach()

set(FOLDKIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/foldkit)
install(EXPORT foldkitTargets NAMESPACE foldkit:: DESTINATION ${FOLDKIT_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/foldkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/foldkitConfig.cmake INSTALL_DESTINATION ${FOLDKIT_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/foldkitConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/foldkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/foldkitConfigVersion.cmake
  DESTINATION ${FOLDKIT_CMAKE_DIR})

# Templates besides the materials: the paper presets layout_net's paper names resolve to, and
# the kits, with the example meshes they name (../../examples/organs/heart.obj from a kit file
# resolves to share/foldkit/examples/ as it does in the source tree).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/paper ${PROJECT_SOURCE_DIR}/templates/kits
  DESTINATION ${CMAKE_INSTALL_DATADIR}/foldkit/templates)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/organs ${PROJECT_SOURCE_DIR}/examples/geometry
  DESTINATION ${CMAKE_INSTALL_DATADIR}/foldkit/examples)

# foldkit serve's page. three.js comes from web/node_modules when `npm ci` has run there
# (scripts/install-deps.sh); only the files the page imports are installed (not 18 MB).
set(FOLDKIT_WEB_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/foldkit/web)
install(FILES ${PROJECT_SOURCE_DIR}/web/index.html ${PROJECT_SOURCE_DIR}/web/app.js ${PROJECT_SOURCE_DIR}/web/style.css
  DESTINATION ${FOLDKIT_WEB_INSTALL_DIR})
set(three ${PROJECT_SOURCE_DIR}/web/node_modules/three)
if(EXISTS ${three}/build/three.module.js)
  install(FILES ${three}/LICENSE ${three}/package.json DESTINATION ${FOLDKIT_WEB_INSTALL_DIR}/node_modules/three)
  install(FILES ${three}/build/three.module.js ${three}/build/three.core.js
    DESTINATION ${FOLDKIT_WEB_INSTALL_DIR}/node_modules/three/build)
  foreach(addon controls/OrbitControls.js loaders/GLTFLoader.js utils/BufferGeometryUtils.js utils/SkeletonUtils.js)
    get_filename_component(folder ${addon} DIRECTORY)
    install(FILES ${three}/examples/jsm/${addon} DESTINATION ${FOLDKIT_WEB_INSTALL_DIR}/node_modules/three/examples/jsm/${folder})
  endforeach()
else()
  message(STATUS "foldkit: web/node_modules/three is missing (npm ci in web/): the installed page will have no 3D view")
endif()
# The installed binary serves the installed page when the source tree's is not there.
target_compile_definitions(foldkit PRIVATE FOLDKIT_INSTALL_WEB="${CMAKE_INSTALL_FULL_DATADIR}/foldkit/web")
