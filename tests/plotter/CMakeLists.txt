# The libusb transport against a fake Cameo 3 under umockdev (a plain executable: it must be
# able to exit 77, which CTest reports as skipped, when umockdev is not there).
if(UMOCKDEV_FOUND)
  add_executable(test_plotter_umockdev umockdev/usb_transport_umockdev_test.cpp)
  target_link_libraries(test_plotter_umockdev PRIVATE foldkit_plotter PkgConfig::UMOCKDEV
    # Debian links --as-needed, which would drop the preload library nobody calls directly.
    "-Wl,--push-state,--no-as-needed" umockdev-preload "-Wl,--pop-state")
  target_compile_definitions(test_plotter_umockdev PRIVATE
    FOLDKIT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  add_test(NAME plotter.usb_transport_umockdev COMMAND test_plotter_umockdev)
  set_tests_properties(plotter.usb_transport_umockdev PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
    ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0")
endif()
