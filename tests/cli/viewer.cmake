# `keyanim view` and `keyanim render` on the command line.
set(_horse ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb)
add_test(NAME cli_view_missing_file COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/no_such.glb)
set_tests_properties(cli_view_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_view_missing_file_message
         COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/no_such.glb)
set_tests_properties(cli_view_missing_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "^keyanim: error: [^\n]*no_such.glb: no such file\n$")
file(WRITE ${KEYANIM_TEST_TMP_DIR}/bad_rig.glb "this is not a model")
add_test(NAME cli_view_bad_file COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/bad_rig.glb)
set_tests_properties(cli_view_bad_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_view_bad_file_message COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/bad_rig.glb)
set_tests_properties(cli_view_bad_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "^keyanim: error: [^\n]*bad_rig.glb: [^\n]+\n$")
# Headless screenshot (EGL, no display needed).
add_test(NAME cli_view_screenshot_headless
         COMMAND ${KEYANIM_EXE} view ${_horse} --screenshot ${KEYANIM_TEST_TMP_DIR}/view_shot.png
                 --frame 3 --size 320x180)
# A real window under Xvfb, closed after 20 frames, exits 0.
add_test(NAME cli_view_window_xvfb
         COMMAND xvfb-run -a ${KEYANIM_EXE} view ${_horse} --exit-after 20 --size 640x360)
add_test(NAME cli_render_unknown_animation
         COMMAND ${KEYANIM_EXE} render ${_horse} --animation nope --out ${KEYANIM_TEST_TMP_DIR}/r)
set_tests_properties(cli_render_unknown_animation PROPERTIES
  PASS_REGULAR_EXPRESSION "error: [^\n]*horse_breed.glb: no animation 'nope' \\(it has: gallop")
add_test(NAME cli_render_side_pngs
         COMMAND ${KEYANIM_EXE} render ${_horse} --animation trot --size 96x48
                 --out ${KEYANIM_TEST_TMP_DIR}/render_trot)
set_tests_properties(cli_render_side_pngs PROPERTIES
  PASS_REGULAR_EXPRESSION "rendered 24 skinned silhouettes 96x48")
# The 10-parameter animation of `keyanim run` on the bundled sample, shot
# headless; then the PNG must exist and be non-empty.
set(_sample ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate)
set(_run10 ${KEYANIM_TEST_TMP_DIR}/view_params_run)
add_test(NAME cli_view_params_run
         COMMAND ${KEYANIM_EXE} --quiet run ${_sample}/clip.mp4 --rig ${_horse}
                 --poses ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/gallop.gt.csv
                 --frame-map ${_sample}/clip.json --out ${_run10})
set_tests_properties(cli_view_params_run PROPERTIES FIXTURES_SETUP view_params)
add_test(NAME cli_view_params_screenshot
         COMMAND ${KEYANIM_EXE} view ${_run10}/animation.params.json
                 --screenshot ${_run10}/params_shot.png --frame 5 --size 480x270)
set_tests_properties(cli_view_params_screenshot PROPERTIES FIXTURES_REQUIRED view_params
                     FIXTURES_SETUP view_params_shot)
add_test(NAME cli_view_params_screenshot_nonempty
         COMMAND ${CMAKE_COMMAND} -DFILE=${_run10}/params_shot.png
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/view_check.cmake)
set_tests_properties(cli_view_params_screenshot_nonempty PROPERTIES
                     FIXTURES_REQUIRED view_params_shot)
add_test(NAME cli_view_params_missing_rig
         COMMAND ${KEYANIM_EXE} view ${_run10}/animation.params.json
                 --rig ${KEYANIM_TEST_TMP_DIR}/no_rig.glb --screenshot ${_run10}/x.png)
set_tests_properties(cli_view_params_missing_rig PROPERTIES FIXTURES_REQUIRED view_params
  PASS_REGULAR_EXPRESSION "^keyanim: error: [^\n]*no_rig.glb: no such file\n$")
# The params file in a real window (panel with the ten sliders and the key
# markers) under Xvfb, closed after 20 frames, exits 0.
add_test(NAME cli_view_params_window_xvfb
         COMMAND xvfb-run -a ${KEYANIM_EXE} view ${_run10}/animation.params.json --exit-after 20
                 --size 900x600)
set_tests_properties(cli_view_params_window_xvfb PROPERTIES FIXTURES_REQUIRED view_params)
