# ctest on the real binary: `keyanim analyze` and `keyanim keys`, on the bundled
# 12-frame plate clip (silhouettes from `keyanim silhouettes`, a fixture).
set(_model_clip ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate/clip.mp4)
set(_model_work ${KEYANIM_TEST_TMP_DIR}/cli_model)
file(MAKE_DIRECTORY ${_model_work})
# A synthetic 12 x 2 reference (header + rows): enough to exercise --reference and --stats.
set(_ref "a,b\n")
foreach(i RANGE 11)
  math(EXPR _a "${i} * 3 - 10")
  math(EXPR _b "(${i} * ${i}) % 7")
  string(APPEND _ref "${_a},${_b}\n")
endforeach()
file(WRITE ${_model_work}/ref.csv "${_ref}")
file(WRITE ${_model_work}/ragged.csv "1,2\n3\n")

add_test(NAME cli.model.setup.silhouettes
         COMMAND ${KEYANIM_EXE} -q silhouettes ${_model_clip} --out ${_model_work}/sil)
set_tests_properties(cli.model.setup.silhouettes PROPERTIES FIXTURES_SETUP model_sil)

add_test(NAME cli.model.analyze
         COMMAND ${KEYANIM_EXE} analyze ${_model_work}/sil --out ${_model_work}/model.json)
set_tests_properties(cli.model.analyze PROPERTIES FIXTURES_REQUIRED model_sil
  FIXTURES_SETUP model_file
  PASS_REGULAR_EXPRESSION "12 frames of [0-9]+x[0-9]+ px: [0-9]+ components keep 9[5-9]\\.[0-9]% of the energy.*r = [0-9.]+%")

foreach(crit condition spline cluster)
  add_test(NAME cli.model.keys.${crit}
           COMMAND ${KEYANIM_EXE} keys ${_model_work}/model.json --count 4 --criterion ${crit})
  set_tests_properties(cli.model.keys.${crit} PROPERTIES FIXTURES_REQUIRED model_file
    PASS_REGULAR_EXPRESSION "keys \\(0-based frames\\): [0-9]+ [0-9]+ [0-9]+ [0-9]+\ncriterion ${crit}, affine model, raw trajectories: condition number [0-9.]+")
endforeach()

add_test(NAME cli.model.keys.json
         COMMAND ${KEYANIM_EXE} keys ${_model_work}/model.json --count 3 --variant linear
                 --trajectories filtered --reference ${_model_work}/ref.csv --json)
set_tests_properties(cli.model.keys.json PROPERTIES FIXTURES_REQUIRED model_file
  PASS_REGULAR_EXPRESSION "\"error\": [0-9.e+-]+.*\"indexing\": \"0-based frames\".*\"keys\": \\[.*\"variant\": \"linear\"")

add_test(NAME cli.model.keys.stats
         COMMAND ${KEYANIM_EXE} keys ${_model_work}/model.json --count 4 --criterion optimal
                 --reference ${_model_work}/ref.csv --stats --max-count 5)
set_tests_properties(cli.model.keys.stats PROPERTIES FIXTURES_REQUIRED model_file
  PASS_REGULAR_EXPRESSION "nb keys +min +max +std dev +mean +combinations +singular\n1 .* 12 .*\n4 .* 495 .*\n5 .* 792 .*least error \\(table 4.1\\).*worst conditioned \\(table 4.4\\)")

# Bad input: one-line errors, non-zero exit.
macro(_model_fail name regex)
  add_test(NAME cli.model.bad.${name} COMMAND ${ARGN})
  set_tests_properties(cli.model.bad.${name} PROPERTIES FIXTURES_REQUIRED model_file
    PASS_REGULAR_EXPRESSION "keyanim: error: .*${regex}")
  add_test(NAME cli.model.bad.${name}.exit COMMAND ${ARGN})
  set_tests_properties(cli.model.bad.${name}.exit PROPERTIES FIXTURES_REQUIRED model_file WILL_FAIL TRUE)
endmacro()
_model_fail(no_folder ".*nope: not a folder" ${KEYANIM_EXE} analyze ${_model_work}/nope --out ${_model_work}/x.json)
_model_fail(no_model "nope.json" ${KEYANIM_EXE} keys ${_model_work}/nope.json)
_model_fail(too_many "keys: --count 13 for a model of 12 frames" ${KEYANIM_EXE} keys ${_model_work}/model.json --count 13)
_model_fail(optimal_no_ref "--criterion optimal needs --reference" ${KEYANIM_EXE} keys ${_model_work}/model.json --criterion optimal)
_model_fail(stats_no_ref "--stats needs --reference" ${KEYANIM_EXE} keys ${_model_work}/model.json --stats)
_model_fail(ragged_ref "ragged.csv: line 2 has 1 columns, expected 2" ${KEYANIM_EXE} keys ${_model_work}/model.json --reference ${_model_work}/ragged.csv)
_model_fail(linear_too_many "12 linear keys need 12 components" ${KEYANIM_EXE} keys ${_model_work}/model.json --count 12 --variant linear)
