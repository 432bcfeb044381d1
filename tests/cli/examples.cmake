# ctest of examples/export_clips.sh (issue 5, scripted exports): every clip of a folder ->
# baked glTF, BVH, 10 parameters and report through `keyanim script examples/export_clip.kas`.
# tests/cli/scripts/examples_check.sh runs it and checks the outputs (re-import, headers,
# the printed error against `keyanim evaluate`).
find_program(KEYANIM_BASH bash REQUIRED)
set(_ex_check ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/examples_check.sh)
set(_ex_work ${KEYANIM_TEST_TMP_DIR}/cli_examples)

# The bundled clip: always runs.
add_test(NAME cli.examples.export_clips.assets
         COMMAND ${KEYANIM_BASH} ${_ex_check} assets ${KEYANIM_EXE} ${PROJECT_SOURCE_DIR}
                 ${_ex_work}/assets)
# A broken clip next to a good one: exit 1 after the good one, nothing left of the broken one.
add_test(NAME cli.examples.export_clips.bad_clip
         COMMAND ${KEYANIM_BASH} ${_ex_check} bad ${KEYANIM_EXE} ${PROJECT_SOURCE_DIR}
                 ${_ex_work}/bad)
# Two short clips of the shared data (two rigs); skipped (exit 77) without the data.
add_test(NAME cli.examples.export_clips.shared
         COMMAND ${KEYANIM_BASH} ${_ex_check} shared ${KEYANIM_EXE} ${PROJECT_SOURCE_DIR}
                 ${_ex_work}/shared "${KEYANIM_DATA_DIR}")
set_tests_properties(cli.examples.export_clips.assets cli.examples.export_clips.bad_clip
                     cli.examples.export_clips.shared PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600)
