# Cloud drivers: folders of PCD/PLY files (engine/recognition's readers) and stereo pairs turned
# into organised clouds (OpenCV StereoSGBM). PCL and calib3d stay in the sources.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(PCL REQUIRED COMPONENTS common)
add_library(superion_cloud_driver STATIC src/cloud_folder.cpp src/stereo.cpp src/stereo_sources.cpp)
target_include_directories(superion_cloud_driver PUBLIC include PRIVATE src)
target_include_directories(superion_cloud_driver SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(superion_cloud_driver PUBLIC superion::common superion::recognition opencv_core
                      PRIVATE superion::camera opencv_imgproc opencv_imgcodecs opencv_calib3d ${PCL_COMMON_LIBRARIES}
                              superion::warnings)
add_library(superion::cloud_driver ALIAS superion_cloud_driver)
