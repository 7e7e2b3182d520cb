# foldkit serve (docs/serve.md): the web app's server library and its command. cpp-httplib is
# Debian's libcpp-httplib-dev (a compiled library since 0.11, found with pkg-config).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # crc32 for the kit zip (zlib1g-dev, a dependency of cpp-httplib)
add_library(foldkit_serve STATIC job_store.cpp model_info.cpp send_to_plotter.cpp serve_app.cpp zip_folder.cpp)
target_include_directories(foldkit_serve PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(foldkit_serve PUBLIC foldkit_options foldkit_kit foldkit_mesh PkgConfig::HTTPLIB ZLIB::ZLIB Threads::Threads
  nlohmann_json::nlohmann_json)
# The command registers itself like every cmd_*.cpp of src/cli (no change to main.cpp).
target_sources(foldkit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_serve.cpp)
target_link_libraries(foldkit PRIVATE foldkit_serve)
