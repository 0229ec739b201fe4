# Fault injection across two hosts made of network namespaces and a veth pair (root only; the
# tests skip without it), and floods at the engine on loopback. Domains 120..129. Whole-system runs: alone, with generous timeouts.
add_executable(fault_probe fault_probe.cpp)
target_link_libraries(fault_probe PRIVATE superion::transport superion::warnings)

add_executable(superion_fault_tests fault_injection_test.cpp flood_test.cpp)
target_include_directories(superion_fault_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(superion_fault_tests PRIVATE superion::bag superion::transport superion::warnings GTest::gtest_main GTest::gmock)
target_compile_definitions(superion_fault_tests PRIVATE SUPERION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SUPERION_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(superion_fault_tests fault_probe superion-engine superion-sim superion-console superion-record)
gtest_discover_tests(superion_fault_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_executable(link_emulator link_emulator.cpp)
target_link_libraries(link_emulator PRIVATE superion::warnings)
add_dependencies(superion_fault_tests link_emulator)
