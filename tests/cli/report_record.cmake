# keyanim report fills what the user left out from run.json beside the model;
# a damaged record (fields of another type) is ignored field by field, never
# an exception out of the reader.
set(_rr ${KEYANIM_TEST_TMP_DIR}/cli_report_record)
add_test(NAME cli.report.damaged_run_record
  COMMAND sh -c "rm -rf ${_rr} && ${KEYANIM_EXE} -q run ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate/clip.mp4 --rig ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb --out ${_rr} >/dev/null && printf '{\"format\": \"keyanim.run\", \"rig\": 5, \"poses\": [1], \"variant\": 2, \"fourier\": \"yes\"}' > ${_rr}/run.json && ${KEYANIM_EXE} report ${_rr}/model.json --out ${_rr}/again.html && test -s ${_rr}/again.html && echo REPORT_WRITTEN")
set_tests_properties(cli.report.damaged_run_record PROPERTIES
  PASS_REGULAR_EXPRESSION "REPORT_WRITTEN" FAIL_REGULAR_EXPRESSION "error|exception")
