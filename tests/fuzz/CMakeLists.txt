# libFuzzer targets, one per parser (see scripts/fuzz.sh, which configures a separate clang
# build with -fsanitize=fuzzer-no-link,address,undefined for the libraries these link).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FOLDKIT_FUZZ needs clang++ (g++ has no -fsanitize=fuzzer): "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ or run scripts/fuzz.sh")
endif()
set(FOLDKIT_FUZZ_TARGETS obj polygon gltf draco meshopt net layout kit gpgl)
foreach(target ${FOLDKIT_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_obj PRIVATE foldkit_mesh)
target_link_libraries(fuzz_polygon PRIVATE foldkit_mesh)
target_link_libraries(fuzz_gltf PRIVATE foldkit_mesh)
# foldkit_mesh brings Draco and meshoptimizer (the decoders under test).
target_link_libraries(fuzz_draco PRIVATE foldkit_mesh)
target_link_libraries(fuzz_meshopt PRIVATE foldkit_mesh)
# Seeds for fuzz_draco/fuzz_meshopt from the real encoders (scripts/fuzz.sh runs it).
add_executable(make_compressed_seeds make_compressed_seeds.cpp)
target_link_libraries(make_compressed_seeds PRIVATE foldkit_mesh)
target_link_libraries(fuzz_net PRIVATE foldkit_net)
target_link_libraries(fuzz_layout PRIVATE foldkit_plotter)
target_link_libraries(fuzz_gpgl PRIVATE foldkit_plotter)
# Only the kit reader itself: foldkit_kit would drag in every stage.
target_sources(fuzz_kit PRIVATE ${PROJECT_SOURCE_DIR}/src/foldkit/kit/read_kit_spec.cpp)
target_include_directories(fuzz_kit PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_kit PRIVATE foldkit_io tomlplusplus::tomlplusplus)
