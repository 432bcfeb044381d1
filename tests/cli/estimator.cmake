# predict --estimator end to end on a shared clip (scripts/estimator_check.cmake).
add_test(NAME cli.predict.estimator_phase
         COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE} -DDATA=${KEYANIM_DATA_DIR}
                 -DWORK=${KEYANIM_TEST_TMP_DIR}/cli_estimator -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/estimator_check.cmake)
set_tests_properties(cli.predict.estimator_phase PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.predict.estimator_unknown
         COMMAND ${KEYANIM_EXE} predict x.json --keys 0,1 --poses p.csv --rig r.glb --out o
                 --estimator magic)
set_tests_properties(cli.predict.estimator_unknown PROPERTIES
  PASS_REGULAR_EXPRESSION "error: predict: --estimator must be one of key-model.rbf.phase.render, got 'magic'")

# kaPredict -estimator render in a script, on the bundled sample: it names the fitted view and a
# silhouette agreement at the keys in the proxies' measured range (0.84-0.93 on the shared
# clips, docs/weights.md), and the baked error stays within 1.3x the span floor of those keys
# (5.9 deg for the plate's condition keys, which the script selects: 7.7 deg).
set(_kr_clip ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate)
set(_kr_rig ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed)
add_test(NAME cli.exec.kapredict_render
         COMMAND ${KEYANIM_EXE} script ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/kapredict_render.kas
                 -D rig=${_kr_rig}/horse_breed.glb -D clip=${_kr_clip}
                 -D poses=${_kr_rig}/gallop.gt.csv -D out=${KEYANIM_TEST_TMP_DIR}/kapredict_render)
set_tests_properties(cli.exec.kapredict_render PROPERTIES PASS_REGULAR_EXPRESSION
  "12 frames, 4 keys \\(quaternion\\): render; view yaw -?[0-9]+°, pitch -?[0-9]+° \\(silhouette agreement at the keys 0\\.(8[4-9]|9[0-3])[0-9]*\\)[^\n]*\n.*mean_joint_error_deg ([0-6]\\.[0-9]+|7\\.[0-6][0-9]*) ")
