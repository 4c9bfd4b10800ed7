#!/usr/bin/env python3
"""Re-imports mouth cues exported as Rhubarb Lip Sync TSV, JSON or XML, or Moho switch
data, checks the format, and writes the mouth shape of every frame as JSON for the test.

Usage: read_rhubarb.py FILE FORMAT FPS FRAMES OUT.json [preston-blair]   (FORMAT:
       rhubarb-tsv, rhubarb-json, rhubarb-xml or moho; FPS and FRAMES: the frame grid to
       sample on; preston-blair: Moho shapes named so, read as the shapes Rhubarb gives them)

Format checks (exit 1 with a message on the first failure): shapes are A-H or X; TSV lines are
`seconds<TAB>shape` with increasing times from 0 and a closing X at the end, as Rhubarb
writes; JSON and XML (read with xml.etree) have metadata soundFile and duration, and cues
that start at 0, follow one another without gaps or overlaps, and end at the duration;
Moho starts with `MohoSwitch1`, then `FRAME SHAPE` lines with increasing frames from 1
and a closing rest; no cue repeats the shape before it. A frame takes the shape of the
cue sounding at its start.
"""
import json
import sys
import xml.etree.ElementTree as ElementTree

SHAPES = set("ABCDEFGHX")
PRESTON_BLAIR = {"MBP": "A", "etc": "B", "E": "C", "AI": "D", "O": "E", "U": "F", "FV": "G", "L": "H", "rest": "X"}


def fail(message):
    print("read_rhubarb: " + message, file=sys.stderr)
    sys.exit(1)


def check_changes(cues):
    for (t0, s0), (t1, s1) in zip(cues, cues[1:]):
        if not t1 > t0:
            fail("cue times not increasing: %s then %s" % (t0, t1))
        if s0 == s1:
            fail("cue at %s repeats shape %s" % (t1, s1))
    for t, s in cues:
        if s not in SHAPES:
            fail("unknown shape %r" % s)


def read_tsv(path):
    cues = []
    for n, line in enumerate(open(path).read().splitlines(), 1):
        parts = line.split("\t")
        if len(parts) != 2:
            fail("line %d is not start<TAB>shape: %r" % (n, line))
        cues.append((float(parts[0]), parts[1]))
    if cues[0][0] != 0 or cues[-1][1] != "X" or len(cues) < 2:
        fail("TSV must start at 0 and close with X")
    return cues[:-1]  # the closing line marks the end


def read_xml(path):
    root = ElementTree.parse(path).getroot()
    if root.tag != "rhubarbResult":
        fail("root element is %s, not rhubarbResult" % root.tag)
    meta = {"soundFile": root.findtext("metadata/soundFile") or "",
            "duration": float(root.findtext("metadata/duration"))}
    cues = [{"start": float(c.get("start")), "end": float(c.get("end")), "value": c.text}
            for c in root.findall("mouthCues/mouthCue")]
    return check_cue_list(meta, cues)


def read_json(path):
    doc = json.load(open(path))
    return check_cue_list(doc["metadata"], doc["mouthCues"])


def check_cue_list(meta, cues):
    if not isinstance(meta["soundFile"], str) or not meta["duration"] > 0:
        fail("metadata needs soundFile and a positive duration")
    if cues[0]["start"] != 0 or abs(cues[-1]["end"] - meta["duration"]) > 1e-9:
        fail("cues must run from 0 to the duration")
    for a, b in zip(cues, cues[1:]):
        if abs(a["end"] - b["start"]) > 1e-9:
            fail("gap or overlap between cues at %s" % a["end"])
    for c in cues:
        if not c["end"] > c["start"]:
            fail("empty cue at %s" % c["start"])
    return [(c["start"], c["value"]) for c in cues]


def read_moho(path, fps, names):
    lines = open(path).read().splitlines()
    if lines[0] != "MohoSwitch1":
        fail("first line is not MohoSwitch1")
    cues = []
    for n, line in enumerate(lines[1:], 2):
        parts = line.split(" ")
        if len(parts) != 2 or not parts[0].isdigit():
            fail("line %d is not FRAME SHAPE: %r" % (n, line))
        if names and parts[1] not in names:
            fail("line %d: %r is not a Preston Blair name" % (n, parts[1]))
        cues.append((int(parts[0]), names[parts[1]] if names else parts[1]))
    if cues[0][0] != 1 or cues[-1][1] != "X" or len(cues) < 2:
        fail("switches must start at frame 1 and close with rest")
    return [((frame - 1) / fps, s) for frame, s in cues[:-1]]


def main():
    path, fmt, fps, frames, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
    readers = {"rhubarb-tsv": read_tsv, "rhubarb-json": read_json, "rhubarb-xml": read_xml}
    names = PRESTON_BLAIR if sys.argv[6:] == ["preston-blair"] else None
    cues = readers[fmt](path) if fmt != "moho" else read_moho(path, fps, names)
    check_changes(cues)
    shapes, k = [], 0
    for f in range(frames):
        t = f / fps
        while k + 1 < len(cues) and cues[k + 1][0] <= t + 1e-6:
            k += 1
        shapes.append(cues[k][1])
    result = {"shapes": "".join(shapes), "cues": len(cues)}
    if fmt == "rhubarb-json":
        result["metadata"] = json.load(open(path))["metadata"]
    if fmt == "rhubarb-xml":
        result["metadata"] = {"soundFile": ElementTree.parse(path).getroot().findtext("metadata/soundFile")}
    json.dump(result, open(out, "w"))


if __name__ == "__main__":
    main()
