#!/usr/bin/env python3
"""Reads an exported tracks file back with Python's json or csv and checks it against the
tracks file it was made from (either JSON shape: speech map "tracks" or renderer "frames").

Usage: check_tracks.py TRACKS.json EXPORT FORMAT    (FORMAT: json, tsv or csv)

Checks: the frame count and frame rate; one column (or key) per parameter and nothing
else but frame, time_s and viseme; frame numbers 0.., times frame / fps; every value
within 1e-6 of the source's; the viseme hint when the source has one. Exits 1 naming the
first mismatch.
"""
import csv
import json
import sys


def fail(message):
    print("check_tracks: " + message, file=sys.stderr)
    sys.exit(1)


def source_tracks(path):
    doc = json.load(open(path))
    if "tracks" in doc:
        return doc["fps"], doc["frame_count"], doc["tracks"], doc.get("visemes")
    frames = doc["frames"]
    names = sorted({k for f in frames for k in f if k != "viseme"})
    tracks = {n: [f.get(n, 0.0) for f in frames] for n in names}
    visemes = [f.get("viseme", "") for f in frames] if any("viseme" in f for f in frames) else None
    return doc["fps"], len(frames), tracks, visemes or doc.get("visemes")


def close(a, b, what):
    if abs(float(a) - float(b)) > 1e-6 + 1e-9:
        fail("%s: exported %s, source %s" % (what, a, b))


def main():
    fps, count, tracks, visemes = source_tracks(sys.argv[1])
    export, fmt = sys.argv[2], sys.argv[3]
    if fmt == "json":
        doc = json.load(open(export))
        if doc["fps"] != fps or doc["frame_count"] != count or len(doc["frames"]) != count:
            fail("fps %s, %d frames; source fps %s, %d frames" % (doc["fps"], len(doc["frames"]), fps, count))
        if sorted(doc["parameters"]) != sorted(tracks):
            fail("parameters %s, source %s" % (doc["parameters"], sorted(tracks)))
        close(doc["duration_s"], count / fps, "duration_s")
        for f, frame in enumerate(doc["frames"]):
            if sorted(frame) != sorted(tracks):
                fail("frame %d holds %s" % (f, sorted(frame)))
            for name, value in frame.items():
                close(value, tracks[name][f], "frame %d %s" % (f, name))
        if (doc.get("visemes") or None) != visemes:
            fail("visemes differ")
        return
    rows = list(csv.reader(open(export, newline=""), delimiter="\t" if fmt == "tsv" else ","))
    header, body = rows[0], rows[1:]
    columns = [c for c in header if c not in ("frame", "time_s", "viseme")]
    if header[:2] != ["frame", "time_s"] or sorted(columns) != sorted(tracks):
        fail("header %s, source parameters %s" % (header, sorted(tracks)))
    if ("viseme" in header) != (visemes is not None):
        fail("viseme column %s, source hint %s" % ("viseme" in header, visemes is not None))
    if len(body) != count:
        fail("%d rows, source %d frames" % (len(body), count))
    for f, row in enumerate(body):
        cells = dict(zip(header, row))
        if len(row) != len(header) or int(cells["frame"]) != f:
            fail("row %d malformed: %s" % (f + 1, row))
        close(cells["time_s"], f / fps, "frame %d time_s" % f)
        for name in columns:
            close(cells[name], tracks[name][f], "frame %d %s" % (f, name))
        if visemes is not None and cells["viseme"] != visemes[f]:
            fail("frame %d viseme %r, source %r" % (f, cells["viseme"], visemes[f]))


if __name__ == "__main__":
    main()
