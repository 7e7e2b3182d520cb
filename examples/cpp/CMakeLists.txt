# A program that uses foldkit as a library, built against the installed package:
#   cmake --install build --prefix P
#   cmake -S examples/cpp -B example-build -DCMAKE_PREFIX_PATH=P && cmake --build example-build
cmake_minimum_required(VERSION 3.25)
project(fold_model LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(foldkit CONFIG REQUIRED)
message(STATUS "foldkit ${foldkit_VERSION} from ${foldkit_DIR}")
add_executable(fold_model fold_model.cpp)
target_link_libraries(fold_model PRIVATE foldkit::foldkit)
