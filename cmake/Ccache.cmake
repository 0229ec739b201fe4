# Use ccache when it is installed: rebuilds of the OpenCV/PCL-heavy units are the slow part.
# CCACHE_BASEDIR makes the cached objects independent of the build folder's path, so a second
# build folder of the same checkout (a sanitizer build, a helper's build) reuses them.
find_program(SUPERION_CCACHE ccache)
if(SUPERION_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} ${SUPERION_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} ${SUPERION_CCACHE})
endif()
# Builds with debug information (the sanitizer and fuzz builds) hash the working directory unless
# its path is mapped out of the debug information: with the map, a clean clone in another folder
# hits the same cache entries. Source paths in the debug information become relative to the checkout.
# Release has no debug information: its flags (and cache entries) stay as they are.
if(SUPERION_CCACHE)
  add_compile_options("$<$<NOT:$<CONFIG:Release>>:-fdebug-prefix-map=${CMAKE_SOURCE_DIR}=.>")
endif()
