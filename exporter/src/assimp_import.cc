// Rig import through Assimp 5.2.5: glTF 2.0 (.glb/.gltf), FBX (binary, as
// Blender 3.4 writes it) and COLLADA into core's Rig.
//
// Output frame: keyanim model space (skeleton.h): right-handed, +Y up, the model
// faces +Z, its left side is +X, lengths in the rig's units (those of its glb).
// Each format's conversion (axis_conventions.cc, docs/rig_import.md):
//   glTF     identity (the spec's frame is keyanim's).
//   FBX      basis from the GlobalSettings header (X = CoordAxis, Y = UpAxis,
//            Z = FrontAxis, with signs), lengths x UnitScaleFactor / 100 (FBX
//            centimetres -> metres = glb units). Blender's own axis conversion
//            and x100 sit in the "Armature" object's transform; that node is
//            not a joint and is folded into the root joints.
//   COLLADA  Assimp already rotates Z_UP files to Y up and applies <unit meter>.
// Joints: the bones of the skins, plus every other node below the skeleton's
// container node whose subtree holds no mesh (or holds a bone): this keeps
// unweighted joints (placeholders, IK roots) that some exporters (Blender's
// COLLADA) do not list as bones. The container is the top-level node (child of
// the scene root: Blender's armature object, the glbs' "Armature") above the
// bones' lowest common ancestor, or the scene root when that top-level node is
// itself a bone. (So a file whose top-level node is an unweighted joint that no
// skin lists would lose it; glTF skins list every joint.) The container and its ancestors
// ("Armature", the scene root) are folded into the root joints' transforms. Order: bones in skin
// order (for a glb that is the node order of the skin), then the other joints in depth-first order.
// Names: the file's node names; for COLLADA we ask Assimp for the <node name> attribute (Blender
// keeps the bone name there, e.g. "Fox_Tail4.001", while its ids are "Armature_Fox_Tail4_001").
// Rest pose = bind pose: from the skin's inverse bind matrices where a joint has
// one (FBX node transforms hold the pose at the exporter's current frame, not
// the rest), else from the node transform relative to its parent.
// Scale: joint frames carry no scale; the unit scale goes into translations.
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <new>
#include <set>
#include <string>
#include <vector>

#include "assimp_internal.h"
#include "keyanim/exporter/format.h"
#include "keyanim/exporter/rig_import.h"
#include "rig_wire.h"

