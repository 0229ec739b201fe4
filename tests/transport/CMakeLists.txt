# Unit tests of engine/transport: conversions, validation, DDS configuration, and in-process
# readers/writers (each DDS test on its own domain, 10..29, see tests/README.md).
add_executable(superion_transport_tests
  cdr_test.cpp
  cloud_conversion_test.cpp
  dds_config_test.cpp
  image_conversion_test.cpp
  pubsub_test.cpp
  validation_test.cpp
  body_velocity_req_test.cpp)
target_link_libraries(superion_transport_tests PRIVATE
  superion::transport
  superion::warnings
  opencv_core
  opencv_imgcodecs
  opencv_imgproc
  ${PCL_COMMON_LIBRARIES}
  GTest::gtest_main
  GTest::gmock)
target_include_directories(superion_transport_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
gtest_discover_tests(superion_transport_tests DISCOVERY_TIMEOUT 60)

# DDS Security between processes (domains 110..119): a peer per identity, the identities made by
# scripts/make-security.sh. Skips itself when the plugins or openssl are missing.
add_executable(superion-security-peer security_peer.cpp)
target_link_libraries(superion-security-peer PRIVATE superion::transport superion::warnings)
add_executable(superion_security_tests security_test.cpp)
target_include_directories(superion_security_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(superion_security_tests PRIVATE
  SUPERION_SECURITY_PEER="$<TARGET_FILE:superion-security-peer>"
  SUPERION_MAKE_SECURITY="${PROJECT_SOURCE_DIR}/scripts/make-security.sh")
target_link_libraries(superion_security_tests PRIVATE superion::transport superion::warnings GTest::gtest_main GTest::gmock)
add_dependencies(superion_security_tests superion-security-peer)
gtest_discover_tests(superion_security_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)
