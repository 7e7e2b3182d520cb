# cmake -DPREFIX=... -DGENERATOR=... -DSOURCE=examples/cpp -DWORK=... -DMODEL=... -P consumer_example.cmake:
# builds the example against the installed package in a clean folder, runs it on MODEL and
# checks that it wrote a PDF.
include(${CMAKE_CURRENT_LIST_DIR}/build_clean.cmake)
set(pdf ${WORK}/model.pdf)
execute_process(COMMAND ${WORK}/fold_model ${MODEL} ${pdf} 100 RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "fold_model ${MODEL} ${pdf} failed (${rc})")
endif()
if(NOT EXISTS ${pdf})
  message(FATAL_ERROR "fold_model did not write ${pdf}")
endif()
file(READ ${pdf} magic LIMIT 4 HEX)
if(NOT magic STREQUAL "25504446")  # %PDF
  message(FATAL_ERROR "${pdf} is not a PDF (its first bytes are ${magic}, not %PDF)")
endif()
file(SIZE ${pdf} bytes)
message(STATUS "${pdf}: a PDF of ${bytes} bytes")
