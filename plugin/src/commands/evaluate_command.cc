// `keyanim evaluate ANIM --truth GT.csv [--keys K1,... [--blend B]]` (app/evaluate.h).
#include "commands/enum_names.h"
#include "commands/job_command.h"
#include "keyanim/app/evaluate.h"

KEYANIM_JOB_COMMAND(Evaluate, "evaluate", app::RunEvaluate, app::EvaluateJobOptions,
                    "Error of an animation against a ground-truth CSV")
    .Arg("anim", &O::anim, "Animation file (the .glb keyanim predict writes, or any rig file)")
    .Flag("animation", &O::animation, "Animation name in ANIM (default: first)")
    .Flag("truth", &O::truth, "Ground truth <anim>.gt.csv", kRequired)
    .Flag("frame-map", &O::frame_map, "clip.json mapping ANIM frame i to truth frame anim_frame")
    .Flag("moving-threshold", &O::moving_threshold_deg,
          "Joints whose true rotation spans more than this many degrees are scored", kShowDefault)
    .Flag("keys", &O::keys,
          "Key frames ANIM was predicted from (0-based): also the span floor of these keys, "
          "their poses the truth's")
    .Flag("blend", &O::blend, "Blend space of the span floor (the prediction's)", kShowDefault)
    .Flag("json", &O::json, "Print JSON");
}
