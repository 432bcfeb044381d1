"""Just enough glTF 2.0 reading for the add-on: the node tree (names, parents,
rest TRS) and one animation's per-frame joint-local TRS.

Pure Python (no bpy), so it also runs outside Blender. keyanim writes its
baked animation as LINEAR channels with one key per video frame at f / fps
(docs/formats.md, "keyanim predict ... --out OUT"); a key's frame is
round(time * fps). Frame of every value: the glTF file's (+Y up, +Z forward),
which is keyanim's model space. Quaternions are (x, y, z, w) as glTF stores
them.
"""

import json
import os
import struct

_GLB_MAGIC = 0x46546C67
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942
_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


class GltfError(Exception):
    """A file keyanim's add-on cannot read; the message names the file."""


def _load(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise GltfError(f"{path}: cannot read: {e.strerror}") from None
    if path.lower().endswith(".gltf"):
        doc = json.loads(data)
        buffers = []
        for b in doc.get("buffers", []):
            uri = b.get("uri", "")
            if uri.startswith("data:"):
                raise GltfError(f"{path}: data-URI buffers are not supported")
            with open(os.path.join(os.path.dirname(path), uri), "rb") as f:
                buffers.append(f.read())
        return doc, buffers
    if len(data) < 12 or struct.unpack_from("<I", data, 0)[0] != _GLB_MAGIC:
        raise GltfError(f"{path}: not a binary glTF (.glb) file")
    length = struct.unpack_from("<I", data, 8)[0]
    offset, doc, binary = 12, None, b""
    while offset + 8 <= min(length, len(data)):
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        offset += 8 + size
        if kind == _CHUNK_JSON:
            doc = json.loads(chunk)
        elif kind == _CHUNK_BIN:
            binary = chunk
    if doc is None:
        raise GltfError(f"{path}: no JSON chunk")
    return doc, [binary]


def _accessor(doc, buffers, index, path):
    acc = doc["accessors"][index]
    if acc["componentType"] != 5126:  # FLOAT: what animation samplers hold
        raise GltfError(f"{path}: accessor {index} is not float")
    view = doc["bufferViews"][acc["bufferView"]]
    width = _COMPONENTS[acc["type"]]
    stride = view.get("byteStride", 4 * width)
    base = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    buf = buffers[view["buffer"]]
    return [list(struct.unpack_from(f"<{width}f", buf, base + i * stride))
            for i in range(acc["count"])]


class Skeleton:
    """Nodes of a glTF file: name, parent index (-1), rest TRS (local)."""

    def __init__(self, doc):
        nodes = doc.get("nodes", [])
        self.names = [n.get("name", f"node{i}") for i, n in enumerate(nodes)]
        self.parent = [-1] * len(nodes)
        for i, n in enumerate(nodes):
            for c in n.get("children", []):
                self.parent[c] = i
        self.rest = []
        for n in nodes:
            if "matrix" in n:
                raise GltfError("node with a matrix transform: keyanim writes TRS only")
            self.rest.append((list(n.get("translation", [0.0, 0.0, 0.0])),
                              list(n.get("rotation", [0.0, 0.0, 0.0, 1.0])),
                              list(n.get("scale", [1.0, 1.0, 1.0]))))
        joints = set()
        for skin in doc.get("skins", []):
            joints.update(skin.get("joints", []))
        self.joints = sorted(joints)
        self.index = {name: i for i, name in enumerate(self.names)}

    def joint_parent(self, i):
        """Nearest ancestor that is a joint, or -1."""
        p = self.parent[i]
        while p >= 0 and p not in self.joints:
            p = self.parent[p]
        return p


def read_skeleton(path):
    doc, _ = _load(path)
    return Skeleton(doc)


def read_animation(path, name=None):
    """Returns (skeleton, frames): frames[f][node] = (t, q_xyzw, s), local,
    every node filled (rest where the animation has no channel)."""
    doc, buffers = _load(path)
    skel = Skeleton(doc)
    anims = doc.get("animations", [])
    if not anims:
        raise GltfError(f"{path}: no animation")
    anim = anims[0]
    if name is not None:
        found = [a for a in anims if a.get("name") == name]
        if not found:
            raise GltfError(f"{path}: no animation named '{name}'")
        anim = found[0]
    fps = anim.get("extras", {}).get("fps")
    channels = []
    for ch in anim["channels"]:
        sampler = anim["samplers"][ch["sampler"]]
        times = [t[0] for t in _accessor(doc, buffers, sampler["input"], path)]
        values = _accessor(doc, buffers, sampler["output"], path)
        channels.append((ch["target"]["node"], ch["target"]["path"], times, values))
        if fps is None and len(times) > 1:
            fps = 1.0 / (times[1] - times[0])
    fps = fps or 30.0
    if not skel.joints:  # no skin (a proxies-only export): the animated nodes are the joints
        skel.joints = sorted({node for node, _, _, _ in channels})
    count = 1 + max(round(t * fps) for _, _, times, _ in channels for t in times)
    frames = [[(list(t), list(q), list(s)) for t, q, s in skel.rest] for _ in range(count)]
    slot = {"translation": 0, "rotation": 1, "scale": 2}
    for node, kind, times, values in channels:
        if kind not in slot:
            continue
        for t, v in zip(times, values):
            frame = list(frames[round(t * fps)][node])
            frame[slot[kind]] = v
            frames[round(t * fps)][node] = tuple(frame)
    return skel, frames, fps
