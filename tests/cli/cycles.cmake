# ctest on the real binary: keyanim cycles / loop / report on the
# horse_breed_gallop_static clip of the shared data (fixed camera, 3 cycles of
# 30 frames): own segmentation -> analyze -> cycles -> predict -> loop, report.
set(_cyc_clip ${KEYANIM_DATA_DIR}/clips/horse_breed_gallop_static)
set(_cyc_work ${KEYANIM_TEST_TMP_DIR}/cli_cycles)
file(MAKE_DIRECTORY ${_cyc_work})

# Bad input needs no data: one line naming the file, exit 1 (checked by the message).
add_test(NAME cli.cycles.missing_model
         COMMAND ${KEYANIM_EXE} cycles ${_cyc_work}/no_such_model.json)
set_tests_properties(cli.cycles.missing_model PROPERTIES
  PASS_REGULAR_EXPRESSION "keyanim: error: .*no_such_model.json")
add_test(NAME cli.cycles.loop_missing_cycles
         COMMAND ${KEYANIM_EXE} loop ${_cyc_work}/none.glb --cycles ${_cyc_work}/none.cycles.json
                 --out ${_cyc_work}/never.glb)
set_tests_properties(cli.cycles.loop_missing_cycles PROPERTIES
  PASS_REGULAR_EXPRESSION "keyanim: error: .*none.cycles.json")
add_test(NAME cli.cycles.report_missing_model
         COMMAND ${KEYANIM_EXE} report ${_cyc_work}/no_such_model.json --out ${_cyc_work}/r.html)
set_tests_properties(cli.cycles.report_missing_model PROPERTIES
  PASS_REGULAR_EXPRESSION "keyanim: error: .*no_such_model.json")

if(EXISTS ${_cyc_clip}/clip.mp4)
  add_test(NAME cli.cycles.setup.silhouettes
           COMMAND ${KEYANIM_EXE} -q silhouettes ${_cyc_clip}/clip.mp4 --out ${_cyc_work}/sil)
  set_tests_properties(cli.cycles.setup.silhouettes PROPERTIES FIXTURES_SETUP cycles_sil)
  add_test(NAME cli.cycles.setup.analyze
           COMMAND ${KEYANIM_EXE} -q analyze ${_cyc_work}/sil --out ${_cyc_work}/model.json)
  set_tests_properties(cli.cycles.setup.analyze PROPERTIES FIXTURES_REQUIRED cycles_sil
    FIXTURES_SETUP cycles_model)

  # The period is cycle_frames = 30 within one frame; fps 30 comes from clip.json
  # (found through silhouettes.json's source); 3 cycles of 30 in 90 frames.
  add_test(NAME cli.cycles.json COMMAND ${KEYANIM_EXE} cycles ${_cyc_work}/model.json --json)
  set_tests_properties(cli.cycles.json PROPERTIES FIXTURES_REQUIRED cycles_model
    FIXTURES_SETUP cycles_file
    PASS_REGULAR_EXPRESSION "\"fps\": 30\\.0.*\"period_frames\": (29\\.[0-9]+|30\\.[0-9]+|30|31\\.0),.*\"period_seconds\": (0\\.9[6-9]|1\\.0)")
  add_test(NAME cli.cycles.text COMMAND ${KEYANIM_EXE} cycles ${_cyc_work}/model.json
           --out ${_cyc_work}/text.cycles.json)
  set_tests_properties(cli.cycles.text PROPERTIES FIXTURES_REQUIRED cycles_model
    PASS_REGULAR_EXPRESSION "period: (29|30)\\.[0-9]+ frames = [0-9.]+ s at 30 fps.*cycle starts \\(frames\\): [0-9]+ [0-9]+")

  add_test(NAME cli.cycles.setup.predict
           COMMAND ${KEYANIM_EXE} -q predict ${_cyc_work}/model.json --keys 0,8,15,23
                   --poses ${KEYANIM_DATA_DIR}/rigs/horse_breed/gallop.gt.csv
                   --frame-map ${_cyc_clip}/clip.json
                   --rig ${KEYANIM_DATA_DIR}/rigs/horse_breed/horse_breed.glb
                   --out ${_cyc_work}/pred)
  set_tests_properties(cli.cycles.setup.predict PROPERTIES FIXTURES_REQUIRED cycles_model
    FIXTURES_SETUP cycles_pred)
  add_test(NAME cli.cycles.loop
           COMMAND ${KEYANIM_EXE} loop ${_cyc_work}/pred.glb --cycles ${_cyc_work}/model.json.cycles.json
                   --out ${_cyc_work}/loop.glb)
  set_tests_properties(cli.cycles.loop PROPERTIES FIXTURES_REQUIRED "cycles_pred;cycles_file"
    PASS_REGULAR_EXPRESSION "loop: mean of [2-3] cycle\\(s\\), 30 frames at 30 fps")
  add_test(NAME cli.cycles.loop_wrong_length
           COMMAND ${KEYANIM_EXE} loop ${KEYANIM_DATA_DIR}/rigs/horse_breed/horse_breed.glb
                   --cycles ${_cyc_work}/model.json.cycles.json --out ${_cyc_work}/never.glb)
  set_tests_properties(cli.cycles.loop_wrong_length PROPERTIES FIXTURES_REQUIRED cycles_file
    PASS_REGULAR_EXPRESSION "keyanim: error: .*horse_breed.glb: animation '.*' has [0-9]+ frames but")

  add_test(NAME cli.cycles.report
           COMMAND ${KEYANIM_EXE} report ${_cyc_work}/model.json --out ${_cyc_work}/report.html)
  set_tests_properties(cli.cycles.report PROPERTIES FIXTURES_REQUIRED cycles_file
    PASS_REGULAR_EXPRESSION "report: 90 frames, 90 thumbnails, keys [0-9, ]+, period (29|30)\\.[0-9]+ frames")
endif()
