# The command-line tools run as processes (domains 60..79).
add_executable(superion_apps_tests bus_cli_test.cpp)
target_include_directories(superion_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(superion_apps_tests PRIVATE superion::warnings GTest::gtest_main Threads::Threads)
target_compile_definitions(superion_apps_tests PRIVATE
                           SUPERION_BUS="$<TARGET_FILE:superion-bus>"
                           SUPERION_TEST_PEER="$<TARGET_FILE:superion-test-peer>")
add_dependencies(superion_apps_tests superion-bus superion-test-peer)
gtest_discover_tests(superion_apps_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# superion-eval's tracking evaluation (track --json curves, --tre / --sre / --degrade, plot-success):
# unit tests of its building blocks and the tool run as a process on a generated sequence.
add_executable(superion_eval_tests eval_test.cpp)
target_include_directories(superion_eval_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(superion_eval_tests PRIVATE superion_eval_core superion::warnings opencv_core opencv_imgproc
                      opencv_imgcodecs GTest::gtest_main)
target_compile_definitions(superion_eval_tests PRIVATE SUPERION_EVAL="$<TARGET_FILE:superion-eval>"
                           SUPERION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(superion_eval_tests superion-eval)
gtest_discover_tests(superion_eval_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
