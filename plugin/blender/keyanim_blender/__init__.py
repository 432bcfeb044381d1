"""keyanim for Blender: select a clip's key frames and bake keyanim's predicted
animation onto the imported armature.

A thin add-on: every computation runs in keyanim's plugin through its batch
host (`keyanim script`, see batch.py); the add-on only moves data between
Blender and keyanim's files. Frames: Blender frame = "First frame" + video
frame (video frames are 0-based, as keyanim prints them). The armature must be
the rig's .glb imported with Blender's glTF importer (bone names = joint
names); keyanim's +Y-up joint transforms are turned into pose-bone transforms
relative to rest in armature.py.
"""

bl_info = {
    "name": "keyanim",
    "author": "keyanim",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > keyanim",
    "description": "Key frames from a video and the predicted animation of your rig (keyanim)",
    "category": "Animation",
}

import json
import os
import tempfile

import bpy

from . import armature as ka_armature
from . import batch
from . import gltf_io

MARKER_PREFIX = "key "
ACTION_NAME = "keyanim_predicted"


class KeyanimSettings(bpy.types.PropertyGroup):
    executable: bpy.props.StringProperty(
        name="keyanim executable", subtype="FILE_PATH",
        description="The keyanim batch host (empty: $KEYANIM_EXE, else keyanim on PATH)")
    video: bpy.props.StringProperty(name="Video", subtype="FILE_PATH",
                                    description="The clip (video file or frames folder)")
    rig: bpy.props.StringProperty(
        name="Rig", subtype="FILE_PATH",
        description="The rig file the armature was imported from (.glb / .gltf)")
    key_count: bpy.props.IntProperty(name="Keys", default=4, min=2, max=12)
    criterion: bpy.props.EnumProperty(
        name="Criterion", default="condition",
        items=[(c, c, f"kaSelectKeys -criterion {c}")
               for c in ("condition", "spline", "cluster", "optimal")])
    keys: bpy.props.StringProperty(
        name="Key frames", description="Video frames (0-based) of the keys, space-separated")
    poses: bpy.props.StringProperty(
        name="Key poses", subtype="FILE_PATH",
        description="Key poses file (gt.csv, key poses .json or a posed rig); "
        "empty: the armature's own pose at each key frame")
    frame_map: bpy.props.StringProperty(
        name="Frame map", subtype="FILE_PATH",
        description="clip.json mapping video frames to rows of a ground-truth CSV")
    first_frame: bpy.props.IntProperty(name="First frame", default=0,
                                       description="Blender frame of video frame 0")


def _settings(context):
    return context.scene.keyanim


def _path(p):
    return bpy.path.abspath(p) if p else ""


def _keys(settings):
    try:
        return [int(k) for k in settings.keys.replace(",", " ").split()]
    except ValueError:
        raise batch.BatchError(f"key frames '{settings.keys}' are not integers") from None


def set_key_markers(scene, keys, first_frame):
    for m in [m for m in scene.timeline_markers if m.name.startswith(MARKER_PREFIX)]:
        scene.timeline_markers.remove(m)
    for k in keys:
        scene.timeline_markers.new(f"{MARKER_PREFIX}{k}", frame=first_frame + k)


class KEYANIM_OT_select_keys(bpy.types.Operator):
    """Choose the clip's key frames (kaSilhouettes, kaAnalyze, kaSelectKeys)"""
    bl_idname = "keyanim.select_keys"
    bl_label = "Select keys on a clip"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        s = _settings(context)
        try:
            exe = batch.find_executable(_path(s.executable))
            keys = batch.select_keys(exe, _path(s.video), s.key_count, s.criterion)
        except batch.BatchError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        s.keys = " ".join(str(k) for k in keys)
        set_key_markers(context.scene, keys, s.first_frame)
        self.report({"INFO"}, f"keyanim keys: {s.keys}")
        return {"FINISHED"}


