# libFuzzer targets, one per loader family (see scripts/fuzz.sh, which configures a separate
# clang build with -fsanitize=fuzzer-no-link,address for the libraries these link).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FOLDKIT_FUZZ needs clang++ (g++ has no -fsanitize=fuzzer): "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ or run scripts/fuzz.sh")
endif()
foreach(target obj polygon gltf)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE foldkit_mesh)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
endforeach()
