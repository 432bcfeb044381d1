// `keyanim silhouettes INPUT --out DIR` (app/silhouettes.h).
#include "commands/enum_names.h"
#include "commands/job_command.h"
#include "commands/shared_flags.h"
#include "keyanim/app/silhouettes.h"

KEYANIM_JOB_COMMAND(Silhouettes, "silhouettes", app::RunSilhouettes, app::SilhouettesOptions,
                    "Segment the animal in a video (or image folder) and write blurred, centred "
                    "silhouettes")
    .Arg("input", &O::input, "Video file (e.g. clip.mp4) or folder of frames")
    .Flag("out", &O::out, "Output folder (silhouettes/, masks/, silhouettes.json)", kRequired)
    .Flag("method", &O::method, "auto | color | background | pan | learned | grabcut | masks",
          kShowDefault)
    .Flag("background", &O::background,
          "Background image (default: background.png beside the input, if any)")
    .Flag("size", &O::size, "Silhouette size WxH", kShowDefault)
    .Flag("truth", &O::truth,
          "Folder of exact masks %04d.png (255 = animal): print per-frame and mean IoU")
    .Flag("color", &O::color, "Animal colour hint B,G,R (method color)")
    .Flag("pixel", &O::pixel, "A pixel X,Y of the animal in frame 0 (method color)")
    .Flag("threshold", &O::threshold,
          "Foreground threshold on the background difference (1..254; default 20 for the "
          "first look, 16 against the learnt background)")
    .Flag("threads", &O::threads, "Threads segmenting frames (0: one per core)", kShowDefault)
    .Flag("sigma", &O::sigma, "Blur sigma in silhouette pixels")
    .Then(SegmentationHintFlags(&O::hints))
    .Flag("json", &O::json, "Print a JSON summary on stdout");
}
