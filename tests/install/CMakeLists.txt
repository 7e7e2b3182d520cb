# The installed package, used the way a user uses it (issue 18): `cmake --install` into a
# prefix under the build folder, then, in clean folders that see only that prefix,
#   install.consumer_example  examples/cpp built with find_package(foldkit) and run on a model
#                             (the PDF must exist and be a PDF)
#   install.headers_alone     every installed header compiled on its own (an installed header
#                             that includes a header left out, or misses an include, fails)
#   install.kit_from_prefix   the installed binary makes a kit with the prefix's templates
# Not in the sanitizer build: its instrumented libraries cannot link into an uninstrumented program.
set(install_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(install_prefix ${install_work}/prefix)
add_test(NAME install.prefix
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${install_prefix}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP foldkit_installed TIMEOUT 120)

add_test(NAME install.consumer_example
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${install_prefix} -DGENERATOR=${CMAKE_GENERATOR}
    -DSOURCE=${PROJECT_SOURCE_DIR}/examples/cpp -DWORK=${install_work}/consumer
    -DMODEL=${PROJECT_SOURCE_DIR}/../shared/models/paper/bunny-128.off
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_example.cmake)
add_test(NAME install.headers_alone
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${install_prefix} -DGENERATOR=${CMAKE_GENERATOR}
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/headers_alone -DWORK=${install_work}/headers
    -P ${CMAKE_CURRENT_SOURCE_DIR}/build_clean.cmake)
add_test(NAME install.kit_from_prefix
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${install_prefix} -DWORK=${install_work}/kit
    -P ${CMAKE_CURRENT_SOURCE_DIR}/kit_from_prefix.cmake)
set_tests_properties(install.consumer_example install.headers_alone install.kit_from_prefix PROPERTIES
  FIXTURES_REQUIRED foldkit_installed TIMEOUT 300 LABELS install)
