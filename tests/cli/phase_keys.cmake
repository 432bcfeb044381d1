# `keyanim keys --criterion phase` and `keyanim run --criterion phase`
# (keys/phase_keys.h) on the bundled 12-frame plate: one closed gait cycle, so
# the phase of frame f is f / 12 and 4 keys a quarter cycle apart are 3 frames
# apart, whatever the offset (0 3 6 9, 1 4 7 10 or 2 5 8 11). On half the plate
# (6 frames, no period and not closed) the criterion falls back to condition
# and says so. The model comes from model.cmake's fixture.
set(_pk_work ${KEYANIM_TEST_TMP_DIR}/cli_phase_keys)
set(_pk_plate ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate)
set(_pk_even "(0 3 6 9|1 4 7 10|2 5 8 11)")

add_test(NAME cli.keys.phase
         COMMAND ${KEYANIM_EXE} keys ${KEYANIM_TEST_TMP_DIR}/cli_model/model.json --count 4
                 --criterion phase)
set_tests_properties(cli.keys.phase PROPERTIES FIXTURES_REQUIRED model_file
  PASS_REGULAR_EXPRESSION "keys \\(0-based frames\\): ${_pk_even}\ncriterion phase, affine model, raw trajectories: condition number [0-9.]+")

# Half the plate, from its exact masks: the fallback, with the condition keys.
add_test(NAME cli.keys.phase.setup
  COMMAND sh -c "rm -rf ${_pk_work} && mkdir -p ${_pk_work}/half && for i in 0 1 2 3 4 5; do cp ${_pk_plate}/masks/000$i.png ${_pk_work}/half/; done && ${KEYANIM_EXE} -q silhouettes ${_pk_work}/half --masks ${_pk_work}/half --out ${_pk_work}/sil && ${KEYANIM_EXE} -q analyze ${_pk_work}/sil --out ${_pk_work}/half.json && ${KEYANIM_EXE} keys ${_pk_work}/half.json --count 4 --criterion condition > ${_pk_work}/condition.txt")
set_tests_properties(cli.keys.phase.setup PROPERTIES FIXTURES_SETUP phase_keys_half)
add_test(NAME cli.keys.phase.fallback
  COMMAND sh -c "${KEYANIM_EXE} keys ${_pk_work}/half.json --count 4 --criterion phase > ${_pk_work}/phase.txt && cat ${_pk_work}/phase.txt && test \"$(head -1 ${_pk_work}/phase.txt)\" = \"$(head -1 ${_pk_work}/condition.txt)\" && echo THE_CONDITION_KEYS")
set_tests_properties(cli.keys.phase.fallback PROPERTIES FIXTURES_REQUIRED phase_keys_half
  PASS_REGULAR_EXPRESSION "keys \\(0-based frames\\): [0-9]+ [0-9]+ [0-9]+ [0-9]+\ncriterion phase, affine model, raw trajectories: condition number [0-9.]+\nnote: no gait period: [^\n]*does not close on itself as one cycle: keys by the condition criterion\nTHE_CONDITION_KEYS")

# The whole chain with phase keys (no poses: it stops at the pose template).
add_test(NAME cli.run.phase
  COMMAND sh -c "rm -rf ${_pk_work}_run && ${KEYANIM_EXE} run ${_pk_plate}/clip.mp4 --rig ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb --out ${_pk_work}_run --criterion phase && grep -o '\"criterion\": \"phase\"' ${_pk_work}_run/keys.json")
string(REPLACE " " ", " _pk_even_braces "${_pk_even}")
set_tests_properties(cli.run.phase PROPERTIES
  PASS_REGULAR_EXPRESSION "12 frames; keys \\(phase, affine\\): {${_pk_even_braces}}, condition number [0-9.]+.*\"criterion\": \"phase\"")

# A criterion run does not wire, or an unknown one,, refused before any work with nothing written.
add_test(NAME cli.run.bad_criterion
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=run;${_pk_plate}/clip.mp4;--rig;${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb;--out;${_pk_work}_never;--criterion;spline"
          "-DEXPECT=run: only --criterion condition or phase is wired .use keyanim keys for others."
          -DNEVER=${_pk_work}_never
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
add_test(NAME cli.keys.bad_criterion
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=keys;${KEYANIM_TEST_TMP_DIR}/cli_model/model.json;--criterion;phases"
          "-DEXPECT=keys: --criterion must be one of condition.spline.cluster.optimal.phase, got 'phases'"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
set_tests_properties(cli.keys.bad_criterion PROPERTIES FIXTURES_REQUIRED model_file)
