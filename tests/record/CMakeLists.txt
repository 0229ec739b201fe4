# superion-record / replay / bag as processes (domains 40..49), and the independent npm reader.
add_executable(superion_record_tests record_test.cpp bounded_queue_test.cpp)
target_include_directories(superion_record_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(superion_record_tests PRIVATE superion::record superion::bag superion::transport superion::warnings
                      GTest::gtest_main GTest::gmock Threads::Threads)

# The npm reader runs from the build tree; its packages are installed there by a CTest fixture.
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/independent_reader)
foreach(f package.json package-lock.json read_bag.mjs)
  configure_file(independent_reader/${f} ${npm_dir}/${f} COPYONLY)
endforeach()
target_compile_definitions(superion_record_tests PRIVATE
  SUPERION_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" SUPERION_NPM_READER_DIR="${npm_dir}")
add_dependencies(superion_record_tests superion-record superion-replay superion-bag superion-bus superion-test-peer)

find_program(NPM_EXECUTABLE npm)
if(NPM_EXECUTABLE)
  add_test(NAME record_npm_install
           COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
           WORKING_DIRECTORY ${npm_dir})
  set_tests_properties(record_npm_install PROPERTIES FIXTURES_SETUP npm_reader TIMEOUT 600)
endif()
gtest_discover_tests(superion_record_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 180 FIXTURES_REQUIRED npm_reader RUN_SERIAL TRUE)
