#!/usr/bin/env python3
"""Checks blendshape weights exported as ARKit Live Link Face CSV and JSON and as Oculus
visemes CSV, with Python's csv and json modules, and writes what the test compares.

Usage: check_blendshapes.py ARKIT.csv ARKIT.json VISEMES.csv FPS OUT.json

Checks (exit 1 with a message on the first failure): the CSV header is Live Link Face's
(Timecode, BlendShapeCount, the 52 shapes, the 9 head and eye rotations, as its
recordings have them); every row's Timecode is HH:MM:SS:FF.mmm and names its frame at FPS,
BlendShapeCount is 61, the weights are in 0..1 and the rotations 0; the JSON's names are
the CSV's shapes in camelCase, its weights the CSV's, its fit figures its frames'; the
visemes CSV has frame, time_s and sil..ou, weights in 0..1 summing to 1 on every row.
Writes OUT.json: {"arkit":[{name: weight} per frame], "visemes":[{name: weight} per frame],
"fit_rms_mm":[per frame], "fit": the JSON's fit}.
"""
import csv
import json
import re
import sys

LIVE_LINK = ("EyeBlinkLeft EyeLookDownLeft EyeLookInLeft EyeLookOutLeft EyeLookUpLeft EyeSquintLeft EyeWideLeft "
             "EyeBlinkRight EyeLookDownRight EyeLookInRight EyeLookOutRight EyeLookUpRight EyeSquintRight "
             "EyeWideRight JawForward JawRight JawLeft JawOpen MouthClose MouthFunnel MouthPucker MouthRight "
             "MouthLeft MouthSmileLeft MouthSmileRight MouthFrownLeft MouthFrownRight MouthDimpleLeft "
             "MouthDimpleRight MouthStretchLeft MouthStretchRight MouthRollLower MouthRollUpper MouthShrugLower "
             "MouthShrugUpper MouthPressLeft MouthPressRight MouthLowerDownLeft MouthLowerDownRight "
             "MouthUpperUpLeft MouthUpperUpRight BrowDownLeft BrowDownRight BrowInnerUp BrowOuterUpLeft "
             "BrowOuterUpRight CheekPuff CheekSquintLeft CheekSquintRight NoseSneerLeft NoseSneerRight "
             "TongueOut").split()
ROTATIONS = "HeadYaw HeadPitch HeadRoll LeftEyeYaw LeftEyePitch LeftEyeRoll RightEyeYaw RightEyePitch RightEyeRoll".split()
VISEMES = "sil PP FF TH DD kk CH SS nn RR aa E ih oh ou".split()


def fail(message):
    print("check_blendshapes: " + message, file=sys.stderr)
    sys.exit(1)


def read_live_link(path, fps):
    rows = list(csv.reader(open(path, newline="")))
    if rows[0] != ["Timecode", "BlendShapeCount"] + LIVE_LINK + ROTATIONS:
        fail("the header is not Live Link Face's: %s" % rows[0])
    frames = []
    for f, row in enumerate(rows[1:]):
        m = re.fullmatch(r"(\d\d):(\d\d):(\d\d):(\d\d)\.(\d\d\d)", row[0])
        if not m:
            fail("row %d: timecode %r" % (f, row[0]))
        h, mi, s, ff, sub = (int(x) for x in m.groups())
        if abs((h * 3600 + mi * 60 + s) + (ff + sub / 1000) / round(fps) - f / fps) > 1e-6:
            fail("row %d: timecode %s is not frame %d at %g fps" % (f, row[0], f, fps))
        if row[1] != "61" or len(row) != 2 + 61:
            fail("row %d: BlendShapeCount %s, %d cells" % (f, row[1], len(row)))
        weights = [float(x) for x in row[2:54]]
        if any(not 0 <= w <= 1 for w in weights) or any(float(x) != 0 for x in row[54:]):
            fail("row %d: weights outside 0..1 or rotations not 0" % f)
        frames.append(weights)
    return frames


def read_visemes(path):
    rows = list(csv.reader(open(path, newline="")))
    if rows[0] != ["frame", "time_s"] + VISEMES:
        fail("visemes header %s" % rows[0])
    frames = []
    for f, row in enumerate(rows[1:]):
        weights = [float(x) for x in row[2:]]
        if int(row[0]) != f or len(weights) != 15 or any(not 0 <= w <= 1 for w in weights):
            fail("visemes row %d: %s" % (f, row))
        if abs(sum(weights) - 1) > 2e-5:
            fail("visemes row %d sums to %.6f" % (f, sum(weights)))
        frames.append(dict(zip(VISEMES, weights)))
    return frames


def main():
    live_link = read_live_link(sys.argv[1], float(sys.argv[4]))
    doc = json.load(open(sys.argv[2]))
    names = [n[0].lower() + n[1:] for n in LIVE_LINK]
    if doc["names"] != names:
        fail("JSON names %s" % doc["names"])
    if len(doc["frames"]) != len(live_link):
        fail("%d JSON frames, %d CSV rows" % (len(doc["frames"]), len(live_link)))
    for f, frame in enumerate(doc["frames"]):
        if frame["frame"] != f or any(abs(a - b) > 2e-6 for a, b in zip(frame["weights"], live_link[f])):
            fail("JSON frame %d differs from the CSV" % f)
    errors = [frame["fit_rms_mm"] for frame in doc["frames"]]
    if abs(doc["fit"]["rms_mm_max"] - max(errors)) > 1e-9 or errors[doc["fit"]["worst_frame"]] != max(errors):
        fail("fit summary %s does not match the frames" % doc["fit"])
    json.dump({"arkit": [dict(zip(names, w)) for w in live_link], "visemes": read_visemes(sys.argv[3]),
               "fit_rms_mm": errors, "fit": doc["fit"]}, open(sys.argv[5], "w"))


if __name__ == "__main__":
    main()
