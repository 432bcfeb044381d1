// The spelling of every enum a command flag takes, in the order help lists
// the choices (flag_codec.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "commands/flag_codec.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_selection.h"
#include "keyanim/app/rig_export.h"
#include "keyanim/app/study.h"
#include "keyanim/exporter/bvh_write.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/model/key_model.h"
#include "keyanim/render/silhouette_renderer.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::plugin::commands {

template <class E>
using NameTable = std::vector<std::pair<E, std::string>>;

// EnumNames<E>::Get() = the (value, name) pairs given: for the enums that
// have no name function of their own.
#define KEYANIM_ENUM_NAMES(E, ...)                      \
  template <>                                           \
  struct EnumNames<E> {                                 \
    static NameTable<E> Get() { return {__VA_ARGS__}; } \
  }

// EnumNames<E>::Get() = each value given with the name its own module gives
// it (NAME_FN), so that a spelling lives in one place.
#define KEYANIM_ENUM_NAMES_FROM(E, NAME_FN, ...)                               \
  template <>                                                                  \
  struct EnumNames<E> {                                                        \
    static NameTable<E> Get() {                                                \
      NameTable<E> table;                                                      \
      for (E value : {__VA_ARGS__}) table.emplace_back(value, NAME_FN(value)); \
      return table;                                                            \
    }                                                                          \
  }

KEYANIM_ENUM_NAMES_FROM(KeyModelVariant, KeyModelVariantName, KeyModelVariant::kLinear,
                        KeyModelVariant::kAffine);
KEYANIM_ENUM_NAMES_FROM(app::WeightSource, app::WeightSourceName, app::WeightSource::kKeyModel,
                        app::WeightSource::kRbf, app::WeightSource::kPhase,
                        app::WeightSource::kRender);
KEYANIM_ENUM_NAMES_FROM(BlendSpace, BlendSpaceName, BlendSpace::kEuler, BlendSpace::kQuaternion,
                        BlendSpace::kLogMap);
KEYANIM_ENUM_NAMES_FROM(KeyCriterion, KeyCriterionName, KeyCriterion::kCondition,
                        KeyCriterion::kSpline, KeyCriterion::kCluster, KeyCriterion::kOptimal,
                        KeyCriterion::kPhase);
KEYANIM_ENUM_NAMES_FROM(SilhouetteMethod, MethodName, SilhouetteMethod::kAuto,
                        SilhouetteMethod::kColor, SilhouetteMethod::kBackground,
                        SilhouetteMethod::kPan, SilhouetteMethod::kLearned,
                        SilhouetteMethod::kGrabCut, SilhouetteMethod::kMasks);
KEYANIM_ENUM_NAMES_FROM(SilhouetteGeometry, SilhouetteGeometryName,
                        SilhouetteGeometry::kSkinnedMesh, SilhouetteGeometry::kPieces,
                        SilhouetteGeometry::kEllipsoids);
KEYANIM_ENUM_NAMES(BvhRotationOrder, {BvhRotationOrder::kZXY, "zxy"},
                   {BvhRotationOrder::kZYX, "zyx"});
KEYANIM_ENUM_NAMES(app::Proxies, {app::Proxies::kPieces, "pieces"},
                   {app::Proxies::kEllipsoids, "ellipsoids"}, {app::Proxies::kBoth, "both"});
KEYANIM_ENUM_NAMES(app::Trajectories, {app::Trajectories::kRaw, "raw"},
                   {app::Trajectories::kFiltered, "filtered"});
KEYANIM_ENUM_NAMES(app::StudySource, {app::StudySource::kExact, "exact"},
                   {app::StudySource::kOwn, "own"});

#undef KEYANIM_ENUM_NAMES
#undef KEYANIM_ENUM_NAMES_FROM

}  // namespace keyanim::plugin::commands
