// `keyanim run VIDEO --rig RIG --out DIR [--poses POSES]`: the whole chain (app/run.h).
#include "commands/enum_names.h"
#include "commands/job_command.h"
#include "commands/shared_flags.h"
#include "keyanim/app/run.h"

KEYANIM_JOB_COMMAND(Run, "run", app::RunRun, app::RunOptions,
                    "The whole chain: video -> silhouettes -> analysis -> keys -> (with --poses) "
                    "prediction")
    .Arg("video", &O::video, "Video file or image folder")
    .Flag("rig", &O::rig, "The rig to animate", kRequired)
    .Then(KeyPoseFlags(&O::poses,
                       "Key poses (the posed template, a gt.csv or JSON); without: write "
                       "DIR/pose_template.glb",
                       "clip.json frame map for --poses", kPlain))
    .Flag("out", &O::out_dir, "Output folder", kRequired)
    .Flag("count", &O::num_keys, "Number of keys", kShowDefault)
    .Flag("criterion", &O::criterion,
          "Keys: phase (even over the gait cycle; condition without one) | condition (least "
          "cond of the key model)",
          kShowDefault)
    .Then(KeyModelFlags(&O::fit))
    .Flag("method", &O::method,
          "Segmentation: auto, color, background, pan, learned, grabcut or masks", kShowDefault)
    .Then(SegmentationHintFlags(&O::hints));
}
