#!/usr/bin/env python3
"""An independent reader of binary glTF 2.0 (.glb) for the export tests, standard library only.

Usage: read_glb.py FILE.glb TRACKS.json OUT.json [FRAME ...]

Parses the GLB container (header, JSON and BIN chunks), decodes accessors (dense, sparse,
and those without a bufferView, which are zeros), and checks the animation against the
tracks file: target names (mesh.extras.targetNames) are the tracks' parameters (or
in-betweens "parameter@knot" up to knot 1), the sampler's times are frame / fps, its
weights every frame's tensions (an in-between's: the tension's ramp across its span).
TRACKS.json may instead be an ARKit weights file (export --format arkit-json): the target
names are then its names and the weights its frames' weights. Writes OUT.json with
the vertex positions (mm) of the morph blend rest + sum(w * target) at each FRAME, for the
caller to compare with the face model. Exits 1 with a message on the first failed check.
"""
import json
import struct
import sys

COMPONENTS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def fail(message):
    print("read_glb: " + message, file=sys.stderr)
    sys.exit(1)


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != 0x46546C67 or version != 2:
        fail("not a glTF 2.0 binary file")
    if length != len(data):
        fail("header length %d, file %d bytes" % (length, len(data)))
    offset, chunks = 12, []
    while offset < length:
        size, kind = struct.unpack_from("<II", data, offset)
        if size % 4:
            fail("chunk of %d bytes is not 4-byte aligned" % size)
        chunks.append((kind, data[offset + 8 : offset + 8 + size]))
        offset += 8 + size
    if chunks[0][0] != 0x4E4F534A or chunks[1][0] != 0x004E4942:
        fail("chunks are not JSON then BIN")
    return json.loads(chunks[0][1].decode("utf-8")), chunks[1][1]


def accessor_values(doc, binary, index):
    """The accessor's elements as a list of tuples."""
    a = doc["accessors"][index]
    fmt, width, count = COMPONENTS[a["componentType"]], WIDTH[a["type"]], a["count"]

    def view_values(view_index, byte_offset, fmt, width, count):
        view = doc["bufferViews"][view_index]
        start = view.get("byteOffset", 0) + byte_offset
        size = struct.calcsize("<" + fmt)
        stride = view.get("byteStride", size * width)
        return [struct.unpack_from("<" + fmt * width, binary, start + i * stride) for i in range(count)]

    if "bufferView" in a:
        values = view_values(a["bufferView"], a.get("byteOffset", 0), fmt, width, count)
    else:
        values = [(0,) * width] * count
    if "sparse" in a:
        s = a["sparse"]
        idx = view_values(s["indices"]["bufferView"], s["indices"].get("byteOffset", 0),
                          COMPONENTS[s["indices"]["componentType"]], 1, s["count"])
        val = view_values(s["values"]["bufferView"], s["values"].get("byteOffset", 0), fmt, width,
                          s["count"])
        values = list(values)
        for (i,), v in zip(idx, val):
            values[i] = v
    return values


def tension_weights(tracks, names):
    """Each target's weight from the tensions: the ramp of its parameter over its span."""
    spans, knot = [], {}
    for name in names:
        param, _, to = name.partition("@")
        to = float(to) if to else 1.0
        spans.append((param, knot.get(param, 0.0), to))
        knot[param] = to
    if sorted(knot) != sorted(tracks["tracks"]) or any(to != 1.0 for to in knot.values()):
        fail("target names %s do not cover the tracks %s up to tension 1" % (names, sorted(tracks["tracks"])))

    def weight(f, k):
        param, lo, hi = spans[k]
        return min(1.0, max(0.0, (tracks["tracks"][param][f] - lo) / (hi - lo)))
    return weight


def arkit_weights(weights, names):
    """Each target's weight from an ARKit weights file."""
    if names != weights["names"]:
        fail("target names %s are not the ARKit names %s" % (names, weights["names"]))
    return lambda f, k: weights["frames"][f]["weights"][k]


def main():
    if len(sys.argv) < 4:
        fail("usage: read_glb.py FILE.glb TRACKS.json OUT.json [FRAME ...]")
    doc, binary = read_glb(sys.argv[1])
    tracks = json.load(open(sys.argv[2]))
    frames = [int(f) for f in sys.argv[4:]]
    fps, count = tracks["fps"], tracks["frame_count"]
    mesh = doc["meshes"][doc["nodes"][0]["mesh"]]
    names = mesh["extras"]["targetNames"]
    expected = arkit_weights(tracks, names) if tracks.get("format") == "phonoscope-arkit" else \
        tension_weights(tracks, names)
    primitive = mesh["primitives"][0]
    if any(p["attributes"] != primitive["attributes"] or p["targets"] != primitive["targets"]
           for p in mesh["primitives"]):
        fail("primitives do not share the vertices")
    if len(primitive["targets"]) != len(names):
        fail("%d morph targets for %d names" % (len(primitive["targets"]), len(names)))

    animation = doc["animations"][0]
    channel = animation["channels"][0]
    if channel["target"]["path"] != "weights":
        fail("the animation does not drive the weights")
    sampler = animation["samplers"][channel["sampler"]]
    if sampler.get("interpolation", "LINEAR") != "LINEAR":
        fail("interpolation is not LINEAR")
    times = [t for (t,) in accessor_values(doc, binary, sampler["input"])]
    weights = [w for (w,) in accessor_values(doc, binary, sampler["output"])]
    if len(times) != count or len(weights) != count * len(names):
        fail("%d keys and %d weights for %d frames" % (len(times), len(weights), count))
    for f, t in enumerate(times):
        if abs(t - f / fps) > 1e-6:
            fail("key %d at %.9f s, frame time %.9f s" % (f, t, f / fps))
    worst = 0.0
    for f in range(count):
        for k in range(len(names)):
            worst = max(worst, abs(weights[f * len(names) + k] - expected(f, k)))
    if worst > 2e-5:
        fail("weights differ from the tracks by up to %g" % worst)

    rest = accessor_values(doc, binary, primitive["attributes"]["POSITION"])
    deltas = [accessor_values(doc, binary, t["POSITION"]) for t in primitive["targets"]]
    blends = {}
    for f in frames:
        w = weights[f * len(names) : (f + 1) * len(names)]
        blends[str(f)] = [[1000.0 * (p[c] + sum(wk * d[v][c] for wk, d in zip(w, deltas) if wk))
                           for c in range(3)] for v, p in enumerate(rest)]
    materials = [doc["materials"][p["material"]]["name"] for p in mesh["primitives"]]
    json.dump({"vertices": len(rest), "targets": names, "materials": materials,
               "extras": doc["asset"].get("extras", {}),
               "triangles": sum(doc["accessors"][p["indices"]]["count"] for p in mesh["primitives"]) // 3,
               "max_weight_error": worst, "blend_mm": blends}, open(sys.argv[3], "w"))


if __name__ == "__main__":
    main()
