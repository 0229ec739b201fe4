# The engine: pipelines, inputs (bus, drivers, bags), operator commands, watchdog and heartbeat.
find_package(yaml-cpp REQUIRED)
find_package(PCL REQUIRED COMPONENTS common)
add_library(superion_runtime STATIC
  src/auv_pipeline.cpp
  src/bag_sources.cpp
  src/cpu_affinity.cpp
  src/engine.cpp
  src/operator_guard.cpp
  src/engine_config.cpp
  src/hrov_pipeline.cpp
  src/preview_publisher.cpp
  src/sensor_input.cpp
  src/vehicle_output.cpp
  src/wire_mapping.cpp)
target_include_directories(superion_runtime PUBLIC include PRIVATE src)
target_include_directories(superion_runtime SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(superion_runtime
  PUBLIC superion::vision superion::servo superion::recognition superion::camera superion::cloud_driver
  PRIVATE superion::transport superion::bag superion::warnings yaml-cpp spdlog::spdlog opencv_imgproc ${PCL_COMMON_LIBRARIES}
          Threads::Threads)
add_library(superion::runtime ALIAS superion_runtime)
