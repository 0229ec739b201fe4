# Benchmarks and evaluators. They print JSON and are run by hand or by `cmake --build . --target
# bench` — never as timed unit tests.
#
# bench-bus: 1280x720 bgr8 images at 30 Hz for 10 s between two processes, reliable QoS, then the
# same with best effort; reports delivered/sent and latency median/p99 (docs/benchmarks.md).
add_custom_target(bench-bus
  COMMAND $<TARGET_FILE:superion-bus> --domain 90 selfcheck --duration 10 --rate 30 --width 1280 --height 720 --qos reliable --json
  COMMAND $<TARGET_FILE:superion-bus> --domain 90 selfcheck --duration 10 --rate 30 --width 1280 --height 720 --qos best-effort --json
  DEPENDS superion-bus
  USES_TERMINAL
  COMMENT "bus image stream benchmark (two processes, loopback)")
add_subdirectory(record)
add_subdirectory(engine)
add_custom_target(bench DEPENDS bench-bus bench-record bench-engine-latency)

add_subdirectory(vision)
add_subdirectory(recognition)
