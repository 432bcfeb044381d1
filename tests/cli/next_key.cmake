# keyanim keys --suggest: the next key on the bundled plate, and its bad inputs
# (tests/cli/scripts/next_key_check.cmake).
add_test(NAME cli.keys.suggest
         COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE} -DASSETS=${PROJECT_SOURCE_DIR}/assets
                 -DWORK=${KEYANIM_TEST_TMP_DIR}/cli_next_key -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/next_key_check.cmake)
set_tests_properties(cli.keys.suggest PROPERTIES PASS_REGULAR_EXPRESSION "-- PASS")
# --estimator only matters to --suggest: alone it is refused, not ignored.
add_test(NAME cli.keys.estimator_without_suggest
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=keys;${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate/no_model.json;--estimator;rbf"
          "-DEXPECT=keys: --estimator goes with --suggest \\(the criteria choose keys without weights\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
