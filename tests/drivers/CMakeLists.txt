add_executable(superion_drivers_tests camera_test.cpp cloud_folder_test.cpp playlist_test.cpp stereo_test.cpp)
target_include_directories(superion_drivers_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(superion_drivers_tests PRIVATE superion::camera superion::cloud_driver superion::recognition superion::warnings
                      GTest::gtest_main GTest::gmock opencv_imgcodecs opencv_imgproc ${PCL_COMMON_LIBRARIES})
gtest_discover_tests(superion_drivers_tests DISCOVERY_TIMEOUT 60)
