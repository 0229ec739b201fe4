# The evaluators' building blocks that the tests use too (tests/apps/eval_test.cpp): the JSON
# reader, the success plot, the OTB robustness protocols and the degraded copies.
add_library(superion_eval_core STATIC json_value.cpp success_plot.cpp track_protocols.cpp)
target_include_directories(superion_eval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(superion_eval_core PUBLIC superion::common opencv_core opencv_imgproc opencv_imgcodecs PRIVATE superion::warnings)

add_executable(superion-eval main.cpp recognition_eval.cpp servo_eval.cpp vision_eval.cpp)
target_link_libraries(superion-eval PRIVATE superion::warnings CLI11::CLI11 Threads::Threads superion::servo opencv_imgproc opencv_imgcodecs superion::vision superion::recognition superion_eval_core)
