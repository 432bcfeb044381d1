// glTF 2.0 writer (layout: gltf_write.h). Debian's libtinygltf ships the
// implementation in the shared library, so this file includes the header
// only (no TINYGLTF_IMPLEMENTATION / STB defines here).
#include "keyanim/exporter/gltf_write.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "keyanim/base/file_util.h"

namespace keyanim {

namespace {

// Accumulates the one binary buffer of the file and the views/accessors on it.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model* model) : model_(model) {}

  // `count` elements of `type` (TINYGLTF_TYPE_*) made of `component` values.
  template <typename T>
  int Add(const std::vector<T>& values, int component, int type, size_t count, int target,
          bool min_max) {
    while (data_.size() % 4 != 0) data_.push_back(0);  // glTF alignment
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data_.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data_.insert(data_.end(), bytes, bytes + view.byteLength);
    model_->bufferViews.push_back(view);
    tinygltf::Accessor acc;
    acc.bufferView = static_cast<int>(model_->bufferViews.size()) - 1;
    acc.componentType = component;
    acc.type = type;
    acc.count = count;
    if (min_max && count > 0) {
      const size_t width = values.size() / count;
      acc.minValues.assign(width, std::numeric_limits<double>::infinity());
      acc.maxValues.assign(width, -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < values.size(); ++i) {
        acc.minValues[i % width] = std::min<double>(acc.minValues[i % width], values[i]);
        acc.maxValues[i % width] = std::max<double>(acc.maxValues[i % width], values[i]);
      }
    }
    model_->accessors.push_back(acc);
    return static_cast<int>(model_->accessors.size()) - 1;
  }

  template <typename Derived>
  int AddFloats(const Eigen::MatrixBase<Derived>& rows, int type, int target, bool min_max) {
    std::vector<float> v;
    v.reserve(rows.size());
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
      for (Eigen::Index c = 0; c < rows.cols(); ++c) v.push_back(static_cast<float>(rows(r, c)));
    return Add(v, TINYGLTF_COMPONENT_TYPE_FLOAT, type, static_cast<size_t>(rows.rows()), target,
               min_max);
  }

  int AddIndices(const Eigen::MatrixX3i& triangles) {
    std::vector<uint32_t> v;
    v.reserve(triangles.size());
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k) v.push_back(static_cast<uint32_t>(triangles(f, k)));
    return Add(v, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, v.size(),
               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
  }

  void Finish() {
    tinygltf::Buffer buffer;
    buffer.data = std::move(data_);
    model_->buffers.push_back(std::move(buffer));
  }

