# Unit tests of engine/vision (one file per concept) and a quick real-data check on Oxford graf
# (skipped without the data folder).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(superion_vision_tests
  background_aware_filter_test.cpp
  color_histogram_test.cpp
  correlation_test.cpp
  descriptor_index_test.cpp
  detector_test.cpp
  fhog_test.cpp
  frame_test.cpp
  guided_matching_test.cpp
  homography_test.cpp
  image_window_test.cpp
  otb_groundtruth_test.cpp
  phog_test.cpp
  quad_test.cpp
  real_data_test.cpp
  sift_features_test.cpp
  target_model_test.cpp
  target_tracker_test.cpp
  track_metrics_test.cpp
  tracker_sequences_test.cpp
  tracker_test.cpp)
# engine/vision/src: the tests of internal helpers (image_window.h).
target_include_directories(superion_vision_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/engine/vision/src)
target_link_libraries(superion_vision_tests PRIVATE
  superion::vision
  superion::warnings
  opencv_core
  opencv_imgproc
  opencv_imgcodecs
  GTest::gtest_main)
target_compile_definitions(superion_vision_tests PRIVATE SUPERION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(superion_vision_tests DISCOVERY_TIMEOUT 60)
