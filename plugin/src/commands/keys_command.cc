// `keyanim keys MODEL`: key selection (app/key_selection.h).
#include "commands/enum_names.h"
#include "commands/job_command.h"
#include "keyanim/app/key_selection.h"

KEYANIM_JOB_COMMAND(Keys, "keys", app::RunKeys, app::KeysOptions,
                    "Choose the key frames (0-based) of an analysis model")
    .Arg("model", &O::model, "Model file (keyanim analyze)")
    .Flag("count", &O::count, "Number of keys", kShowDefault, "n")
    .Flag("criterion", &O::criterion,
          "phase (even over the gait cycle; condition without one) | condition | spline | cluster "
          "| optimal",
          kShowDefault)
    .Flag("variant", &O::variant, "Key model: linear (the study) | affine", kShowDefault)
    .Flag("trajectories", &O::trajectories, "raw | filtered (Fourier)", kShowDefault)
    .Flag("reference", &O::reference,
          "Reference poses: CSV, one row per frame, nr numeric columns, header optional")
    .Flag("stats", &O::stats,
          "With --reference: error statistics per key count (fig. 4.7), best/worst tables")
    .Flag("max-count", &O::max_count, "Largest key count of --stats", kShowDefault)
    .Flag("suggest", &O::suggest,
          "Also name the frame where one more key would help most (from the images alone)")
    .Flag("keys", &O::current,
          "With --suggest: the current keys, 0-based (default: --count "
          "keys of --criterion)")
    .Flag("estimator", &O::estimator,
          "With --suggest: the weights the prediction will use: phase, key-model (--variant), "
          "rbf, or render (measured by its phase start)",
          kShowDefault)
    .Flag("json", &O::json, "Print JSON");
}
