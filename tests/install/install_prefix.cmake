# cmake -DBUILD_DIR=... -DPREFIX=... -P install_prefix.cmake: a fresh install of BUILD_DIR into
# PREFIX, then a look at what it holds (public headers in, internal ones out, the package).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
  OUTPUT_QUIET RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc})")
endif()
foreach(expected bin/foldkit include/foldkit/unfold/unfold.hpp include/foldkit/mesh/triangle_mesh.hpp
    include/foldkit/plotter/material.hpp lib/libfoldkit_mesh.a lib/libfoldkit_kit.a
    lib/cmake/foldkit/foldkitConfig.cmake lib/cmake/foldkit/foldkitConfigVersion.cmake
    lib/cmake/foldkit/foldkitTargets.cmake share/foldkit/templates/paper/a4.json
    share/foldkit/templates/materials share/foldkit/web/index.html
    share/foldkit/templates/kits/human-organs.toml share/foldkit/templates/kits/../../examples/organs/heart.obj)
  if(NOT EXISTS ${PREFIX}/${expected})
    message(FATAL_ERROR "${PREFIX}/${expected}: not installed")
  endif()
endforeach()
# Helpers of one stage stay internal.
foreach(internal include/foldkit/mesh/collapse_guard.hpp include/foldkit/render/cairo_canvas.hpp
    include/foldkit/io/atomic_file.hpp include/foldkit/layout/pack_pages.hpp)
  if(EXISTS ${PREFIX}/${internal})
    message(FATAL_ERROR "${PREFIX}/${internal}: an internal header was installed")
  endif()
endforeach()
file(GLOB_RECURSE headers RELATIVE ${PREFIX}/include ${PREFIX}/include/*.hpp)
list(LENGTH headers count)
message(STATUS "installed ${count} public headers into ${PREFIX}/include")
