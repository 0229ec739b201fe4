# Point-cloud target recognition for grasping (docs/recognition.md): a pure algorithm library
# (no DDS, no threads). Of PCL only the point cloud container is used; its headers stay in the few
# .cpp files that read or build clouds, and the public headers forward-declare it. PCD and PLY
# files are read by the library itself (strict, never crashing on a malformed file).
find_package(PCL REQUIRED COMPONENTS common)
find_package(yaml-cpp REQUIRED)

add_library(superion_recognition STATIC
  src/cloud_io.cpp
  src/clustering.cpp
  src/depth_renderer.cpp
  src/detector.cpp
  src/height_slices.cpp
  src/icp.cpp
  src/kdtree.cpp
  src/mesh.cpp
  src/mesh_primitives.cpp
  src/model.cpp
  src/model_library.cpp
  src/normals.cpp
  src/pcd_io.cpp
  src/ply_io.cpp
  src/pose_error.cpp
  src/preprocess.cpp
  src/project_models.cpp
  src/recognizer.cpp
  src/recognizer_config.cpp
  src/rectify.cpp
  src/scene_io.cpp
  src/seabed.cpp
  src/slice_candidates.cpp
  src/stage_times.cpp
  src/symmetry.cpp
  src/synthetic_scene.cpp
  src/tracker.cpp
  src/types.cpp
  src/visibility.cpp
  src/voxel_grid.cpp)
target_include_directories(superion_recognition PUBLIC include PRIVATE src)
target_include_directories(superion_recognition SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(superion_recognition
  PUBLIC superion::common Eigen3::Eigen
  PRIVATE superion::warnings ${PCL_COMMON_LIBRARIES} yaml-cpp)
# Where the project's model library lives (SUPERION_MODELS_DIR in the environment overrides it).
target_compile_definitions(superion_recognition PRIVATE SUPERION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_library(superion::recognition ALIAS superion_recognition)

add_subdirectory(tools)
