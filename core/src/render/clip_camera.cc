// clip.json reader. The clips were rendered by Blender in its Z-up world; the
// rigs live in glTF's Y-up axes, which are keyanim's model space.
#include "base/json_int.h"
#include "keyanim/render/clip_camera.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "keyanim/base/file_util.h"

namespace keyanim {
namespace {

// keyanim (= glTF) coordinates of a Blender vector: (x, y, z)_b = (x, -z, y)_k.
Eigen::Matrix3d KeyanimFromBlender() {
  Eigen::Matrix3d m;
  m << 1, 0, 0,  //
      0, 0, 1,   //
      0, -1, 0;
  return m;
}

Eigen::Vector3d ReadVec3(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

}  // namespace

Eigen::Isometry3d CameraFromBlender(const Eigen::Vector3d& position_blender,
                                    const Eigen::Vector3d& euler_xyz_rad_blender) {
  // Blender's XYZ Euler: R = Rz * Ry * Rx, applied to the camera's own axes;
  // a Blender camera, like an OpenGL one, looks along its -Z with +Y up.
  const Eigen::Matrix3d r_blender =
      (Eigen::AngleAxisd(euler_xyz_rad_blender.z(), Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(euler_xyz_rad_blender.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(euler_xyz_rad_blender.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.linear() = KeyanimFromBlender() * r_blender;
  world_from_camera.translation() = KeyanimFromBlender() * position_blender;
  return world_from_camera;
}

Result<ClipCameras> ReadClipCameras(const std::string& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return NotFound(path + ": cannot read the clip description");
  ClipCameras out;
  out.path = path;
  try {
    const nlohmann::json j = nlohmann::json::parse(*text);
    out.source_glb = j.value("source_glb", "");
    out.animation = j.at("animation").get<std::string>();
    out.fps = j.value("fps", 30.0);
    out.width = internal::JsonInt(j.at("width"), "width");
    out.height = internal::JsonInt(j.at("height"), "height");
    const nlohmann::json& model = j.at("camera_model");
    if (model.value("type", "pinhole") != "pinhole")
      return InvalidArgument(path + ": camera_model.type is not 'pinhole'");
    const double focal = model.at("focal_px").get<double>();
    for (const nlohmann::json& r : j.at("records")) {
      ClipCameraRecord rec;
      rec.index = internal::JsonInt(r.at("index"), "index");
      rec.anim_frame = internal::JsonInt(r.at("anim_frame"), "anim_frame");
      rec.root_offset = ReadVec3(r.at("root_offset_gltf"));
      const nlohmann::json& c = r.at("camera");
      rec.camera.width = out.width;
      rec.camera.height = out.height;
      rec.camera.focal_px = focal;
      // Blender's default: no lens shift, principal point at the image centre.
      rec.camera.cx = out.width / 2.0;
      rec.camera.cy = out.height / 2.0;
      rec.camera.world_from_camera = CameraFromBlender(
          ReadVec3(c.at("position_blender")), ReadVec3(c.at("rotation_euler_xyz_blender")));
      if (Status s = rec.camera.Validate(); !s.ok())
        return InvalidArgument(path + ": record " + std::to_string(rec.index) + ": " + s.message());
      if (!rec.root_offset.allFinite())
        return InvalidArgument(path + ": record " + std::to_string(rec.index) +
                               ": non-finite root_offset_gltf");
      out.records.push_back(std::move(rec));
    }
  } catch (const std::exception& e) {
    return InvalidArgument(path + ": not a valid clip.json (" + e.what() + ")");
  }
  if (out.records.empty()) return InvalidArgument(path + ": no records");
  return out;
}

}  // namespace keyanim