 private:
  tinygltf::Model* model_;
  std::vector<unsigned char> data_;
};

std::vector<double> ToVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::vector<double> ToVector(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

int AddNode(tinygltf::Model* model, const std::string& name, int parent) {
  tinygltf::Node node;
  node.name = name;
  model->nodes.push_back(node);
  const int index = static_cast<int>(model->nodes.size()) - 1;
  if (parent >= 0) model->nodes[parent].children.push_back(index);
  return index;
}

void SetTrs(tinygltf::Node* node, const Transform& t) {
  node->translation = ToVector(t.translation);
  node->rotation = ToVector(t.rotation.normalized());
  if ((t.scale - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff() > 0)
    node->scale = ToVector(t.scale);
}

int AddMaterial(tinygltf::Model* model, const std::string& name, const std::vector<double>& rgba) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = rgba;
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 1.0;
  if (rgba[3] < 1.0) m.alphaMode = "BLEND";
  model->materials.push_back(m);
  return static_cast<int>(model->materials.size()) - 1;
}

int AddMesh(tinygltf::Model* model, BufferBuilder* buf, const std::string& name,
            const Eigen::MatrixX3d& positions, const Eigen::MatrixX3d& normals,
            const Eigen::MatrixX2d& uvs, const Eigen::MatrixX3i& triangles, int material,
            std::map<std::string, int> extra_attributes = {}) {
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.material = material;
  prim.attributes["POSITION"] =
      buf->AddFloats(positions, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  if (normals.rows() == positions.rows())
    prim.attributes["NORMAL"] =
        buf->AddFloats(normals, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  if (uvs.rows() == positions.rows() && uvs.rows() > 0)
    prim.attributes["TEXCOORD_0"] =
        buf->AddFloats(uvs, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  for (const auto& [key, accessor] : extra_attributes) prim.attributes[key] = accessor;
  if (triangles.rows() > 0) prim.indices = buf->AddIndices(triangles);
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(prim);
  model->meshes.push_back(mesh);
  return static_cast<int>(model->meshes.size()) - 1;
}

// Unit sphere, `rings` latitude bands, `segments` longitudes (seam duplicated
// so uvs stay continuous); normals = positions.
int AddUnitSphere(tinygltf::Model* model, BufferBuilder* buf, int rings, int segments,
                  int material) {
  const int cols = segments + 1;
  Eigen::MatrixX3d p((rings + 1) * cols, 3);
  Eigen::MatrixX2d uv((rings + 1) * cols, 2);
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double th = M_PI * r / rings, ph = 2.0 * M_PI * s / segments;
      p.row(r * cols + s) << std::sin(th) * std::cos(ph), std::cos(th),
          -std::sin(th) * std::sin(ph);
      uv.row(r * cols + s) << static_cast<double>(s) / segments, static_cast<double>(r) / rings;
    }
  Eigen::MatrixX3i tris(2 * rings * segments, 3);
  int n = 0;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = r * cols + s, b = a + 1, c = a + cols, d = c + 1;
      // Counter-clockwise seen from outside; the pole bands get one triangle
      // per segment (the other would be degenerate, which readers turn into lines).
      if (r != 0) tris.row(n++) << a, c, b;
      if (r != rings - 1) tris.row(n++) << b, c, d;
    }
  tris.conservativeResize(n, 3);
  return AddMesh(model, buf, "ellipsoid_unit_sphere", p, p, uv, tris, material);
}

// JOINTS_k / WEIGHTS_k accessors holding influences [4k, 4k+4) of every vertex.
std::map<std::string, int> AddSkinAttributes(BufferBuilder* buf, const SkinnedMesh& mesh) {
  size_t widest = 1;
  for (const auto& in : mesh.influences) widest = std::max(widest, in.size());
  std::map<std::string, int> attrs;
  for (size_t set = 0; set * 4 < widest; ++set) {
    std::vector<uint16_t> joints;
    Eigen::MatrixX4d weights = Eigen::MatrixX4d::Zero(mesh.num_vertices(), 4);
    for (int v = 0; v < mesh.num_vertices(); ++v)
      for (size_t k = 0; k < 4; ++k) {
        const size_t i = set * 4 + k;
        const bool has = i < mesh.influences[v].size();
        joints.push_back(has ? static_cast<uint16_t>(mesh.influences[v][i].joint) : 0);
        if (has) weights(v, static_cast<int>(k)) = mesh.influences[v][i].weight;
      }
    attrs["JOINTS_" + std::to_string(set)] =
        buf->Add(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                 static_cast<size_t>(mesh.num_vertices()), TINYGLTF_TARGET_ARRAY_BUFFER, false);
    attrs["WEIGHTS_" + std::to_string(set)] =
        buf->AddFloats(weights, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  return attrs;
}

void AddSkinnedMeshes(tinygltf::Model* model, BufferBuilder* buf, const Rig& rig,
                      const std::vector<int>& joint_nodes, int armature, int material,
                      tinygltf::Scene* scene) {
  for (const SkinnedMesh& mesh : rig.meshes) {
    std::vector<float> ibm;
    for (const Eigen::Matrix4d& m : mesh.inverse_bind)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ibm.push_back(static_cast<float>(m(r, c)));  // column-major
    tinygltf::Skin skin;
    skin.name = mesh.name + ".skin";
    skin.joints = joint_nodes;
    skin.skeleton = armature;
    skin.inverseBindMatrices = buf->Add(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4,
                                        mesh.inverse_bind.size(), 0, false);
    model->skins.push_back(skin);
    const int mesh_index = AddMesh(model, buf, mesh.name, mesh.positions, mesh.normals, mesh.uvs,
                                   mesh.triangles, material, AddSkinAttributes(buf, mesh));
    const int node = AddNode(model, mesh.name + ".skin", -1);
    model->nodes[node].mesh = mesh_index;
    model->nodes[node].skin = static_cast<int>(model->skins.size()) - 1;
    // Ahead of "Armature", so readers walking the scene meet the skin first.
    scene->nodes.insert(scene->nodes.end() - 1, node);
  }
}

// Keys of one clip; rotation signs made continuous so LINEAR (slerp)
// interpolation takes the short way between keys.
void AddAnimation(tinygltf::Model* model, BufferBuilder* buf, const Rig& rig, const Clip& clip,
                  const std::vector<int>& joint_nodes, bool closing_key) {
  const int nf = clip.num_frames();
  const int keys = closing_key ? nf + 1 : nf;
  auto frame_of = [&](int k) { return k < nf ? k : 0; };
  std::vector<float> times;
  for (int k = 0; k < keys; ++k) times.push_back(static_cast<float>(k / clip.fps));
  const int input =
      buf->Add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, times.size(), 0, true);
  tinygltf::Animation anim;
  anim.name = clip.name;
  tinygltf::Value::Object extras;
  extras["fps"] = tinygltf::Value(clip.fps);
  extras["frames"] = tinygltf::Value(nf);
  anim.extras = tinygltf::Value(extras);
  const double size = std::max(rig.Size(), 1e-12);
  auto add_channel = [&](int joint, const std::string& path, const Eigen::MatrixXd& values) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.interpolation = "LINEAR";
    sampler.output = buf->AddFloats(
        values, values.cols() == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, 0, false);
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
    channel.target_node = joint_nodes[joint];
    channel.target_path = path;
    anim.channels.push_back(channel);
  };
  for (int j = 0; j < rig.skeleton.num_joints(); ++j) {
    Eigen::MatrixXd rot(keys, 4), trans(keys, 3), scale(keys, 3);
    Eigen::Quaterniond prev = clip.frames[0][j].rotation.normalized();
    double moved = 0.0, scaled = 0.0;
    for (int k = 0; k < keys; ++k) {
      const Transform& t = clip.frames[frame_of(k)][j];
      Eigen::Quaterniond q = t.rotation.normalized();
      if (q.dot(prev) < 0) q.coeffs() = -q.coeffs();
      prev = q;
      rot.row(k) << q.x(), q.y(), q.z(), q.w();
      trans.row(k) = t.translation.transpose();
      scale.row(k) = t.scale.transpose();
      moved =
          std::max(moved, (t.translation - rig.skeleton.rest_local[j].translation).norm() / size);
      scaled = std::max(scaled, (t.scale - rig.skeleton.rest_local[j].scale).cwiseAbs().maxCoeff());
    }
    add_channel(j, "rotation", rot);
    const bool flagged = !clip.has_translation.empty() && clip.has_translation[j];
    if (flagged || moved > 1e-9) add_channel(j, "translation", trans);
    if (scaled > 1e-9) add_channel(j, "scale", scale);
  }
  model->animations.push_back(anim);
}

// The whole model in memory; `summary` counts what went in.
tinygltf::Model BuildModel(const Rig& rig, const RigPieces* pieces, const GltfWriteOptions& options,
                           GltfWriteSummary* summary) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "keyanim rig export (tinygltf)";
  BufferBuilder buf(&model);
  tinygltf::Scene scene;
  scene.name = "rig";
  const int armature = AddNode(&model, "Armature", -1);
  scene.nodes.push_back(armature);
  const Skeleton& s = rig.skeleton;
  std::vector<int> joint_nodes(s.num_joints(), -1);
  for (int j = 0; j < s.num_joints(); ++j) joint_nodes[j] = AddNode(&model, s.names[j], -1);
  // Children lists in topological order so the file's nesting is stable.
  for (int j : s.TopologicalOrder()) {
    const int parent = s.parents[j] < 0 ? armature : joint_nodes[s.parents[j]];
    model.nodes[parent].children.push_back(joint_nodes[j]);
    SetTrs(&model.nodes[joint_nodes[j]], s.rest_local[j]);
  }
  summary->joints = s.num_joints();
  if (options.pieces && pieces != nullptr) {
    const int material = AddMaterial(&model, "piece", {0.8, 0.8, 0.8, 1.0});
    for (const JointPiece& p : pieces->pieces) {
      if (p.triangles.rows() == 0) continue;  // nothing to draw (see gltf_write.h)
      const int mesh = AddMesh(&model, &buf, s.names[p.joint] + ".piece", p.positions, p.normals,
                               p.uvs, p.triangles, material);
      const int node = AddNode(&model, s.names[p.joint] + ".piece", joint_nodes[p.joint]);
      model.nodes[node].mesh = mesh;
      ++summary->pieces;
    }
  }
  if (options.ellipsoids && pieces != nullptr && !pieces->ellipsoids.empty()) {
    const int material = AddMaterial(&model, "ellipsoid", {0.9, 0.5, 0.2, 1.0});
    const int sphere =
        AddUnitSphere(&model, &buf, options.sphere_rings, options.sphere_segments, material);
    for (const JointEllipsoid& e : pieces->ellipsoids) {
      const int node = AddNode(&model, s.names[e.joint] + ".ellipsoid", joint_nodes[e.joint]);
      Transform t;
      t.translation = e.center;
      t.rotation = Eigen::Quaterniond(e.axes).normalized();
      t.scale = e.radii;
      SetTrs(&model.nodes[node], t);
      model.nodes[node].scale = ToVector(e.radii);
      model.nodes[node].mesh = sphere;
      ++summary->ellipsoids;
    }
  }
  if (options.skinned_mesh) {
    const int material = AddMaterial(&model, "skin", {0.8, 0.8, 0.8, 1.0});
    AddSkinnedMeshes(&model, &buf, rig, joint_nodes, armature, material, &scene);
    summary->skinned_meshes = static_cast<int>(rig.meshes.size());
  }
  if (options.animations)
    for (const Clip& clip : rig.clips) {
      AddAnimation(&model, &buf, rig, clip, joint_nodes, options.closing_key);
      ++summary->animations;
    }
  buf.Finish();
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

}  // namespace

Status GltfWriteOptions::Validate() const {
  if (sphere_rings < 2 || sphere_segments < 3)
    return InvalidArgument(
        "glTF export: ellipsoid sphere needs >= 2 rings and >= 3 segments, got " +
        std::to_string(sphere_rings) + " x " + std::to_string(sphere_segments));
  return Status::Ok();
}

Result<GltfWriteSummary> WriteRigGltf(const std::string& path, const Rig& rig,
                                      const RigPieces* pieces, const GltfWriteOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate().WithContext(path));
  KEYANIM_RETURN_IF_ERROR(rig.Validate());
  if ((options.pieces || options.ellipsoids) && pieces == nullptr)
    return InvalidArgument(path + ": pieces or ellipsoids requested but none were built");
  if (pieces != nullptr)
    KEYANIM_RETURN_IF_ERROR(pieces->Validate(rig.skeleton.num_joints()).WithContext(path));
  if (options.skinned_mesh && rig.skeleton.num_joints() > 65535)
    return InvalidArgument(path + ": too many joints for glTF JOINTS_n (" +
                           std::to_string(rig.skeleton.num_joints()) + ")");
  GltfWriteSummary summary;
  std::string bytes;
  try {
    const tinygltf::Model model = BuildModel(rig, pieces, options, &summary);
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
      return Internal(path + ": tinygltf failed to serialise the model");
    bytes = out.str();
  } catch (const std::exception& e) {
    return Internal(path + ": glTF export failed: " + e.what());
  }
  KEYANIM_RETURN_IF_ERROR(WriteFileAtomic(path, bytes));
  summary.bytes = bytes.size();
  return summary;
}

}  // namespace keyanim
