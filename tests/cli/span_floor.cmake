# keyanim evaluate --keys: the span floor of the keys after the report. The
# bundled rig's gallop scored against its own truth has error 0, so the ratio
# to the floor of any keys is 0.00 while the floor itself (3 keys of 30
# frames) is not; a key past the animation is refused with one line.
set(_horse ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed)
add_test(NAME cli.evaluate.span_floor
         COMMAND ${KEYANIM_EXE} evaluate ${_horse}/horse_breed.glb --animation gallop
                 --truth ${_horse}/gallop.gt.csv --keys 0,10,20)
set_tests_properties(cli.evaluate.span_floor PROPERTIES PASS_REGULAR_EXPRESSION
  "mean_joint_error_deg 0.000\n.*span_floor_keys \\{0, 10, 20\\} \\(quaternion blend\\)\nspan_floor_deg [1-9][0-9]*\\.[0-9][0-9][0-9]\nerror_to_floor 0.00\njoint +mean +floor +ratio\nspine +0.000 +[0-9.]+ +0.00\n")
add_test(NAME cli.evaluate.span_floor_json
         COMMAND ${KEYANIM_EXE} evaluate ${_horse}/horse_breed.glb --animation gallop
                 --truth ${_horse}/gallop.gt.csv --keys 0,10,20 --blend euler --json)
set_tests_properties(cli.evaluate.span_floor_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"span_floor\": {\n  \"blend\": \"euler\",\n  \"error_deg\": [0-9.]+e-0[6-9],\n  \"error_to_floor\": [0-9.]+e-(0[6-9]|1[0-9]),\n  \"floor_deg\": [1-9]")
add_test(NAME cli.evaluate.span_floor_key_out_of_range
         COMMAND ${KEYANIM_EXE} evaluate ${_horse}/horse_breed.glb --animation gallop
                 --truth ${_horse}/gallop.gt.csv --keys 0,10,30)
set_tests_properties(cli.evaluate.span_floor_key_out_of_range PROPERTIES PASS_REGULAR_EXPRESSION
  "^keyanim: error: evaluate: horse_breed.glb: key 30 is out of range \\(the animation has 30 frames\\)\n$")

# keyanim study's floor column and per-joint table agree with evaluate --keys.
find_program(KEYANIM_BASH bash REQUIRED)
find_program(KEYANIM_JQ jq REQUIRED)  # the check script reads evaluate --json with it
add_test(NAME cli.study.span_floor
         COMMAND ${KEYANIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/span_floor_study_check.sh
                 ${KEYANIM_EXE} ${PROJECT_SOURCE_DIR}/assets ${KEYANIM_TEST_TMP_DIR}/cli_span_floor_study)
set_tests_properties(cli.study.span_floor PROPERTIES PASS_REGULAR_EXPRESSION "\nPASS\n")
