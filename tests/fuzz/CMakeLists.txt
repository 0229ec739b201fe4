# Fuzz targets of every decoder of outside input (docs/hardening.md). Each <name>_fuzz.cpp defines
# LLVMFuzzerTestOneInput and is built twice:
#   - always (SUPERION_BUILD_TESTS): superion_fuzz_<name>_replay, the target with a small main
#     (replay_main.cpp) run by ctest over corpus/<name> and regressions/<name>, so the ordinary
#     suite replays every seed and every input a fuzzer once crashed on;
#   - with SUPERION_FUZZ (clang): superion_fuzz_<name>, the libFuzzer executable
#     (-fsanitize=fuzzer, address, undefined) that scripts/fuzz.sh runs. `cmake --build . --target fuzz`.
# No target creates a DDS participant: they call the decode functions only.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

# name -> libraries
set(fuzz_targets
  image_msg compressed_image cloud_msg cdr operator_command
  engine_config servo_config recognizer_config model_metadata
  pcd ply cloud_io bag_metadata bag_reader)
set(fuzz_libs_image_msg superion::transport opencv_core)
set(fuzz_libs_compressed_image superion::transport opencv_core)
set(fuzz_libs_cloud_msg superion::transport ${PCL_COMMON_LIBRARIES})
set(fuzz_libs_cdr superion::transport)
set(fuzz_libs_operator_command superion::transport)
set(fuzz_libs_engine_config superion::runtime)
set(fuzz_libs_servo_config superion::servo)
set(fuzz_libs_recognizer_config superion::recognition)
set(fuzz_libs_model_metadata superion::recognition)
set(fuzz_libs_pcd superion::recognition)
set(fuzz_libs_ply superion::recognition)
set(fuzz_libs_cloud_io superion::recognition)
set(fuzz_libs_bag_metadata superion::bag)
set(fuzz_libs_bag_reader superion::bag superion::transport)

function(superion_fuzz_target exe name)
  target_link_libraries(${exe} PRIVATE ${fuzz_libs_${name}} superion::warnings)
  target_include_directories(${exe} PRIVATE ${fuzz_dir})
  target_include_directories(${exe} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
endfunction()

if(SUPERION_FUZZ)
  add_custom_target(fuzz)
endif()
foreach(name IN LISTS fuzz_targets)
  if(SUPERION_FUZZ)
    add_executable(superion_fuzz_${name} ${name}_fuzz.cpp)
    superion_fuzz_target(superion_fuzz_${name} ${name})
    target_link_options(superion_fuzz_${name} PRIVATE ${SUPERION_FUZZ_LINK_FLAGS})
    add_dependencies(fuzz superion_fuzz_${name})
  endif()
  if(SUPERION_BUILD_TESTS)
    add_executable(superion_fuzz_${name}_replay ${name}_fuzz.cpp replay_main.cpp)
    superion_fuzz_target(superion_fuzz_${name}_replay ${name})
    add_test(NAME fuzz_replay_${name}
             COMMAND superion_fuzz_${name}_replay ${fuzz_dir}/corpus/${name} ${fuzz_dir}/regressions/${name})
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endif()
endforeach()

# The seed corpus generator (scripts/fuzz.sh --make-corpus): valid inputs made by our own code.
add_executable(superion-fuzz-make-corpus make_corpus.cpp)
target_link_libraries(superion-fuzz-make-corpus PRIVATE superion::transport superion::recognition superion::bag
                      superion::warnings opencv_core opencv_imgcodecs ${PCL_COMMON_LIBRARIES})
target_include_directories(superion-fuzz-make-corpus PRIVATE ${fuzz_dir})
target_include_directories(superion-fuzz-make-corpus SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
