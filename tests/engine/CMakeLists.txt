# The engine: configuration (unit), its inputs in process (domains 100..105), and the whole system
# on the simulated world (processes, domains 80..89).
add_executable(superion_engine_tests engine_config_test.cpp engine_inputs_test.cpp engine_process_test.cpp
               operator_guard_test.cpp frame_pool_test.cpp)
target_include_directories(superion_engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
                           ${PROJECT_SOURCE_DIR}/engine/runtime/src)
target_link_libraries(superion_engine_tests PRIVATE superion::runtime superion::transport superion::bag superion::sim
                      superion::warnings GTest::gtest_main GTest::gmock Threads::Threads opencv_imgcodecs)
target_compile_definitions(superion_engine_tests PRIVATE SUPERION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SUPERION_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(superion_engine_tests superion-engine superion-sim superion-demo)
# Whole-system runs are timing-sensitive on a 2-core machine: they run alone.
gtest_discover_tests(superion_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
