# Developer tools that are not part of the foldkit library or CLI.

# make_examples: regenerates the bundled example meshes in examples/ from the project's own
# code (implicit organ shapes meshed and remeshed with CGAL; polyhedra built from their vertices).
file(GLOB make_examples_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_examples/*.cpp)
add_executable(make_examples ${make_examples_sources})
target_link_libraries(make_examples PRIVATE foldkit_mesh foldkit_io CGAL::CGAL PkgConfig::CAIRO)
target_include_directories(make_examples PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The kit tests regenerate the examples and compare them with the committed files.
if(TARGET test_kit)
  target_compile_definitions(test_kit PRIVATE FOLDKIT_MAKE_EXAMPLES="$<TARGET_FILE:make_examples>")
  add_dependencies(test_kit make_examples foldkit)  # the kit command tests run the CLI
endif()
