# foldkit serve: the API over HTTP (GoogleTest, in-process server) and the page in a real
# browser (Node + playwright-core driving Debian's chromium headless; docs/serve.md#tests).
add_executable(test_serve serve_api_test.cpp)
target_link_libraries(test_serve PRIVATE foldkit_serve GTest::gtest_main)
gtest_discover_tests(test_serve DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Exit code 77 = skipped (no chromium or no web/node_modules: run `npm ci --prefix web`).
find_program(FOLDKIT_NODE node)
if(FOLDKIT_NODE)
  add_test(NAME serve_browser
           COMMAND ${FOLDKIT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs $<TARGET_FILE:foldkit>)
else()
  add_test(NAME serve_browser COMMAND sh -c "echo 'serve_browser skipped: node is not installed'; exit 77")
endif()
set_tests_properties(serve_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
if(FOLDKIT_SANITIZE)  # the instrumented server is several times slower: a smaller net
  set_tests_properties(serve_browser PROPERTIES ENVIRONMENT "FOLDKIT_BROWSER_FACES=48")
endif()
add_dependencies(test_serve foldkit)
