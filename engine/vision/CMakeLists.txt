# engine/vision: target detection and tracking (DAT). Pure algorithms: OpenCV only, no DDS, no
# threads. The heavier OpenCV modules stay out of the public headers (core only).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d flann calib3d tracking video)

add_library(superion_vision STATIC
  src/background_aware_filter.cpp
  src/baseline_detector.cpp
  src/color_histogram.cpp
  src/colour_search.cpp
  src/correlation.cpp
  src/descriptor_index.cpp
  src/detector.cpp
  src/fhog.cpp
  src/frame.cpp
  src/guided_matching.cpp
  src/haar_features.cpp
  src/homography.cpp
  src/image_window.cpp
  src/kcf.cpp
  src/opencv_trackers.cpp
  src/otb_groundtruth.cpp
  src/phog.cpp
  src/quad.cpp
  src/scale_filter.cpp
  src/sift_features.cpp
  src/struck.cpp
  src/struck_svm.cpp
  src/target_model.cpp
  src/target_tracker.cpp
  src/track_metrics.cpp
  src/tracker.cpp
  src/tracker_factory.cpp
  src/turn_search.cpp)
target_include_directories(superion_vision PUBLIC include PRIVATE src)
target_include_directories(superion_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(superion_vision
  PUBLIC superion::common opencv_core
  PRIVATE superion::warnings opencv_imgproc opencv_features2d opencv_flann opencv_calib3d opencv_tracking
          opencv_video)
add_library(superion::vision ALIAS superion_vision)
