# Unit tests of engine/recognition, one file per concept, plus the synthetic acceptance test
# (100+ scenes, fixed seeds) and the real-data tests (skipped when ../shared/data is absent).
find_package(PCL REQUIRED COMPONENTS common)

add_executable(superion_recognition_tests
  bad_input_test.cpp
  cloud_io_test.cpp
  clustering_test.cpp
  depth_renderer_test.cpp
  detection_accuracy_test.cpp
  detector_test.cpp
  height_slices_test.cpp
  icp_test.cpp
  kdtree_test.cpp
  mesh_test.cpp
  model_library_test.cpp
  model_test.cpp
  normals_test.cpp
  pcd_io_test.cpp
  ply_io_test.cpp
  pose_error_test.cpp
  preprocess_test.cpp
  real_data_test.cpp
  recognizer_config_test.cpp
  recognizer_test.cpp
  rectify_test.cpp
  scene_io_test.cpp
  seabed_test.cpp
  symmetry_test.cpp
  synthetic_scene_test.cpp
  tracker_test.cpp
  visibility_test.cpp
  voxel_grid_test.cpp)
target_link_libraries(superion_recognition_tests PRIVATE
  superion::recognition
  superion::warnings
  ${PCL_COMMON_LIBRARIES}
  GTest::gtest_main)
target_include_directories(superion_recognition_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(superion_recognition_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(superion_recognition_tests PRIVATE SUPERION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(superion_recognition_tests DISCOVERY_TIMEOUT 60)

# The tools end to end: a generated scene and sequence through superion-eval.
add_test(NAME recognition_eval_smoke
         COMMAND ${CMAKE_COMMAND} -DDATA_TOOL=$<TARGET_FILE:superion-recognition-data> -DEVAL=$<TARGET_FILE:superion-eval>
                 -DMODELS=${PROJECT_SOURCE_DIR}/models -DWORK=${CMAKE_CURRENT_BINARY_DIR}/eval_smoke
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/eval_smoke.cmake)
set_tests_properties(recognition_eval_smoke PROPERTIES TIMEOUT 300)
