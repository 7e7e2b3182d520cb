# Every header of an installed foldkit, compiled alone in a translation unit of its own against
# foldkit::foldkit (tests/install/CMakeLists.txt gives PREFIX through CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.25)
project(foldkit_headers_alone LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(foldkit CONFIG REQUIRED)

get_target_property(include_dirs foldkit::mesh INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 installed_include)
file(GLOB_RECURSE headers RELATIVE ${installed_include} ${installed_include}/foldkit/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "no headers under ${installed_include}/foldkit")
endif()
set(sources)
foreach(header ${headers})
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${stem}.cpp)
  file(WRITE ${source} "#include <${header}>\n")
  list(APPEND sources ${source})
endforeach()
list(LENGTH headers count)
message(STATUS "compiling ${count} installed headers alone")
add_library(headers_alone OBJECT ${sources})
target_link_libraries(headers_alone PRIVATE foldkit::foldkit)
# A header that only compiles after another one, or that warns, is a header to fix (the
# installed include folder would be a -isystem one, which silences warnings).
set_target_properties(headers_alone PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
# -O0: the point is that each header parses alone; optimising its inline functions only costs time.
target_compile_options(headers_alone PRIVATE -Wall -Wextra -Werror -Wno-unused-parameter -O0)
