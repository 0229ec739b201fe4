# End-to-end check of the recognition tools, run by CTest:
#   superion-recognition-data writes a scene and a short sequence (the target hidden in 2 frames),
#   superion-eval recognition / recognition-seq find and track it and print JSON.
# Arguments: -DDATA_TOOL=... -DEVAL=... -DMODELS=... -DWORK=...
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run_checked)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}\nexit ${rc}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run_checked("${DATA_TOOL}" scenes --model toolbox --out "${WORK}/one" --count 1 --seed 3)
run_checked("${EVAL}" recognition --model toolbox --models "${MODELS}" --scene "${WORK}/one/scene_0000.pcd" --json)
foreach(field "\"found\": true" "\"T_scene_model\": [" "\"translation_error_mm\": " "\"time_ms\": {\"total\": "
              "\"preprocess\": " "\"refinement\": ")
  string(FIND "${last_output}" "${field}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "recognition: no ${field} in\n${last_output}")
  endif()
endforeach()

run_checked("${DATA_TOOL}" scenes --model waterwheel_bucket --out "${WORK}/seq" --sequence 8 --hidden-from 3 --hidden-to 5
            --seed 4)
run_checked("${EVAL}" recognition-seq --model waterwheel_bucket --models "${MODELS}" --scenes "${WORK}/seq" --json)
foreach(field "\"frames\": 8" "\"detections_found\": 1" "\"tracking_failures\": 2" "\"losses\": 0"
              "\"poses_within_tolerance\": 6")
  string(FIND "${last_output}" "${field}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "recognition-seq: no ${field} in\n${last_output}")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
