"""keyanim joint-local transforms <-> Blender pose bones.

keyanim (and glTF) work in a +Y-up, +Z-forward model space with joint-local
transforms relative to the parent joint. Blender's glTF importer turns that
into a Z-up armature, (x, y, z)_blender = (x, -z, y)_gltf, and gives each bone
a rest orientation of its own choosing (its "bone heuristic"). A pose bone
holds the transform relative to that rest, in the bone's rest frame
(matrix_basis). With A the axis change, W_i the joint's rest transform in the
skeleton's model space and B_i the bone's rest matrix in armature space, the
bone's frame differs from the joint's by C_i = (A W_i)^-1 B_i, and a joint
whose local transform moves from rest T_i to T'_i has

    matrix_basis = C_i^-1 (T_i^-1 T'_i) C_i

whatever the parents do (the parents' C cancel). This holds for any bone
heuristic, so the add-on reads C_i from the armature itself.
"""

from mathutils import Matrix, Quaternion, Vector

# glTF / keyanim model space -> Blender armature space.
AXIS = Matrix(((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, -1.0, 0.0),
               (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)))


def trs_matrix(t, q_xyzw, s=(1.0, 1.0, 1.0)):
    x, y, z, w = q_xyzw
    return Matrix.LocRotScale(Vector(t), Quaternion((w, x, y, z)), Vector(s))


class JointFrames:
    """Per-bone constants linking a skeleton (gltf_io.Skeleton) to an
    armature: rest local T_i and the frame change C_i. Joints are matched to
    bones by name; a joint without a bone is an error."""

    def __init__(self, skeleton, armature):
        self.bones = {}
        missing = []
        for j in skeleton.joints:
            name = skeleton.names[j]
            bone = armature.data.bones.get(name)
            if bone is None:
                missing.append(name)
                continue
            self.bones[name] = (j, trs_matrix(*skeleton.rest[j]), bone)
        if missing:
            raise ValueError(f"armature '{armature.name}' has no bone for joints "
                             f"{', '.join(missing[:5])}{' ...' if len(missing) > 5 else ''}"
                             " (import the rig's .glb into Blender, keeping bone names)")
        self.world_rest = {}
        for name, (j, _, bone) in self.bones.items():
            w = Matrix.Identity(4)
            i = j
            while i >= 0:  # up to the top joint: the importer drops non-joint ancestors' TRS
                w = trs_matrix(*skeleton.rest[i]) @ w
                i = skeleton.joint_parent(i)
            self.world_rest[name] = w
        self.change = {name: (AXIS @ self.world_rest[name]).inverted() @ bone.matrix_local
                       for name, (_, _, bone) in self.bones.items()}

    def basis_from_local(self, name, local):
        """matrix_basis of bone `name` for joint-local transform `local`."""
        _, rest, _ = self.bones[name]
        c = self.change[name]
        return c.inverted() @ rest.inverted() @ local @ c

    def local_from_basis(self, name, basis):
        _, rest, _ = self.bones[name]
        c = self.change[name]
        return rest @ c @ basis @ c.inverted()


def key_action(armature, joint_frames, frames, skeleton, action_name, first_frame=0):
    """Replaces the armature's action with one keyframe per frame and bone:
    frames[f][node] = (t, q_xyzw, s) joint-local (gltf_io.read_animation).
    Blender frame = first_frame + f. Quaternion signs are kept continuous."""
    if armature.animation_data is None:
        armature.animation_data_create()
    old = bpy_data().actions.get(action_name)
    if old is not None:
        bpy_data().actions.remove(old)
    action = bpy_data().actions.new(action_name)
    armature.animation_data.action = action
    for name, (j, _, _) in joint_frames.bones.items():
        pb = armature.pose.bones[name]
        pb.rotation_mode = "QUATERNION"
        locs, quats, prev = [], [], None
        for f, frame in enumerate(frames):
            m = joint_frames.basis_from_local(name, trs_matrix(*frame[j]))
            loc, rot, _ = m.decompose()
            if prev is not None and rot.dot(prev) < 0:
                rot.negate()
            prev = rot
            locs.append((first_frame + f, loc))
            quats.append((first_frame + f, rot))
        path = f'pose.bones["{name}"]'
        _add_curves(action, path + ".rotation_quaternion", name, quats, 4)
        _add_curves(action, path + ".location", name, locs, 3)
    return action


def _add_curves(action, data_path, group, keys, width):
    for k in range(width):
        fc = action.fcurves.new(data_path, index=k, action_group=group)
        fc.keyframe_points.add(len(keys))
        flat = []
        for frame, value in keys:
            flat += [float(frame), float(value[k])]
        fc.keyframe_points.foreach_set("co", flat)
        for p in fc.keyframe_points:
            p.interpolation = "LINEAR"
        fc.update()


def joint_locals(armature, joint_frames):
    """The armature's current pose as joint-local transforms, by joint name."""
    return {name: joint_frames.local_from_basis(name, armature.pose.bones[name].matrix_basis)
            for name in joint_frames.bones}


def bpy_data():
    import bpy  # late: this module's math is also used by tests outside operators
    return bpy.data
