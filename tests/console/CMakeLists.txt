# The console: view-model (commands, acks, confirmations, link loss) on the in-process twin,
# command line, ROI editor, preview rendering, and the DDS client (domain 90).
add_executable(superion_console_tests
  batch_session_test.cpp
  command_line_test.cpp
  dds_engine_client_test.cpp
  preview_render_test.cpp
  roi_editor_test.cpp
  view_model_test.cpp)
target_link_libraries(superion_console_tests PRIVATE superion::console superion::transport superion::warnings
                      GTest::gtest_main)
gtest_discover_tests(superion_console_tests DISCOVERY_TIMEOUT 60)

# End to end in tmux against the simulator and the engine (domain 91); skipped without tmux.
add_test(NAME console_tmux_e2e
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/console_tmux_e2e.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR} 91)
set_tests_properties(console_tmux_e2e PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_dependencies(superion_console_tests superion-console superion-engine superion-sim superion-bus)
