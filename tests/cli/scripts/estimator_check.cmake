# predict --estimator on a shared clip, as a user runs it: own silhouettes,
# PCA, 4 condition keys, ground-truth key poses, then evaluate. Checks that
# gait-phase weights stay within 1.3x the span floor of those keys (the floor,
# 4.23 deg for fox_run_pan's keys, is the best any per-frame blend of the key
# poses reaches: docs/weights.md) and beat the study's key model; that the
# render refinement of them stays within the same 1.3x; and that render says
# which folder it lacks when the model's silhouettes are gone.
# -DEXE -DDATA -DWORK; exits with 77 (skipped) without the shared data.
set(clip ${DATA}/clips/fox_run_pan)
if(NOT EXISTS ${clip}/clip.mp4)
  message("SKIPPED: no shared data at '${DATA}' (set KEYANIM_DATA_DIR)")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${EXE} -q ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "keyanim ${ARGN}: exit ${rc}: ${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run(silhouettes ${clip}/clip.mp4 --out ${WORK}/sil)
run(analyze ${WORK}/sil --out ${WORK}/model.json)
# The condition keys: the span floor the bounds below are from is theirs.
run(keys ${WORK}/model.json --count 4 --criterion condition --json)
string(JSON n LENGTH "${out}" keys)
set(keys "")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON k GET "${out}" keys ${i})
  list(APPEND keys ${k})
endforeach()
string(REPLACE ";" "," keys "${keys}")
set(truth ${DATA}/rigs/fox/run.gt.csv)
foreach(e key-model phase render)
  run(predict ${WORK}/model.json --keys ${keys} --poses ${truth} --frame-map ${clip}/clip.json
      --rig ${DATA}/rigs/fox/fox.glb --out ${WORK}/${e} --estimator ${e})
  run(evaluate ${WORK}/${e}.glb --truth ${truth} --frame-map ${clip}/clip.json --json)
  string(JSON err_${e} GET "${out}" mean_joint_error_deg)
  message("estimator ${e}: keys ${keys}: mean_joint_error_deg ${err_${e}}")
endforeach()
if(err_phase GREATER 5.5)
  message(FATAL_ERROR "phase: ${err_phase} deg > 5.5 (1.3 x the span floor 4.23)")
endif()
if(NOT err_phase LESS err_key-model)
  message(FATAL_ERROR "phase ${err_phase} deg is not below the key model's ${err_key-model}")
endif()
if(err_render GREATER 5.5)
  message(FATAL_ERROR "render: ${err_render} deg > 5.5 (1.3 x the span floor 4.23)")
endif()
file(RENAME ${WORK}/sil ${WORK}/sil_moved)
execute_process(COMMAND ${EXE} predict ${WORK}/model.json --keys ${keys} --poses ${truth}
                        --frame-map ${clip}/clip.json --rig ${DATA}/rigs/fox/fox.glb
                        --out ${WORK}/gone --estimator render
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(want "keyanim: error: predict: ${WORK}/model.json: --estimator render needs the silhouettes the model was made from, and its source folder '${WORK}/sil' is not there")
if(NOT rc EQUAL 1 OR NOT err STREQUAL "${want}\n")
  message(FATAL_ERROR "predict --estimator render without silhouettes: exit ${rc}: '${err}', want '${want}'")
endif()
if(EXISTS ${WORK}/gone.glb)
  message(FATAL_ERROR "a failed predict left ${WORK}/gone.glb")
endif()
