# Google Benchmarks of engine/vision (docs/vision.md). Run `cmake --build . --target bench-vision`
# or bin/superion_vision_bench directly; generated images only, one core.
find_package(benchmark REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_executable(superion_vision_bench vision_bench.cpp)
# engine/vision/src: the background-aware filter's own benchmark (an internal helper).
target_include_directories(superion_vision_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision
                           ${PROJECT_SOURCE_DIR}/engine/vision/src)
target_link_libraries(superion_vision_bench PRIVATE superion::vision superion::warnings opencv_core opencv_imgproc
                      benchmark::benchmark)
add_custom_target(bench-vision
  COMMAND $<TARGET_FILE:superion_vision_bench> --benchmark_format=json
  DEPENDS superion_vision_bench
  USES_TERMINAL
  COMMENT "vision benchmarks (one core)")
add_dependencies(bench bench-vision)
