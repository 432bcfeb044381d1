# `keyanim silhouettes` on the bundled clip, and its bad-input errors.
set(_sil_clip ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate)
set(_sil_tmp ${CMAKE_BINARY_DIR}/test_tmp/cli_video)
file(MAKE_DIRECTORY ${_sil_tmp})

add_test(NAME cli_silhouettes_plate
  COMMAND ${KEYANIM_EXE} silhouettes ${_sil_clip}/clip.mp4 --out ${_sil_tmp}/plate
          --truth ${_sil_clip}/masks)
# 12 frames, the method auto picks with background.png beside the clip, and a
# mean IoU of at least 0.90 against the exact masks.
set_tests_properties(cli_silhouettes_plate PROPERTIES
  PASS_REGULAR_EXPRESSION "mean IoU 0\\.(9[0-9]|[0-9]9)[0-9]* over 12 frames")

add_test(NAME cli_silhouettes_plate_json
  COMMAND ${KEYANIM_EXE} silhouettes ${_sil_clip}/clip.mp4 --out ${_sil_tmp}/plate_json
          --size 64x32 --json)
set_tests_properties(cli_silhouettes_plate_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"method\": \"background\"[^}]*\"width\": 64")

add_test(NAME cli_silhouettes_missing_file
  COMMAND ${KEYANIM_EXE} silhouettes ${_sil_tmp}/nope.mp4 --out ${_sil_tmp}/missing)
set_tests_properties(cli_silhouettes_missing_file PROPERTIES
  PASS_REGULAR_EXPRESSION "error: .*nope\\.mp4: no such file")

