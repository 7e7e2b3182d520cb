# cmake -DPREFIX=... -DWORK=... -P kit_from_prefix.cmake: the installed foldkit makes a small
# kit with the templates of its prefix, not the source tree's. The kit names a material that
# exists only in PREFIX/share/foldkit/templates (copied there as a marker), so the run fails
# unless `kit` looked there; FOLDKIT_TEMPLATES is cleared so that nothing points it elsewhere.
set(templates ${PREFIX}/share/foldkit/templates)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY_FILE ${templates}/materials/card-160gsm.json ${templates}/materials/install-test-card.json)
file(WRITE ${WORK}/one-model.toml "format = \"foldkit-kit\"
version = 1
title = \"Installed\"
paper = \"A4\"
material = \"install-test-card\"

[[models]]
name = \"tetrahedron\"
mesh = \"${PREFIX}/share/foldkit/examples/geometry/tetrahedron.off\"
height_mm = 60
")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=FOLDKIT_TEMPLATES
    ${PREFIX}/bin/foldkit kit ${WORK}/one-model.toml -o ${WORK}/kit
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE ${templates}/materials/install-test-card.json)
if(rc)
  message(FATAL_ERROR "the installed foldkit kit failed (${rc}):\n${out}\n${err}")
endif()
foreach(expected kit.pdf report.json tetrahedron.net.json tetrahedron-p1.gpgl)
  if(NOT EXISTS ${WORK}/kit/${expected})
    message(FATAL_ERROR "the installed foldkit kit did not write ${WORK}/kit/${expected}:\n${out}")
  endif()
endforeach()
message(STATUS "the installed foldkit made a kit with ${templates}")
