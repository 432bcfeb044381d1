"""Headless test of the keyanim Blender add-on (plugin/blender/keyanim_blender).

  blender --background --factory-startup --python-exit-code 1 \
      --python tests/blender/test_addon.py -- --keyanim KEYANIM --source SRC --work DIR

Imports assets/rigs/horse_breed/horse_breed.glb with Blender's glTF importer, registers the
add-on and runs its two operators on assets/clips/horse_breed_gallop_plate through the keyanim
batch host:
1. "Select keys on a clip": the scene's keys and timeline markers must be the keys the batch
   host prints for the same commands (the test runs its own `keyanim script`).
2. "Bake predicted animation" with the ground truth as key poses (gallop.gt.csv, rows chosen
   by clip.json): at every key frame the prediction is the key pose, so each bone must hold
   (a) the ground-truth joint-local rotation of CSV row anim_frame, read back through the
   add-on's frame change, and (b) independently of the add-on's math, the very pose-bone
   rotation Blender's own glTF importer gives the rig's gallop at that animation frame.
3. The bake again with the key poses read from the armature itself (the animator's flow):
   the same animation at every frame.
4. A bad executable: the operator fails with keyanim's message, the scene unchanged.
Tolerance: 0.01 degree (float32 storage in the glb and in Blender: measured ~4e-5).
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

import numpy

if "bool" not in numpy.__dict__:  # Blender 3.4's glTF importer uses numpy.bool (numpy >= 1.24)
    numpy.bool = bool

import bpy  # noqa: E402

TOLERANCE_DEG = 0.01
ADDON_FAILURES = []


def args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("--keyanim", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    return p.parse_args(argv)


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        ADDON_FAILURES.append(message)


def angle_deg(a, b):
    """Angle between two rotations given as (w, x, y, z) quaternions, in double precision."""
    a, b = [float(v) for v in a], [float(v) for v in b]
    na, nb = math.sqrt(sum(v * v for v in a)), math.sqrt(sum(v * v for v in b))
    d = min(1.0, abs(sum(x * y for x, y in zip(a, b))) / (na * nb))
    return math.degrees(2.0 * math.atan2(math.sqrt(max(0.0, 1.0 - d * d)), d))


def printed_keys(exe, video, work):
    """The keys the batch host prints for kaSilhouettes + kaAnalyze + kaSelectKeys -c 4."""
    script = os.path.join(work, "keys.kas")
    with open(script, "w") as f:
        f.write(f'kaSilhouettes -v "{video}"\nkaAnalyze\nkaSelectKeys -c 4 -cr condition\n')
    out = subprocess.run([exe, "script", script], capture_output=True, text=True, check=True)
    return [int(k) for k in out.stdout.split("\n")[-2].split()]


def ground_truth(path):
    """(frame, joint) -> (w, x, y, z) joint-local rotation."""
    with open(path) as f:
        return {(int(r["frame"]), r["joint"]): (float(r["qw"]), float(r["qx"]), float(r["qy"]),
                                                float(r["qz"])) for r in csv.DictReader(f)}


def basis_rotations(arm):
    return {pb.name: tuple(pb.matrix_basis.to_quaternion()) for pb in arm.pose.bones}


def main():
    a = args()
    src, work = os.path.abspath(a.source), os.path.abspath(a.work)
    rig = os.path.join(src, "assets/rigs/horse_breed/horse_breed.glb")
    clip_dir = os.path.join(src, "assets/clips/horse_breed_gallop_plate")
    video, frame_map = os.path.join(clip_dir, "clip.mp4"), os.path.join(clip_dir, "clip.json")
    truth_csv = os.path.join(src, "assets/rigs/horse_breed/gallop.gt.csv")
    with open(frame_map) as f:
        anim_frame = [r["anim_frame"] for r in json.load(f)["records"]]
    scene = bpy.context.scene
    scene.render.fps = 30  # the rig's 30 fps: the importer then keys animation frame a at a

    bpy.ops.import_scene.gltf(filepath=rig)
    arm = next(o for o in scene.objects if o.type == "ARMATURE")
    gallop = bpy.data.actions["gallop_Armature"]
    first_key = min(p.co[0] for fc in gallop.fcurves for p in fc.keyframe_points)

    sys.path.insert(0, os.path.join(src, "plugin/blender"))
    import keyanim_blender
    from keyanim_blender import armature as ka_armature, gltf_io
    keyanim_blender.register()

    s = scene.keyanim
    s.executable, s.video, s.rig = a.keyanim, video, rig
    s.key_count, s.criterion, s.first_frame = 4, "condition", 1  # Blender's usual frame 1 = video 0

    # 1. keys and markers.
    check(bpy.ops.keyanim.select_keys() == {"FINISHED"}, "select_keys finished")
    keys = [int(k) for k in s.keys.split()]
    expected = printed_keys(a.keyanim, video, work)
    check(keys == expected, f"scene keys {keys} == batch host's {expected}")
    markers = sorted((m.frame, m.name) for m in scene.timeline_markers)
    check(markers == [(1 + k, f"key {k}") for k in expected], f"markers {markers}")

    # Blender's own reading of the gallop at each key's animation frame (reference b).
    reference = {}
    for k in keys:
        scene.frame_set(int(round(first_key + anim_frame[k])))
        reference[k] = basis_rotations(arm)

    # 2. bake with the ground-truth key poses.
    s.poses, s.frame_map = truth_csv, frame_map
    bpy.context.view_layer.objects.active = arm
    check(bpy.ops.keyanim.bake_prediction() == {"FINISHED"}, "bake_prediction finished")
    action = arm.animation_data.action
    check(action is not None and action.name == "keyanim_predicted", "armature plays the bake")
    frames = len(anim_frame)
    check((scene.frame_start, scene.frame_end) == (1, frames), f"scene frames 1..{frames}")
    truth = ground_truth(truth_csv)
    joint_frames = ka_armature.JointFrames(gltf_io.read_skeleton(rig), arm)
    worst_truth = worst_ref = 0.0
    for k in keys:
        scene.frame_set(1 + k)
        local = ka_armature.joint_locals(arm, joint_frames)
        basis = basis_rotations(arm)
        for name in joint_frames.bones:
            worst_truth = max(worst_truth, angle_deg(local[name].to_quaternion(),
                                                     truth[(anim_frame[k], name)]))
            worst_ref = max(worst_ref, angle_deg(basis[name], reference[k][name]))
    n = len(joint_frames.bones)
    check(worst_truth < TOLERANCE_DEG, f"{n} bones x {len(keys)} keys: joint-local rotation vs "
          f"gallop.gt.csv max {worst_truth:.2e} deg < {TOLERANCE_DEG}")
    check(worst_ref < TOLERANCE_DEG, f"pose-bone rotation vs Blender's import of the gallop: "
          f"max {worst_ref:.2e} deg < {TOLERANCE_DEG}")
    baked = {}
    for f in range(frames):
        scene.frame_set(1 + f)
        baked[f] = basis_rotations(arm)
    moved = max(angle_deg(baked[f][b], baked[0][b]) for f in baked for b in baked[f])
    check(moved > 10.0, f"the bake moves (largest rotation from frame 0: {moved:.1f} deg)")

    # 3. the key poses from the armature (its baked pose at the keys = the ground truth).
    s.poses, s.frame_map = "", ""
    check(bpy.ops.keyanim.bake_prediction() == {"FINISHED"}, "bake from the armature's poses")
    worst = 0.0
    for f in range(frames):
        scene.frame_set(1 + f)
        now = basis_rotations(arm)
        worst = max(worst, max(angle_deg(now[b], baked[f][b]) for b in now))
    check(worst < TOLERANCE_DEG, f"armature key poses reproduce the bake: max {worst:.2e} deg")

    # 4. errors come back as the operator's report, the scene untouched.
    s.executable = os.path.join(work, "no_such_keyanim")
    try:
        bpy.ops.keyanim.select_keys()
        check(False, "select_keys with a missing executable raised no error")
    except RuntimeError as e:
        check("no_such_keyanim: not an executable" in str(e), f"error reported: {e}")
    check([int(k) for k in s.keys.split()] == keys, "keys unchanged after the error")

    keyanim_blender.unregister()
    if ADDON_FAILURES:
        print(f"blender add-on test: {len(ADDON_FAILURES)} FAILED")
        sys.exit(1)
    print("blender add-on test: PASS")


main()