# The first 1000 bytes of a real mp4: cannot be opened; nothing is written.
file(READ ${_sil_clip}/clip.mp4 _sil_head LIMIT 1000 HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" _sil_head_esc "${_sil_head}")
add_test(NAME cli_silhouettes_corrupt_video
  COMMAND sh -c "printf '${_sil_head_esc}' > ${_sil_tmp}/broken.mp4 && rm -rf ${_sil_tmp}/broken_out && ! ${KEYANIM_EXE} silhouettes ${_sil_tmp}/broken.mp4 --out ${_sil_tmp}/broken_out 2>&1 | tee /dev/stderr | grep -q 'broken.mp4: cannot open video' && echo MATCH_FAILED; test ! -e ${_sil_tmp}/broken_out && echo NOTHING_WRITTEN")
set_tests_properties(cli_silhouettes_corrupt_video PROPERTIES
  PASS_REGULAR_EXPRESSION "NOTHING_WRITTEN" FAIL_REGULAR_EXPRESSION "MATCH_FAILED")

# A clip of the background only: no animal, non-zero exit, no output folder.
add_test(NAME cli_silhouettes_no_animal
  COMMAND sh -c "rm -rf ${_sil_tmp}/bgonly ${_sil_tmp}/bgonly_out && mkdir -p ${_sil_tmp}/bgonly/frames && cp ${_sil_clip}/background.png ${_sil_tmp}/bgonly/frames/0000.png && cp ${_sil_clip}/background.png ${_sil_tmp}/bgonly/frames/0001.png && cp ${_sil_clip}/background.png ${_sil_tmp}/bgonly/ && ${KEYANIM_EXE} silhouettes ${_sil_tmp}/bgonly/frames --out ${_sil_tmp}/bgonly_out; echo rc=$?; test ! -e ${_sil_tmp}/bgonly_out && echo NOTHING_WRITTEN")
set_tests_properties(cli_silhouettes_no_animal PROPERTIES
  PASS_REGULAR_EXPRESSION "0000\\.png: no animal found.*rc=1.*NOTHING_WRITTEN")

add_test(NAME cli_silhouettes_empty_folder
  COMMAND sh -c "rm -rf ${_sil_tmp}/empty && mkdir -p ${_sil_tmp}/empty && ${KEYANIM_EXE} silhouettes ${_sil_tmp}/empty --out ${_sil_tmp}/empty_out")
set_tests_properties(cli_silhouettes_empty_folder PROPERTIES
  PASS_REGULAR_EXPRESSION "empty: no frames")

add_test(NAME cli_silhouettes_bad_size
  COMMAND ${KEYANIM_EXE} silhouettes ${_sil_clip}/clip.mp4 --out ${_sil_tmp}/bad --size 96by48)
set_tests_properties(cli_silhouettes_bad_size PROPERTIES PASS_REGULAR_EXPRESSION "--size '96by48'")

# Method auto on a Muybridge-style plate sequence with no background image:
# the horse stays in place before the white backdrop, so the median of the
# frames holds it; auto says so and runs GrabCut from the box it finds by the
# horse's contrast with the frame's border. 0.85 is the issue's floor for
# such clips (the median gave 0.19).
add_test(NAME cli_silhouettes_auto_plate_without_background
  COMMAND sh -c "rm -rf ${_sil_tmp}/noplate && mkdir -p ${_sil_tmp}/noplate && cp ${_sil_clip}/clip.mp4 ${_sil_tmp}/noplate/ && ${KEYANIM_EXE} silhouettes ${_sil_tmp}/noplate/clip.mp4 --out ${_sil_tmp}/noplate/out --truth ${_sil_clip}/masks")
set_tests_properties(cli_silhouettes_auto_plate_without_background PROPERTIES
  PASS_REGULAR_EXPRESSION "auto picked grabcut: fixed camera, no background image, and the animal stays in place before the border's colours \\([0-9]+% [^\n]*: grabcut from its box [0-9]+,[0-9]+,[0-9]+,[0-9]+ on frame 0\n.*mean IoU 0\\.(8[5-9]|9[0-9])[0-9]* over 12 frames")

# The same on a shared fixed-camera clip (a deer running on a treadmill)
# without its background.png.
set(_sil_deer ${KEYANIM_DATA_DIR}/clips/deer_run_static)
add_test(NAME cli_silhouettes_auto_treadmill_without_background
  COMMAND sh -c "test -f ${_sil_deer}/clip.mp4 || { echo 'no shared data at ${_sil_deer}: skipped'; exit 77; }; rm -rf ${_sil_tmp}/nodeer && mkdir -p ${_sil_tmp}/nodeer && cp ${_sil_deer}/clip.mp4 ${_sil_tmp}/nodeer/ && ${KEYANIM_EXE} silhouettes ${_sil_tmp}/nodeer/clip.mp4 --out ${_sil_tmp}/nodeer/out --truth ${_sil_deer}/masks")
set_tests_properties(cli_silhouettes_auto_treadmill_without_background PROPERTIES
  SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "auto picked grabcut: fixed camera, no background image, and the animal stays in place.*mean IoU 0\\.(8[5-9]|9[0-9])[0-9]* over 86 frames")

# A prompt with method auto: GrabCut from it (0.87 measured with this box).
add_test(NAME cli_silhouettes_auto_with_prompt
  COMMAND ${KEYANIM_EXE} silhouettes ${_sil_clip}/clip.mp4 --out ${_sil_tmp}/auto_prompt
          --box 70,40,180,110 --truth ${_sil_clip}/masks)
set_tests_properties(cli_silhouettes_auto_with_prompt PROPERTIES PASS_REGULAR_EXPRESSION
  "auto picked grabcut: a prompt was given \\(box 70,40,180,110 on frame 0\\): grabcut from it\n.*mean IoU 0\\.(8[5-9]|9[0-9])[0-9]* over 12 frames")
# A method that cannot use a prompt refuses it instead of ignoring it.
add_test(NAME cli_silhouettes_prompt_refused
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=silhouettes;${_sil_clip}/clip.mp4;--out;${_sil_tmp}/refused;--method;background;--point;100,80"
          "-DEXPECT=silhouettes: silhouette options: a prompt \\(box or point\\) is for the methods auto, grabcut and learned; method background does not use one"
          -DNEVER=${_sil_tmp}/refused
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
# A learned size the model cannot take names its flag, for silhouettes and run alike.
add_test(NAME cli_silhouettes_bad_learned_size
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=silhouettes;${_sil_clip}/clip.mp4;--out;${_sil_tmp}/bad_size;--method;learned;--learned-size;65"
          "-DEXPECT=silhouettes: --learned-size 65: expected a multiple of 64 in 64..1024 \\(0: the default\\)"
          -DNEVER=${_sil_tmp}/bad_size
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
add_test(NAME cli_run_bad_learned_size
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=run;${_sil_clip}/clip.mp4;--rig;${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb;--out;${_sil_tmp}/bad_size_run;--learned-size;100"
          "-DEXPECT=run: --learned-size 100: expected a multiple of 64 in 64..1024 \\(0: the default\\)"
          -DNEVER=${_sil_tmp}/bad_size_run
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
