# Bag storage: rosbag2's sqlite3 layout, metadata.yaml, message definitions. No DDS.
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# The .msg twins of superion's own types, compiled in for the bags' message_definitions.
set(SUPERION_MSG_NAMES CommandAck Heartbeat IbvsState ImageBox ImagePoint OperatorCommand PipelineRate
                       RecognitionState TrackState VehicleNavigation GoalDescriptor Bool6Axis BodyVelocityReq)
set(SUPERION_MSG_DEFINITIONS "")
foreach(name ${SUPERION_MSG_NAMES})
  set(file ${PROJECT_SOURCE_DIR}/docs/msg/${name}.msg)
  file(READ ${file} text)
  string(APPEND SUPERION_MSG_DEFINITIONS "      {\"${name}\", R\"superion_msg(${text})superion_msg\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(src/superion_msgs_definitions.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/superion_msgs_definitions.h @ONLY)

add_library(superion_bag STATIC
  src/bag_reader.cpp
  src/bag_writer.cpp
  src/message_definitions.cpp
  src/metadata.cpp
  src/names.cpp)
target_include_directories(superion_bag PUBLIC include PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(superion_bag PUBLIC superion::common PRIVATE superion::warnings yaml-cpp PkgConfig::SQLITE3 PkgConfig::ZSTD)
add_library(superion::bag ALIAS superion_bag)
