// `keyanim report MODEL --out report.html`: the report (app/report.h).
#include "commands/job_command.h"
#include "keyanim/app/report.h"

KEYANIM_JOB_COMMAND(
    Report, "report", app::RunReport, app::ReportOptions,
    "Self-contained HTML report (inline SVG plots, embedded silhouettes) of a model")
    .Arg("model", &O::model, "Model file (keyanim analyze)")
    .Flag("out", &O::out, "HTML file to write", kRequired)
    .Flag("cycles", &O::cycles, "Cycles file (default MODEL.cycles.json, else computed)")
    .Flag("keys", &O::keys, "Key frames to highlight, 0-based (default: the keys `keyanim keys` picks)")
    .Flag("count", &O::num_keys, "Number of keys the criteria choose", kShowDefault, "n")
    .Flag("max-thumbnails", &O::max_thumbnails, "Contact sheet size (every k-th frame)",
          kShowDefault);
}
