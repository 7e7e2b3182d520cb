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
else()
  # Still listed, as skipped, so a run without umockdev says what it did not test.
  add_test(NAME plotter.usb_transport_umockdev
    COMMAND sh -c "echo 'SKIP: umockdev (libumockdev-dev) not installed when configured'; exit 77")
  set_tests_properties(plotter.usb_transport_umockdev PROPERTIES SKIP_RETURN_CODE 77)
endif()

# `foldkit plotters` and `foldkit cut --device usb:MODEL` enumerate a fake Cameo 3 described by
# tests/data/plotter/cameo3.umockdev (umockdev-run preloads the usbfs/sysfs emulation).
find_program(UMOCKDEV_RUN umockdev-run)
set(fake_cameo3 ${CMAKE_CURRENT_SOURCE_DIR}/../data/plotter/cameo3.umockdev)
set(two_pieces ${CMAKE_CURRENT_SOURCE_DIR}/../data/layout/two-pieces.layout.json)
if(UMOCKDEV_RUN)
  add_test(NAME plotter.plotters_command_umockdev
    COMMAND ${UMOCKDEV_RUN} -d ${fake_cameo3} -- $<TARGET_FILE:foldkit> plotters)
  set_tests_properties(plotter.plotters_command_umockdev PROPERTIES
    PASS_REGULAR_EXPRESSION "USB 001:002  0b4d:112f  Silhouette Cameo 3 +--device usb:cameo3" TIMEOUT 60)
  add_test(NAME plotter.cut_missing_model_umockdev
    COMMAND ${UMOCKDEV_RUN} -d ${fake_cameo3} -- $<TARGET_FILE:foldkit> cut ${two_pieces} --device usb:cameo4)
  set_tests_properties(plotter.cut_missing_model_umockdev PROPERTIES
    PASS_REGULAR_EXPRESSION "no cameo4 found on USB; found: Silhouette Cameo 3 at 001:002" TIMEOUT 60)
  # Sanitizer build (scripts/test-sanitizers.sh): umockdev-run preloads its library ahead of the
  # ASan runtime, and ASan's log_path segfaults under that preload, so these two keep sanitizer
  # reports on stderr, where a report fails them even though the pass regex ignores exit codes.
  set_tests_properties(plotter.plotters_command_umockdev plotter.cut_missing_model_umockdev PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=1:exitcode=66"
    FAIL_REGULAR_EXPRESSION "Sanitizer|runtime error:")
else()
  foreach(name plotters_command_umockdev cut_missing_model_umockdev)
    add_test(NAME plotter.${name} COMMAND sh -c "echo 'SKIP: umockdev-run not installed'; exit 77")
    set_tests_properties(plotter.${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
