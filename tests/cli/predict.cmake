# ctest on the real binary: keyanim run / predict / evaluate on the bundled
# sample (assets/), keys out of clip order (sorted, and said), and bad input: keys out of
# range or repeated, a single key, too many keys, a singular
# key set, missing poses, joints that do not match the rig.
set(_predict_check ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/predict_check.cmake)
foreach(mode sample keys_out_of_range keys_repeated single_key unsorted_keys too_many_keys singular
             poses_missing joint_mismatch)
  add_test(NAME cli.predict.${mode}
           COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE} -DMODE=${mode}
                   -DASSETS=${PROJECT_SOURCE_DIR}/assets -DWORK=${KEYANIM_TEST_TMP_DIR}/cli_predict/${mode}
                   -P ${_predict_check})
endforeach()
add_test(NAME cli.predict.missing_model
         COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
                 "-DARGS=predict;/nonexistent/model.json;--keys;0,1;--poses;x.csv;--rig;x.glb;--out;${KEYANIM_TEST_TMP_DIR}/cli_predict/never"
                 "-DEXPECT=predict: /nonexistent/model.json: no such model file or folder"
                 -DNEVER=${KEYANIM_TEST_TMP_DIR}/cli_predict/never.glb
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