namespace keyanim {
namespace ai = assimp_internal;

namespace assimp_internal {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

Eigen::Matrix4d NodeWorld(const aiNode* node) {
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
  for (const aiNode* n = node; n != nullptr; n = n->mParent)
    world = ToEigen(n->mTransformation) * world;
  return world;
}

Transform LocalToModel(const SceneSkeleton& skel, int joint, const Eigen::Matrix4d& root_parent,
                       const Transform& file_local) {
  if (skel.skeleton.parents[joint] >= 0) {
    Transform t = file_local;
    t.translation *= skel.chain_scale[joint];
    return t;
  }
  Transform t = Transform::FromMatrix(root_parent * file_local.Matrix());
  t.scale /= skel.chain_scale[joint];
  return t;
}

}  // namespace assimp_internal

namespace {

double UniformScale(const Eigen::Matrix4d& m) {
  return std::cbrt(std::abs(m.topLeftCorner<3, 3>().determinant()));
}

// The matrix with its linear part's scale removed (columns normalised).
Eigen::Matrix4d WithoutScale(Eigen::Matrix4d m) {
  for (int c = 0; c < 3; ++c) {
    const double n = m.block<3, 1>(0, c).norm();
    if (n > 0) m.block<3, 1>(0, c) /= n;
  }
  return m;
}

const aiNode* FindNode(const std::map<std::string, const aiNode*>& by_name,
                       const std::string& name) {
  auto it = by_name.find(name);
  return it == by_name.end() ? nullptr : it->second;
}

void IndexNodes(const aiNode* node, std::map<std::string, const aiNode*>* by_name,
                std::vector<const aiNode*>* dfs) {
  by_name->emplace(node->mName.C_Str(), node);  // first occurrence wins
  dfs->push_back(node);
  for (unsigned i = 0; i < node->mNumChildren; ++i) IndexNodes(node->mChildren[i], by_name, dfs);
}

bool IsAncestorOrSelf(const aiNode* ancestor, const aiNode* node) {
  for (const aiNode* n = node; n != nullptr; n = n->mParent)
    if (n == ancestor) return true;
  return false;
}

const aiNode* LowestCommonAncestor(const std::vector<const aiNode*>& nodes) {
  const aiNode* lca = nodes.front();
  for (const aiNode* n : nodes)
    while (!IsAncestorOrSelf(lca, n)) lca = lca->mParent;
  return lca;
}

struct Anchors {
  std::vector<std::string> bone_names;  // in skin order, first mesh first
  std::vector<const aiNode*> nodes;     // bone nodes, or animated nodes for skinless files
};

Result<Anchors> FindAnchors(const aiScene& scene,
                            const std::map<std::string, const aiNode*>& by_name,
                            const std::string& path, const RigImportOptions& options) {
  Anchors a;
  std::set<std::string> seen;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    for (unsigned b = 0; b < scene.mMeshes[m]->mNumBones; ++b) {
      const std::string name = scene.mMeshes[m]->mBones[b]->mName.C_Str();
      if (!seen.insert(name).second) continue;
      const aiNode* node = FindNode(by_name, name);
      if (node == nullptr)
        return DataLoss(path + ": skin bone '" + name + "' has no node in the scene");
      a.bone_names.push_back(name);
      a.nodes.push_back(node);
    }
  if (!a.nodes.empty()) return a;
  if (options.require_skin)
    return FailedPrecondition(path + ": no skin: none of its " + std::to_string(scene.mNumMeshes) +
                              " mesh(es) is bound to a skeleton");
  for (unsigned i = 0; i < scene.mNumAnimations; ++i)
    for (unsigned c = 0; c < scene.mAnimations[i]->mNumChannels; ++c)
      if (const aiNode* node =
              FindNode(by_name, scene.mAnimations[i]->mChannels[c]->mNodeName.C_Str()))
        a.nodes.push_back(node);
  if (a.nodes.empty())
    return FailedPrecondition(path + ": no skeleton: no skin and no animated node");
  return a;
}

bool SubtreeHasMesh(const aiNode* node) {
  if (node->mNumMeshes > 0) return true;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (SubtreeHasMesh(node->mChildren[i])) return true;
  return false;
}

bool SubtreeHas(const aiNode* node, const std::set<const aiNode*>& set) {
  if (set.count(node)) return true;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (SubtreeHas(node->mChildren[i], set)) return true;
  return false;
}

// The node the skeleton hangs under (see the top of the file): the top-level
// node (child of the scene root) above the bones' lowest common ancestor, or
// the scene root when that top-level node is itself a bone or the ancestor is
// the scene root.
const aiNode* SkeletonContainer(const std::set<const aiNode*>& anchors, const aiNode* lca) {
  if (lca->mParent == nullptr) return lca;
  const aiNode* top = lca;
  while (top->mParent->mParent != nullptr) top = top->mParent;
  return anchors.count(top) ? top->mParent : top;
}

// Joint nodes in output order (see the top of the file).
std::vector<const aiNode*> CollectJoints(const Anchors& anchors,
                                         const std::vector<const aiNode*>& dfs,
                                         const aiNode** container) {
  const std::set<const aiNode*> anchor_set(anchors.nodes.begin(), anchors.nodes.end());
  const aiNode* lca = LowestCommonAncestor(anchors.nodes);
  *container = SkeletonContainer(anchor_set, lca);
  std::vector<const aiNode*> joints;
  std::set<const aiNode*> chosen;
  for (const aiNode* n : anchors.nodes)
    if (chosen.insert(n).second) joints.push_back(n);
  for (const aiNode* n : dfs) {
    if (n == *container || chosen.count(n)) continue;
    if (!IsAncestorOrSelf(*container, n)) continue;
    if (SubtreeHas(n, anchor_set) || !SubtreeHasMesh(n)) {
      joints.push_back(n);
      chosen.insert(n);
    }
  }
  return joints;
}

// Model-space bind matrices (scale removed) of the bones, from the first mesh
// that lists each.
std::map<const aiNode*, Eigen::Matrix4d> BindMatrices(
    const aiScene& scene, const std::map<std::string, const aiNode*>& by_name,
    const std::map<const aiMesh*, Eigen::Matrix4d>& mesh_to_model) {
  std::map<const aiNode*, Eigen::Matrix4d> bind;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    auto it = mesh_to_model.find(mesh);
    if (it == mesh_to_model.end()) continue;
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiNode* node = FindNode(by_name, mesh->mBones[b]->mName.C_Str());
      if (node == nullptr || bind.count(node)) continue;
      const Eigen::Matrix4d offset = ai::ToEigen(mesh->mBones[b]->mOffsetMatrix);
      bind[node] = WithoutScale(it->second * offset.inverse());
    }
  }
  return bind;
}

struct SkeletonInputs {
  std::vector<const aiNode*> joints;
  std::map<const aiNode*, Eigen::Matrix4d> bind;
  Eigen::Matrix4d to_model;
};

