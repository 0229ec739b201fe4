# Sanitizer builds: -DSUPERION_SANITIZE=address,undefined (any list -fsanitize accepts).
# Applied globally (compile and link of every target, the idlc-generated C included), because a
# sanitizer must see every translation unit of a process to be exact: an uninstrumented object
# that writes past a buffer instrumented code allocated is only caught when both are instrumented.
#
# The run-time options and suppression files (tests/sanitizers/) reach every test through
# SUPERION_SANITIZER_ENV: ctest starts each test through `cmake -E env <those>` (the targets'
# CROSSCOMPILING_EMULATOR, which add_test and gtest_discover_tests honour for discovery too), and a
# process a test spawns inherits them. scripts/test-sanitizers.sh exports the same for scripts.
set(SUPERION_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers for every target, e.g. address,undefined (empty: none)")

set(SUPERION_SANITIZER_ENV "")
if(SUPERION_SANITIZE)
  if(MSVC)
    message(FATAL_ERROR "SUPERION_SANITIZE needs GCC or Clang")
  endif()
  set(sanitize_flags -fsanitize=${SUPERION_SANITIZE} -fno-omit-frame-pointer)
  if(SUPERION_SANITIZE MATCHES "undefined")
    # A UB report is a failure, not a line in a log nobody reads.
    list(APPEND sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${sanitize_flags})
  add_link_options(${sanitize_flags})

  set(supp_dir ${CMAKE_CURRENT_LIST_DIR}/../tests/sanitizers)
  get_filename_component(supp_dir ${supp_dir} ABSOLUTE)
  set(SUPERION_SANITIZER_ENV
      "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1"
      "LSAN_OPTIONS=suppressions=${supp_dir}/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=suppressions=${supp_dir}/ubsan.supp:print_stacktrace=1:halt_on_error=1"
      # OpenCV's gphoto2 backend, probed by every VideoCapture::open, runs libgphoto2's USB camera
      # autodetection, which leaks inside libgphoto2/libusb (a system library) through frames that
      # fast unwinding cannot name for a suppression; no camera of ours is a gphoto2 camera.
      "OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0")
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(CMAKE_CROSSCOMPILING_EMULATOR ${CMAKE_COMMAND} -E env ${SUPERION_SANITIZER_ENV})
  endif()
  # Discover gtest cases when ctest runs (with the options above), not as a post-build step.
  set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
  message(STATUS "superion: sanitizers ${SUPERION_SANITIZE}")
endif()
