# ctest of the Blender add-on (plugin/blender): Blender headless imports the bundled rig,
# registers the add-on and runs its two operators on the bundled clip through the batch
# host (tests/blender/test_addon.py). Skipped (exit 77) when blender is not installed.
find_program(KEYANIM_BASH bash REQUIRED)
add_test(NAME blender.addon
         COMMAND ${KEYANIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_addon_test.sh
                 ${KEYANIM_EXE} ${PROJECT_SOURCE_DIR} ${KEYANIM_TEST_TMP_DIR}/blender_addon)
set_tests_properties(blender.addon PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600)
