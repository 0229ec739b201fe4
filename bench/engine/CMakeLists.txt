# bench-engine-latency: camera frame -> velocity command of the AUV engine on loopback (sim +
# engine as processes, domain 109), tracking mode, 640x480; JSON (docs/engine.md, "Latency").
add_executable(superion-bench-engine-latency engine_latency_bench.cpp)
target_link_libraries(superion-bench-engine-latency PRIVATE superion::transport superion::warnings CLI11::CLI11 fmt::fmt)
add_dependencies(superion-bench-engine-latency superion-sim superion-engine)
add_custom_target(bench-engine-latency
  COMMAND $<TARGET_FILE:superion-bench-engine-latency> --tracker kcf --duration 30 --cpus 0
  DEPENDS superion-bench-engine-latency
  USES_TERMINAL
  COMMENT "engine latency: camera frame -> velocity command (sim + engine on loopback)")
