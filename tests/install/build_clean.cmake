# cmake -DPREFIX=... -DGENERATOR=... -DSOURCE=... -DWORK=... -P build_clean.cmake: configures
# and builds the project SOURCE in the empty folder WORK, seeing foldkit only through PREFIX.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring ${SOURCE} against ${PREFIX} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} -j 2 RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building ${SOURCE} against ${PREFIX} failed (${rc})")
endif()
