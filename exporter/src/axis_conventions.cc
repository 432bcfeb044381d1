// File frame -> keyanim model space (+Y up, the model faces +Z, its left is +X,
// lengths in the rig's own units). Per format (details: docs/rig_import.md):
//  - glTF 2.0: the spec's frame is already +Y up, +Z forward ("front"), metres:
//    identity.
//  - FBX: GlobalSettings UpAxis/FrontAxis/CoordAxis (+ signs) give the file's
//    basis; keyanim X,Y,Z = CoordAxis, UpAxis, FrontAxis (FBX's front axis
//    points out of the model's face, so +Z). Lengths: an FBX unit is
//    UnitScaleFactor cm; we convert to metres (x UnitScaleFactor / 100), the
//    unit a glb has when Blender imports it, so Blender's FBX of a glb matches
//    the glb. Blender 3.4 (-Z forward, Y up, UnitScaleFactor 1) writes the
//    axis conversion and a x100 into the armature/mesh objects' own transforms
//    (which we fold into the root joints) and a header that maps to identity.
//  - COLLADA: Assimp 5.2.5 itself rotates the scene root for <up_axis> Z_UP /
//    X_UP and scales it by <unit meter>, so the scene is already +Y up in metres;
//    Blender's Z-up scene has the model facing -Y, which that rotation maps to +Z.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <string>

#include "assimp_internal.h"

namespace keyanim::assimp_internal {
namespace {

std::string AxisName(int axis, int sign) {
  static const char* kNames[] = {"X", "Y", "Z"};
  if (axis < 0 || axis > 2) return "?";
  return std::string(sign < 0 ? "-" : "+") + kNames[axis];
}

template <typename T>
bool MetaGet(const aiScene& scene, const char* key, T* value) {
  return scene.mMetaData != nullptr && scene.mMetaData->Get(key, *value);
}

FileFrame FbxFrame(const aiScene& scene) {
  FileFrame frame;
  int32_t up = 1, up_sign = 1, front = 2, front_sign = 1, coord = 0, coord_sign = 1;
  MetaGet(scene, "UpAxis", &up);
  MetaGet(scene, "UpAxisSign", &up_sign);
  MetaGet(scene, "FrontAxis", &front);
  MetaGet(scene, "FrontAxisSign", &front_sign);
  MetaGet(scene, "CoordAxis", &coord);
  MetaGet(scene, "CoordAxisSign", &coord_sign);
  float unit_cm = 1.0f;
  if (!MetaGet(scene, "UnitScaleFactor", &unit_cm) || !(unit_cm > 0.0f)) unit_cm = 1.0f;
  const std::array<int, 3> axes = {coord, up, front};
  const bool valid = up != front && up != coord && front != coord && up >= 0 && up < 3 &&
                     front >= 0 && front < 3 && coord >= 0 && coord < 3;
  Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();
  if (valid) {
    basis.setZero();
    const std::array<int, 3> signs = {coord_sign < 0 ? -1 : 1, up_sign < 0 ? -1 : 1,
                                      front_sign < 0 ? -1 : 1};
    for (int row = 0; row < 3; ++row) basis(row, axes[row]) = signs[row];
    if (basis.determinant() < 0) {
      // A left-handed header (CoordAxis sign flipped): keep a proper rotation
      // by taking the right-handed X; geometry is not mirrored by us.
      basis.row(0) = -basis.row(0);
      frame.notes.push_back("FBX header axes are left-handed; used the right-handed X");
    }
  } else {
    frame.notes.push_back("FBX header axes are invalid; assumed Y up, Z front");
  }
  frame.up_axis = AxisName(valid ? up : 1, up_sign);
  frame.forward_axis = AxisName(valid ? front : 2, front_sign);
  frame.unit_scale = static_cast<double>(unit_cm) / 100.0;
  frame.to_model.topLeftCorner<3, 3>() = frame.unit_scale * basis;
  return frame;
}

// <up_axis> and <unit meter> from the head of a COLLADA file (they sit in
// <asset>, before any geometry).
FileFrame ColladaFrame(const std::string& path) {
  FileFrame frame;
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  frame.up_axis = "+Y";
  frame.forward_axis = "+Z";
  if (head.find("<up_axis>Z_UP</up_axis>") != std::string::npos) {
    frame.up_axis = "+Z";
    frame.forward_axis = "-Y";  // Blender's convention: the front view looks along +Y
  } else if (head.find("<up_axis>X_UP</up_axis>") != std::string::npos) {
    frame.up_axis = "+X";
    frame.forward_axis = "+Z";
  }
  const size_t unit = head.find("<unit ");
  if (unit != std::string::npos) {
    const size_t meter = head.find("meter=\"", unit);
    if (meter != std::string::npos && meter < head.find('>', unit)) {
      frame.unit_scale = std::atof(head.c_str() + meter + 7);
      if (!(frame.unit_scale > 0.0)) frame.unit_scale = 1.0;
    }
  }
  // Assimp has already applied both to the scene root: nothing left to do.
  return frame;
}

}  // namespace

FileFrame ResolveFileFrame(const aiScene& scene, RigFormat format, const std::string& path) {
  switch (format) {
    case RigFormat::kFbxBinary:
    case RigFormat::kFbxAscii:
      return FbxFrame(scene);
    case RigFormat::kCollada:
      return ColladaFrame(path);
    default:
      return FileFrame{};
  }
}

}  // namespace keyanim::assimp_internal
