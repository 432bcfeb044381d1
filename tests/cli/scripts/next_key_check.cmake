# keyanim keys --suggest on the bundled plate (12 frames, one gallop cycle):
# with keys 2, 5, 8 and the phase estimator the keys sit at phases 2/12, 5/12,
# 8/12 and the only gap wider than a quarter cycle is frames 9..13 (mod 12):
# the key that makes the knots even is frame 11, and the frames to check start
# in that gap. Then the bad inputs. -DEXE -DASSETS -DWORK.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(CLIP ${ASSETS}/clips/horse_breed_gallop_plate)
execute_process(COMMAND ${EXE} -q run ${CLIP}/clip.mp4 --rig ${ASSETS}/rigs/horse_breed/horse_breed.glb
                        --out ${WORK}/sil RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run failed: ${err}")
endif()
set(MODEL ${WORK}/sil/model.json)
execute_process(COMMAND ${EXE} keys ${MODEL} --suggest --keys 2,5,8 --estimator phase
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "keys \\(0-based frames\\): 2 5 8\ncriterion given, affine model")
  message(FATAL_ERROR "keys --suggest --keys 2,5,8 (${rc}): ${out}${err}")
endif()
if(NOT out MATCHES "\nsuggested next key: frame 11 \\(phase weights; mean residual of the silhouette coordinates ([0-9.]+) -> ([0-9.]+)\\)\nframes to check \\(largest residual\\): (9|10|11|0|1) ")
  message(FATAL_ERROR "expected frame 11 and a frame of the gap first: ${out}")
endif()
if(NOT CMAKE_MATCH_2 LESS CMAKE_MATCH_1)
  message(FATAL_ERROR "the suggested key does not lower the residual: ${out}")
endif()
execute_process(COMMAND ${EXE} keys ${MODEL} --suggest --keys 2,5,12 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err STREQUAL "keyanim: error: keys: model.json: key 12 out of range (12 frames, 0-based: 0..11)\n")
  message(FATAL_ERROR "key out of range (${rc}): '${err}'")
endif()
execute_process(COMMAND ${EXE} keys ${MODEL} --keys 2,5 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err STREQUAL "keyanim: error: keys: --keys (the current keys) goes with --suggest\n")
  message(FATAL_ERROR "--keys without --suggest (${rc}): '${err}'")
endif()
message(STATUS "PASS")