def _armature_key_poses(context, arm, settings, keys, path):
    """Writes the armature's pose at each key frame as a key poses JSON
    (docs/formats.md) in keyanim's frame: joint-local rotations (x, y, z, w)
    and translations."""
    skeleton = gltf_io.read_skeleton(_path(settings.rig))
    frames = ka_armature.JointFrames(skeleton, arm)
    names = [skeleton.names[j] for j in skeleton.joints]
    out = {"format": "keyanim.key_poses", "version": 1, "joints": names, "keys": []}
    current = context.scene.frame_current
    for k in keys:
        context.scene.frame_set(settings.first_frame + k)
        local = ka_armature.joint_locals(arm, frames)
        rot, trans = [], []
        for n in names:
            t, q, _ = local[n].decompose()
            rot.append([q.x, q.y, q.z, q.w])
            trans.append(list(t))
        out["keys"].append({"frame": k, "rotations": rot, "translations": trans})
    context.scene.frame_set(current)
    with open(path, "w") as f:
        json.dump(out, f)


class KEYANIM_OT_bake(bpy.types.Operator):
    """Predict every frame from the key poses (kaKeyPose, kaPredict, kaBake) and key the
    armature's pose bones with it"""
    bl_idname = "keyanim.bake_prediction"
    bl_label = "Bake predicted animation"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "ARMATURE"

    def execute(self, context):
        s, arm = _settings(context), context.object
        try:
            keys = _keys(s)
            if not keys:
                raise batch.BatchError("no key frames: run 'Select keys on a clip' first")
            exe = batch.find_executable(_path(s.executable))
            with tempfile.TemporaryDirectory(prefix="keyanim_bake_") as tmp:
                poses, frame_map = _path(s.poses), _path(s.frame_map)
                if not poses:
                    poses, frame_map = os.path.join(tmp, "key_poses.json"), ""
                    _armature_key_poses(context, arm, s, keys, poses)
                baked = os.path.join(tmp, "baked.glb")
                batch.bake(exe, _path(s.rig), _path(s.video), keys, poses, baked, frame_map)
                skeleton, frames, fps = gltf_io.read_animation(baked)
            joint_frames = ka_armature.JointFrames(skeleton, arm)
        except (batch.BatchError, gltf_io.GltfError, ValueError, OSError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        ka_armature.key_action(arm, joint_frames, frames, skeleton, ACTION_NAME, s.first_frame)
        context.scene.render.fps = max(1, round(fps))  # one keyframe per video frame
        context.scene.frame_start = s.first_frame
        context.scene.frame_end = s.first_frame + len(frames) - 1
        set_key_markers(context.scene, keys, s.first_frame)
        self.report({"INFO"}, f"keyanim: baked {len(frames)} frames onto {len(joint_frames.bones)}"
                    f" bones of '{arm.name}' (action {ACTION_NAME})")
        return {"FINISHED"}


class KEYANIM_PT_panel(bpy.types.Panel):
    bl_label = "keyanim"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "keyanim"

    def draw(self, context):
        s, col = _settings(context), self.layout.column()
        for prop in ("executable", "video", "rig", "key_count", "criterion"):
            col.prop(s, prop)
        col.operator(KEYANIM_OT_select_keys.bl_idname)
        for prop in ("keys", "poses", "frame_map", "first_frame"):
            col.prop(s, prop)
        col.operator(KEYANIM_OT_bake.bl_idname)


_CLASSES = (KeyanimSettings, KEYANIM_OT_select_keys, KEYANIM_OT_bake, KEYANIM_PT_panel)


def _numpy_for_gltf_import():
    # Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 (Debian 12) removed.
    try:
        import numpy
    except ImportError:
        return
    if "bool" not in numpy.__dict__:
        numpy.bool = bool


def register():
    _numpy_for_gltf_import()
    for cls in _CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.keyanim = bpy.props.PointerProperty(type=KeyanimSettings)


def unregister():
    del bpy.types.Scene.keyanim
    for cls in reversed(_CLASSES):
        bpy.utils.unregister_class(cls)
