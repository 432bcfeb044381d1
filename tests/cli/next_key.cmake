# keyanim keys --suggest: the next key on the bundled plate, and its bad inputs
# (tests/cli/scripts/next_key_check.cmake).
add_test(NAME cli.keys.suggest
         COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE} -DASSETS=${PROJECT_SOURCE_DIR}/assets
                 -DWORK=${KEYANIM_TEST_TMP_DIR}/cli_next_key -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/next_key_check.cmake)
set_tests_properties(cli.keys.suggest PROPERTIES PASS_REGULAR_EXPRESSION "-- PASS")