ai::SceneSkeleton BuildSkeleton(const SkeletonInputs& in, const std::vector<const aiNode*>& dfs) {
  ai::SceneSkeleton s;
  const int n = static_cast<int>(in.joints.size());
  std::map<const aiNode*, int> index;
  for (int j = 0; j < n; ++j) index[in.joints[j]] = j;
  s.nodes = in.joints;
  s.skeleton.names.resize(n);
  s.skeleton.parents.assign(n, -1);
  s.skeleton.rest_local.resize(n);
  s.root_parent.assign(n, Eigen::Matrix4d::Identity());
  s.chain_scale.assign(n, 1.0);
  for (int j = 0; j < n; ++j) {
    const aiNode* node = in.joints[j];
    s.skeleton.names[j] = node->mName.C_Str();
    const aiNode* p = node->mParent;
    while (p != nullptr && !index.count(p)) p = p->mParent;
    if (p != nullptr) {
      s.skeleton.parents[j] = index[p];
    } else {
      s.root_parent[j] = in.to_model * ai::NodeWorld(node->mParent);
      s.chain_scale[j] = UniformScale(s.root_parent[j]);
    }
  }
  // Rest model matrices, parents first (depth-first order of the scene).
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> model(n);
  for (const aiNode* node : dfs) {
    auto it = index.find(node);
    if (it == index.end()) continue;
    const int j = it->second;
    const int parent = s.skeleton.parents[j];
    if (parent >= 0) s.chain_scale[j] = s.chain_scale[parent];
    auto b = in.bind.find(node);
    if (b != in.bind.end()) {
      model[j] = b->second;
    } else {
      const Transform local = ai::LocalToModel(
          s, j, s.root_parent[j], Transform::FromMatrix(ai::ToEigen(node->mTransformation)));
      model[j] = parent >= 0 ? Eigen::Matrix4d(model[parent] * local.Matrix()) : local.Matrix();
    }
    const Eigen::Matrix4d local =
        parent >= 0 ? Eigen::Matrix4d(model[parent].inverse() * model[j]) : model[j];
    s.skeleton.rest_local[j] = Transform::FromMatrix(local);
  }
  return s;
}

// A joint whose rest matrix has a zero axis has no rotation to recover: the
// decomposition divides by that scale (skeleton.h: joint frames carry none).
bool ZeroFreeScale(const Eigen::Matrix4d& m) {
  for (int i = 0; i < 3; ++i)
    if (!(m.topLeftCorner<3, 3>().col(i).norm() > 1e-9)) return false;
  return true;
}

unsigned ImportFlags(RigFormat format) {
  // Triangulate only; no PreTransformVertices / OptimizeGraph (they would bake
  // or drop joint nodes), no LimitBoneWeights (done here, with a warning), no
  // PopulateArmatureData (only fills aiBone::mArmature/mNode, which we resolve
  // by name ourselves). FBX and COLLADA arrive with one vertex per face corner:
  // JoinIdenticalVertices restores shared vertices (glTF is already indexed and
  // must keep its vertex count).
  unsigned flags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;
  if (format != RigFormat::kGlb && format != RigFormat::kGltf)
    flags |= aiProcess_JoinIdenticalVertices;
  return flags;
}

std::string DisplayFormat(RigFormat format) {
  switch (format) {
    case RigFormat::kGlb:
    case RigFormat::kGltf:
      return "gltf";
    case RigFormat::kFbxBinary:
    case RigFormat::kFbxAscii:
      return "fbx";
    case RigFormat::kCollada:
      return "collada";
    default:
      return "unknown";
  }
}

Result<const aiScene*> ReadScene(Assimp::Importer* importer, const std::string& path,
                                 RigFormat format, const RigImportOptions& options) {
  importer->SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer->SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  importer->SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  const aiScene* scene = importer->ReadFile(path, ImportFlags(format));
  if (scene == nullptr)
    return DataLoss(path + ": cannot read as " + RigFormatName(format) + ": " +
                    importer->GetErrorString());
  if (scene->mRootNode == nullptr) return DataLoss(path + ": the file has no scene graph");
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) && options.require_skin)
    return FailedPrecondition(path + ": no skin: the file has no mesh");
  return scene;
}

