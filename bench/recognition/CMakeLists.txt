# Google Benchmarks of engine/recognition (docs/recognition.md): the own ICP against stock
# pcl::IterativeClosestPoint on the same clouds in the same run (speed-up and the error each
# reaches), a tracking step and a detection on 640x480 organised clouds, the pre-processing.
# Run `cmake --build . --target bench-recognition` or bin/superion_recognition_bench; one core.
# The milk cases use ../shared/data (SUPERION_DATA_DIR) and are left out without it.
find_package(benchmark REQUIRED)
find_package(PCL REQUIRED COMPONENTS common kdtree search registration)
add_executable(superion_recognition_bench recognition_bench.cpp)
target_include_directories(superion_recognition_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(superion_recognition_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(superion_recognition_bench PRIVATE SUPERION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(superion_recognition_bench PRIVATE superion::recognition superion::warnings benchmark::benchmark
                      ${PCL_COMMON_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
                      ${PCL_REGISTRATION_LIBRARIES})
add_custom_target(bench-recognition
  COMMAND $<TARGET_FILE:superion_recognition_bench> --benchmark_format=json
  DEPENDS superion_recognition_bench
  USES_TERMINAL
  COMMENT "recognition benchmarks (one core)")
add_dependencies(bench bench-recognition)
