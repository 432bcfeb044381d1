// Flags several commands share, declared once so the commands stay alike:
// the key poses (--poses, --poses-animation, --frame-map) and the key model
// (--estimator, --variant, --blend, --fourier) of `predict` and `run`; the
// segmentation's hints (--box, --point, --prompt-frame, --masks, --model,
// --learned-size) of `silhouettes` and `run`.
#pragma once

#include "commands/enum_names.h"
#include "commands/options_binder.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_poses.h"
#include "keyanim/app/segmentation_hints.h"

namespace keyanim::plugin::commands {

// .Then(KeyPoseFlags(&O::poses, ...)): the poses' help differs per command.
template <class O>
auto KeyPoseFlags(app::KeyPosesSource O::*poses, const char* poses_help, const char* frame_map_help,
                  unsigned poses_traits) {
  using P = app::KeyPosesSource;
  return [=](OptionsBinder<O>& b) {
    b.Flag("poses", poses, &P::path, poses_help, poses_traits)
        .Flag("poses-animation", poses, &P::animation,
              "Animation of a --poses rig file (default: first)")
        .Flag("frame-map", poses, &P::frame_map, frame_map_help);
  };
}

// .Then(KeyModelFlags(&O::fit)).
template <class O>
auto KeyModelFlags(app::FitOptions O::*fit) {
  using F = app::FitOptions;
  return [=](OptionsBinder<O>& b) {
    b.Flag("estimator", fit, &F::estimator,
           "Weights from: phase (gait-phase interpolation; the affine key model on a clip "
           "without a gait period), key-model (the study's, --variant), rbf, or render (phase "
           "refined by rendering the key poses against the silhouettes); docs/weights.md "
           "compares them",
           kShowDefault)
        .Flag("variant", fit, &F::variant, "Key model: linear (the study's) or affine",
              kShowDefault)
        .Flag("blend", fit, &F::blend, "Rotation blending: euler, quaternion or logmap",
              kShowDefault)
        .Flag("fourier", fit, &F::fourier,
              "Key model on the Fourier-filtered trajectories (default: raw)");
  };
}

// .Then(SegmentationHintFlags(&O::hints)).
template <class O>
auto SegmentationHintFlags(app::SegmentationHints O::*hints) {
  using H = app::SegmentationHints;
  return [=](OptionsBinder<O>& b) {
    b.Flag("box", hints, &H::box, "The animal's box X,Y,W,H on the prompt frame (auto, grabcut, learned)")
        .Flag("point", hints, &H::point,
              "A pixel X,Y of the animal on the prompt frame (auto, grabcut, learned)")
        .Flag("prompt-frame", hints, &H::prompt_frame, "Frame of --box / --point", kShowDefault)
        .Flag("masks", hints, &H::masks,
              "Folder of your masks %04d.png (0/255, palette or alpha; method masks): no "
              "segmentation")
        .Flag("model", hints, &H::model,
              "Learned model (default: the one scripts/setup_learned.sh caches)")
        .Flag("learned-size", hints, &H::learned_size,
              "Learned model input's longer side on a --box region, a multiple of 64 (0: 512)",
              kShowDefault);
  };
}

}  // namespace keyanim::plugin::commands
