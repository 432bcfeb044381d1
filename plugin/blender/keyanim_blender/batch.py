"""Runs keyanim's scene commands through the batch host (`keyanim script`).

The add-on holds no keyanim code: each operator writes a short keyanim script
(one scene command per line, as in examples/export_clip.kas), runs
`keyanim script FILE` in a subprocess and reads what the commands returned
(stdout: one result per line) or wrote (the baked glb). Pure Python (no bpy).
"""

import os
import re
import shutil
import subprocess
import tempfile


class BatchError(Exception):
    """keyanim failed; the message is keyanim's own one-line error."""


def find_executable(configured=""):
    """The keyanim batch host: the add-on preference, else $KEYANIM_EXE,
    else `keyanim` on PATH."""
    for candidate in (configured, os.environ.get("KEYANIM_EXE", "")):
        if candidate:
            if os.path.isfile(candidate) and os.access(candidate, os.X_OK):
                return candidate
            raise BatchError(f"{candidate}: not an executable keyanim batch host")
    found = shutil.which("keyanim")
    if not found:
        raise BatchError("keyanim not found: set the add-on's 'keyanim executable' "
                         "preference or KEYANIM_EXE")
    return found


def quote(text):
    """A script argument (TokenizeCommandLine: "double quotes", \\ escapes)."""
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'


def run_script(exe, lines, timeout=1800):
    """Runs the commands `lines` as one keyanim script; returns stdout lines.
    Raises BatchError with keyanim's message (stderr's last line)."""
    with tempfile.TemporaryDirectory(prefix="keyanim_blender_") as tmp:
        script = os.path.join(tmp, "commands.kas")
        with open(script, "w") as f:
            f.write("// written by the keyanim Blender add-on\n" + "\n".join(lines) + "\n")
        try:
            proc = subprocess.run([exe, "script", script], capture_output=True, text=True,
                                  timeout=timeout, check=False)
        except (OSError, subprocess.TimeoutExpired) as e:
            raise BatchError(f"{exe}: {e}") from None
    if proc.returncode != 0:
        err = [l for l in proc.stderr.splitlines() if l.strip()]
        raise BatchError(err[-1] if err else f"keyanim script exited with {proc.returncode}")
    return [l for l in proc.stdout.splitlines() if l.strip()]


def chain_lines(rig, video, count=4, criterion="condition", keys=None, method="auto"):
    """Script lines up to and including the key selection."""
    lines = []
    if rig:
        lines.append(f"kaLoadRig {quote(rig)}")
    lines.append(f"kaSilhouettes -v {quote(video)} -m {method}")
    lines.append("kaAnalyze")
    if keys:
        lines.append("kaSelectKeys -k " + ",".join(str(k) for k in keys))
    else:
        lines.append(f"kaSelectKeys -c {int(count)} -cr {criterion}")
    return lines


_KEYS_LINE = re.compile(r"^\s*\d+(\s+\d+)*\s*$")


def select_keys(exe, video, count=4, criterion="condition"):
    """Key frames (0-based video frames) that kaSelectKeys returns."""
    out = run_script(exe, chain_lines(None, video, count, criterion))
    # kaSelectKeys is the script's last command: its result ("3 17 40 52") is
    # the last line of stdout.
    if not out or not _KEYS_LINE.match(out[-1]):
        raise BatchError("kaSelectKeys printed no key list (got: "
                         f"{out[-1] if out else 'nothing'})")
    return [int(k) for k in out[-1].split()]


def bake(exe, rig, video, keys, poses, out_glb, frame_map="", variant="affine",
         blend="quaternion"):
    """Runs the chain with the given keys and key poses (a gt.csv with its
    clip.json frame map, a key poses JSON, or a posed rig file) and exports
    the baked animation to `out_glb`. Returns the script's stdout lines."""
    lines = chain_lines(rig, video, keys=keys)
    pose = f"kaKeyPose -p {quote(poses)}"
    if frame_map:
        pose += f" -fm {quote(frame_map)}"
    lines += [pose, f"kaPredict -va {variant} -b {blend}", "kaBake",
              f"kaExport -t gltf -f {quote(out_glb)}"]
    return run_script(exe, lines)
