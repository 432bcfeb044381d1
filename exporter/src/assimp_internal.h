// Internal to keyanim_exporter: the pieces of the Assimp rig import shared by
// assimp_import.cc (skeleton), assimp_mesh.cc (meshes), assimp_animation.cc (clips),
// axis_conventions.cc (file frame -> keyanim model space) and glb_container.cc.
// Not installed; includes Assimp types on purpose.
#pragma once

#include <assimp/scene.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/base/transform.h"
#include "keyanim/exporter/format.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/rig/skeleton.h"

namespace keyanim::assimp_internal {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m);
// Global (scene root to node) transform of `node`, in the file's units and axes.
Eigen::Matrix4d NodeWorld(const aiNode* node);

// How one file's world frame maps to keyanim model space (skeleton.h).
struct FileFrame {
  // model = to_model * file_world; a similarity (rotation, uniform scale).
  Eigen::Matrix4d to_model = Eigen::Matrix4d::Identity();
  std::string up_axis = "+Y";       // the file's up axis, in the file's own axes
  std::string forward_axis = "+Z";  // the direction the model faces, in the file's axes
  double unit_scale = 1.0;          // length factor included in to_model
  std::vector<std::string> notes;   // what was resolved (for warnings)
};

// Reads the axis and unit metadata of an FBX / COLLADA / glTF scene (see the
// top of assimp_import.cc for the conventions of each format).
FileFrame ResolveFileFrame(const aiScene& scene, RigFormat format, const std::string& path);

// Checks a .glb container (header, chunk lengths, JSON chunk parses) before
// Assimp sees it: Assimp 5.2.5 accepts some truncated files and reads past the
// end of others. Errors start with `path`.
Status ValidateGlbContainer(const std::string& path);

// Checks a binary FBX's node records and array headers (counts against the
// bytes stored) before Assimp sees it: Assimp 5.2.5 allocates an array's
// buffer from its element count alone. Errors start with `path`.
Status ValidateFbxBinary(const std::string& path);

// The bounded child's work: it puts its result in the n bytes that
// `allocate(n)` gives (once; null when they cannot be had), shared with the
// parent, and returns its Status.
using BoundedWork = std::function<Status(const std::function<char*(size_t n)>& allocate)>;
// The parent's reading of those bytes once the child has ended with Ok.
using BoundedResult = std::function<Status(const char* data, size_t size)>;

// Runs `work` (the import of `path`) in a forked child limited to
// `timeout_s` of wall time and `memory_mib` MiB of address space beyond the
// parent's (0: 2 GiB + 256 x the file's size), then `consume` on its result.
// Returns work's or consume's error, or DataLoss naming `path` when the child
// ran out of time or memory or died.
Status RunBounded(const std::string& path, const BoundedWork& work, const BoundedResult& consume,
                  double timeout_s, long memory_mib);

// The skeleton as found in the Assimp scene, in keyanim model space.
struct SceneSkeleton {
  Skeleton skeleton;                 // rest_local already in model space / units
  std::vector<const aiNode*> nodes;  // the Assimp node of each joint
  // Per joint: for roots, the model-space matrix of the (non-joint) parent
  // node chain at rest, to_model * parent world; unused for other joints.
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> root_parent;
  // Per joint: uniform scale of its root's parent chain (file lengths below a
  // root are multiplied by it to reach model units).
  std::vector<double> chain_scale;
};

// Local joint transform from the file's local TRS: roots are composed with
// `root_parent` (and its scale removed), other joints get their translation
// scaled by `chain_scale`.
Transform LocalToModel(const SceneSkeleton& skel, int joint, const Eigen::Matrix4d& root_parent,
                       const Transform& file_local);

// The first node showing each mesh, and the joint above it (-1: none).
struct MeshInstance {
  const aiMesh* mesh = nullptr;
  int joint = -1;
};

// Every mesh of `scene` once, in the depth-first node order `dfs`, with its
// transform to model space in *mesh_to_model (`to_model` x its node's world
// matrix; glTF's skinned meshes are already in the bind space: `to_model`).
std::vector<MeshInstance> FindMeshInstances(
    const aiScene& scene, const std::vector<const aiNode*>& dfs,
    const std::vector<const aiNode*>& joints, RigFormat format, const Eigen::Matrix4d& to_model,
    std::map<const aiMesh*, Eigen::Matrix4d>* mesh_to_model);

// Converts the instances into rig->meshes (skinned, or rigid on their joint);
// a mesh neither skinned nor under a joint is skipped with a warning.
void AddMeshes(const std::vector<MeshInstance>& instances,
               const std::map<const aiMesh*, Eigen::Matrix4d>& mesh_to_model,
               const std::map<std::string, int>& joint_index, const RigImportOptions& options,
               RigImportReport* report, Rig* rig);

struct AnimationContext {
  RigFormat format = RigFormat::kUnknown;
  std::string path;
  double default_fps = 30.0;
  double model_size = 1.0;                    // for the translation-channel threshold
  std::vector<std::string> dae_action_names;  // COLLADA action names read from the file text
  std::string container_name;                 // the non-joint node above the roots ("Armature")
};

// Every animation of the scene sampled per frame (see assimp_animation.cc).
Result<std::vector<Clip>> SampleAnimations(const aiScene& scene, const SceneSkeleton& skel,
                                           const AnimationContext& context,
                                           RigImportReport* report);

// Action names of a Blender COLLADA file, recovered from its <animation id>s
// (Assimp names the merged animation after the armature).
std::vector<std::string> ReadColladaActionNames(const std::string& path,
                                                const std::string& container_name);

}  // namespace keyanim::assimp_internal
