# libFuzzer builds: -DSUPERION_FUZZ=ON with clang (-DCMAKE_C_COMPILER=clang
# -DCMAKE_CXX_COMPILER=clang++). Every target is compiled with coverage instrumentation
# (-fsanitize=fuzzer-no-link) and, unless SUPERION_SANITIZE says otherwise, address and undefined
# sanitizers; only the fuzz executables of tests/fuzz link the libFuzzer driver
# (-fsanitize=fuzzer, see SUPERION_FUZZ_LINK_FLAGS).
if(SUPERION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SUPERION_FUZZ needs clang: configure with -DCMAKE_C_COMPILER=clang "
                        "-DCMAKE_CXX_COMPILER=clang++ (Debian packages clang, libclang-rt-14-dev)")
  endif()
  if(NOT DEFINED SUPERION_SANITIZE OR SUPERION_SANITIZE STREQUAL "")
    set(SUPERION_SANITIZE "address,undefined" CACHE STRING
        "Comma-separated sanitizers for every target, e.g. address,undefined (empty: none)" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(SUPERION_FUZZ_LINK_FLAGS -fsanitize=fuzzer)
  message(STATUS "superion: libFuzzer targets on")
endif()