Result<Rig> ImportRigImpl(const std::string& path, const RigImportOptions& options,
                          RigImportReport* report) {
  KEYANIM_ASSIGN_OR_RETURN(const RigFormat format, DetectRigFormat(path));
  if (format == RigFormat::kUnknown)
    return DataLoss(path + ": not a model: content is neither glTF 2.0, FBX nor COLLADA");
  if (format == RigFormat::kGlb) KEYANIM_RETURN_IF_ERROR(ai::ValidateGlbContainer(path));
  if (format == RigFormat::kFbxBinary) KEYANIM_RETURN_IF_ERROR(ai::ValidateFbxBinary(path));
  Assimp::Importer importer;
  KEYANIM_ASSIGN_OR_RETURN(const aiScene* scene, ReadScene(&importer, path, format, options));

  std::map<std::string, const aiNode*> by_name;
  std::vector<const aiNode*> dfs;
  IndexNodes(scene->mRootNode, &by_name, &dfs);
  KEYANIM_ASSIGN_OR_RETURN(Anchors anchors, FindAnchors(*scene, by_name, path, options));
  const ai::FileFrame frame = ai::ResolveFileFrame(*scene, format, path);
  if (report)
    for (const std::string& note : frame.notes) report->warnings.push_back(path + ": " + note);

  const aiNode* container = nullptr;
  SkeletonInputs inputs;
  inputs.joints = CollectJoints(anchors, dfs, &container);
  inputs.to_model = frame.to_model;
  for (const aiNode* joint : inputs.joints)
    if (!(ZeroFreeScale(ai::ToEigen(joint->mTransformation))))
      return FailedPrecondition(path + ": joint '" + joint->mName.C_Str() +
                                "' has a zero (or non-finite) scale in its rest transform");
  std::map<std::string, int> joint_index;
  for (size_t j = 0; j < inputs.joints.size(); ++j)
    joint_index[inputs.joints[j]->mName.C_Str()] = static_cast<int>(j);

  std::map<const aiMesh*, Eigen::Matrix4d> mesh_to_model;
  const std::vector<ai::MeshInstance> instances =
      ai::FindMeshInstances(*scene, dfs, inputs.joints, format, frame.to_model, &mesh_to_model);
  inputs.bind = BindMatrices(*scene, by_name, mesh_to_model);
  ai::SceneSkeleton skel = BuildSkeleton(inputs, dfs);

  Rig rig;
  rig.source_path = path;
  rig.source_format = DisplayFormat(format);
  rig.source_up_axis = frame.up_axis;
  rig.source_forward_axis = frame.forward_axis;
  rig.unit_scale_applied = frame.unit_scale;
  rig.skeleton = skel.skeleton;
  ai::AddMeshes(instances, mesh_to_model, joint_index, options, report, &rig);
  if (options.require_skin && rig.meshes.empty())
    return FailedPrecondition(path + ": no skin: no mesh is bound to the skeleton");

  ai::AnimationContext context;
  context.format = format;
  context.path = path;
  context.default_fps = options.default_fps;
  context.model_size = rig.meshes.empty() ? 1.0 : std::max(rig.Size(), 1e-12);
  context.container_name = container ? container->mName.C_Str() : "";
  if (format == RigFormat::kCollada)
    context.dae_action_names = ai::ReadColladaActionNames(path, context.container_name);
  KEYANIM_ASSIGN_OR_RETURN(rig.clips, ai::SampleAnimations(*scene, skel, context, report));
  KEYANIM_RETURN_IF_ERROR(rig.Validate());
  return rig;
}

// ImportRigImpl with its exceptions as DataLoss; std::bad_alloc is left to
// the bounded child, which reports it as the memory limit.
Result<Rig> ImportRigCaught(const std::string& path, const RigImportOptions& options,
                            RigImportReport* report, bool rethrow_bad_alloc) {
  try {
    return ImportRigImpl(path, options, report);
  } catch (const std::bad_alloc&) {
    if (rethrow_bad_alloc) throw;
    return DataLoss(path + ": import failed: " + std::bad_alloc().what());
  } catch (const std::exception& e) {
    return DataLoss(path + ": import failed: " + e.what());
  } catch (...) {
    return DataLoss(path + ": import failed with an unknown exception");
  }
}

}  // namespace

Result<Rig> ImportRig(const std::string& path, const RigImportOptions& options,
                      RigImportReport* report) {
  if (options.timeout_s <= 0) return ImportRigCaught(path, options, report, false);
  // The whole import runs in the bounded child, which hands the Rig back.
  const auto work = [&](const std::function<char*(size_t)>& allocate) -> Status {
    RigImportReport child_report;
    KEYANIM_ASSIGN_OR_RETURN(const Rig imported,
                             ImportRigCaught(path, options, &child_report, true));
    char* out = allocate(rig_wire::EncodedSize(imported, child_report.warnings));
    if (out == nullptr) throw std::bad_alloc();  // the child's memory limit
    rig_wire::EncodeRig(imported, child_report.warnings, out);
    return Status::Ok();
  };
  Rig rig;
  const auto consume = [&](const char* data, size_t size) {
    return rig_wire::DecodeRig(data, size, path, &rig, report ? &report->warnings : nullptr);
  };
  KEYANIM_RETURN_IF_ERROR(
      ai::RunBounded(path, work, consume, options.timeout_s, options.memory_mib));
  return rig;
}

}  // namespace keyanim
