// predict, evaluate, run: thin CLI11 wrappers over plugin/predict_command.h.
#include <cstdio>
#include <memory>
#include <sstream>

#include "cli.h"
#include "keyanim/plugin/predict_command.h"

namespace keyanim::cli {

namespace {

// "3,7,11" -> {3, 7, 11}.
Result<std::vector<int>> ParseKeyList(const std::string& text) {
  std::vector<int> keys;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      const int k = std::stoi(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
      keys.push_back(k);
    } catch (const std::exception&) {
      return InvalidArgument("--keys: '" + item +
                             "' is not a frame number (expected e.g. 0,3,6,9)");
    }
  }
  if (keys.empty()) return InvalidArgument("--keys: no key frames given");
  return keys;
}

// The key-model flags predict and run share, declared once so both stay alike.
void AddKeyModelOptions(CLI::App* c, std::string* variant, std::string* blend, bool* fourier) {
  c->add_option("--variant", *variant, "Key model: linear (the study's) or affine")
      ->check(CLI::IsMember({"linear", "affine"}))
      ->capture_default_str();
  c->add_option("--blend", *blend, "Rotation blending: euler, quaternion or logmap")
      ->check(CLI::IsMember({"euler", "quaternion", "logmap"}))
      ->capture_default_str();
  c->add_flag("--fourier", *fourier,
              "Key model on the Fourier-filtered trajectories (default: raw)");
}

void RegisterPredict(CLI::App& app, Dispatcher& d) {
  auto o = std::make_shared<PredictCommandOptions>();
  auto keys = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "predict",
      "Predict every frame from key poses: writes OUT.glb, OUT.bvh, OUT.params.{json,csv}");
  c->add_option("model", o->model, "Analysis model (keyanim analyze) or silhouettes folder")
      ->required();
  c->add_option("--keys", *keys, "Key frames, 0-based video frames: K1,K2,...")->required();
  c->add_option("--poses", o->poses,
                "Key poses: rig file (its animation's frame k = key k), <anim>.gt.csv, or JSON")
      ->required();
  c->add_option("--poses-animation", o->poses_animation,
                "Animation of a --poses rig file (default: first)");
  c->add_option("--frame-map", o->frame_map,
                "clip.json: key k's pose is the animation's frame records[k].anim_frame");
  c->add_option("--rig", o->rig, "The rig to animate")->required();
  c->add_option("--out", o->out, "Output prefix")->required();
  AddKeyModelOptions(c, &o->variant, &o->blend, &o->fourier);
  c->add_option("--bvh-order", o->bvh_order, "BVH rotation channel order: zxy or zyx")
      ->check(CLI::IsMember({"zxy", "zyx"}))
      ->capture_default_str();
  c->callback([o, keys, &d] {
    d.action = [o, keys, &d]() -> Status {
      KEYANIM_ASSIGN_OR_RETURN(o->keys, ParseKeyList(*keys));
      o->quiet = d.quiet;
      KEYANIM_ASSIGN_OR_RETURN(PredictSummary s, RunPredict(*o));
      if (!d.quiet) {
        std::printf("predicted %d frames from %d keys (condition number %.3g)\n", s.frames, s.keys,
                    s.condition);
        for (const std::string& f : s.written) std::printf("wrote %s\n", f.c_str());
      }
      return Status::Ok();
    };
  });
}

void RegisterEvaluate(CLI::App& app, Dispatcher& d) {
  auto o = std::make_shared<EvaluateCommandOptions>();
  CLI::App* c = app.add_subcommand("evaluate", "Error of an animation against a ground-truth CSV");
  c->add_option("anim", o->anim,
                "Animation file (the .glb keyanim predict writes, or any rig file)")
      ->required();
  c->add_option("--animation", o->animation, "Animation name in ANIM (default: first)");
  c->add_option("--truth", o->truth, "Ground truth <anim>.gt.csv")->required();
  c->add_option("--frame-map", o->frame_map,
                "clip.json mapping ANIM frame i to truth frame anim_frame");
  c->add_option("--moving-threshold", o->moving_threshold_deg,
                "Joints whose true rotation spans more than this many degrees are scored")
      ->capture_default_str();
  c->add_flag("--json", o->json, "Print JSON");
  c->callback([o, &d] {
    d.action = [o]() -> Status {
      KEYANIM_ASSIGN_OR_RETURN(EvaluationReport r, RunEvaluate(*o));
      const std::string text = o->json ? EvaluationReportJson(r) : EvaluationReportText(r);
      std::fputs(text.c_str(), stdout);
      return Status::Ok();
    };
  });
}

void RegisterRun(CLI::App& app, Dispatcher& d) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "run",
      "The whole chain: video -> silhouettes -> analysis -> keys -> (with --poses) prediction");
  c->add_option("video", o->video, "Video file or image folder")->required();
  c->add_option("--rig", o->rig, "The rig to animate")->required();
  c->add_option(
      "--poses", o->poses,
      "Key poses (the posed template, a gt.csv or JSON); without: write DIR/pose_template.glb");
  c->add_option("--poses-animation", o->poses_animation,
                "Animation of a --poses rig file (default: first)");
  c->add_option("--frame-map", o->frame_map, "clip.json frame map for --poses");
  c->add_option("--out", o->out_dir, "Output folder")->required();
  c->add_option("--count", o->num_keys, "Number of keys")->capture_default_str();
  AddKeyModelOptions(c, &o->variant, &o->blend, &o->fourier);
  c->add_option("--method", o->silhouette_method, "Segmentation: auto, color, background, pan")
      ->check(CLI::IsMember({"auto", "color", "background", "pan"}))
      ->capture_default_str();
  c->callback([o, &d] {
    d.action = [o, &d]() -> Status {
      o->quiet = d.quiet;
      return RunRun(*o);
    };
  });
}

void RegisterStudy(CLI::App& app, Dispatcher& d) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* c = app.add_subcommand(
      "study", "The study's protocol on a test clip with ground truth (Markdown)");
  c->add_option("clip", o->clip_dir, "Clip folder (clip.json, clip.mp4, masks/)")->required();
  c->add_option("--sources", o->sources, "exact and/or own")->delimiter(',')->capture_default_str();
  c->add_option("--frames", o->frames, "First N frames only (0 = all)")->capture_default_str();
  c->add_option("--max-keys", o->max_keys, "Largest key count")->capture_default_str();
  c->add_flag("--stats", o->stats, "Fig. 4.7 and tables 4.1-4.2 (exhaustive)");
  c->callback([o, &d] {
    d.action = [o]() -> Status {
      KEYANIM_ASSIGN_OR_RETURN(std::string md, RunStudy(*o));
      std::fputs(md.c_str(), stdout);
      return Status::Ok();
    };
  });
}

}  // namespace

void RegisterPredictCommands(CLI::App& app, Dispatcher& dispatcher) {
  RegisterPredict(app, dispatcher);
  RegisterEvaluate(app, dispatcher);
  RegisterRun(app, dispatcher);
  RegisterStudy(app, dispatcher);
}

}  // namespace keyanim::cli
