// Writing a rig as a standalone glTF 2.0 binary (.glb) through tinygltf: the
// joint hierarchy, the study's per-joint pieces and ellipsoid proxies
// (rig/build_pieces.h), optionally the skinned mesh itself, and the rig's clips
// as glTF animations. Used by `keyanim rig export` and by anything that writes
// "the rig with an animation baked".
//
// File layout (docs/formats.md, "rig export .glb"): one scene, frame and units
// of keyanim model space (skeleton.h; glTF's own +Y up, lengths unchanged).
//  * node "Armature" (identity) at the scene root; the joints below it, one
//    node per joint named as the joint, TRS = rest_local, nested as the
//    skeleton. Joint nodes carry no mesh.
//  * pieces: a child node "<joint>.piece" (identity TRS) of each joint with a
//    piece, holding a rigid mesh (POSITION, NORMAL, TEXCOORD_0 when the rig has
//    uvs) in the joint's local rest frame. A piece without triangles (its
//    joint owns vertices but no face) is not written.
//  * ellipsoids: a child node "<joint>.ellipsoid" of each joint with an
//    ellipsoid, TRS = (centre, rotation of the axes, radii), holding one shared
//    unit UV-sphere mesh "ellipsoid_unit_sphere"; so a reader gets the proxy's
//    parameters straight from the node. With both, each joint has both children:
//    select by the name suffix.
//  * skinned mesh (optional): node "<mesh name>.skin" at the scene root with
//    the skinned mesh (POSITION, NORMAL, TEXCOORD_0, JOINTS_n / WEIGHTS_n, as
//    many sets of 4 influences as the widest vertex needs) and one skin per
//    mesh listing every joint in joint-index order, inverse bind matrices from
//    SkinnedMesh::inverse_bind, skeleton = "Armature".
//  * animations: one per clip, named as the clip; per joint a LINEAR rotation
//    channel, a translation channel when the clip has one for the joint (or the
//    joint's translation moves), a scale channel when its scale moves; key f at
//    time f / fps; extras {"fps": fps, "frames": N}. With closing_key (default),
//    one more key at N / fps repeats frame 0, the convention of the rigs in
//    ../shared/data (a looping player interpolates frame N-1 -> 0).
//  Floats are 32-bit, as glTF requires.
#pragma once

#include <cstdint>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/rig/pieces.h"
#include "keyanim/rig/rig.h"

namespace keyanim {

struct GltfWriteOptions {
  bool skinned_mesh = false;  // the rig's skinned meshes with their skins
  bool pieces = true;         // per-joint rigid pieces (needs RigPieces)
  bool ellipsoids = true;     // per-joint ellipsoid proxies (needs RigPieces)
  bool animations = true;     // the rig's clips
  bool closing_key = true;    // repeat frame 0 after the last frame (see above)
  int sphere_rings = 12;      // UV-sphere resolution of the ellipsoid mesh (>= 2)
  int sphere_segments = 24;   // (>= 3)

  Status Validate() const;
};

struct GltfWriteSummary {
  int joints = 0;
  int pieces = 0;
  int ellipsoids = 0;
  int skinned_meshes = 0;
  int animations = 0;
  std::uintmax_t bytes = 0;  // size of the written file
};

// Writes `rig` (which must validate) to `path` atomically (temporary file +
// rename: on error nothing is left at `path`). `pieces` may be null when
// neither pieces nor ellipsoids are requested. Errors (one line): the rig's
// Validate() message; InvalidArgument for bad options or a missing `pieces`;
// IoError naming `path` when it cannot be written.
Result<GltfWriteSummary> WriteRigGltf(const std::string& path, const Rig& rig,
                                      const RigPieces* pieces,
                                      const GltfWriteOptions& options = {});

}  // namespace keyanim
