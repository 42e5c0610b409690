#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets (tests/fuzz/corpus/<target>/): small valid
files of each format and text files using every part of each syntax."""
import gzip
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
out = os.path.join(here, "corpus")


def put(target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def voxels(n, size=1):
    return bytes((i * 37) % 251 for i in range(n * size))


# NRRD: attached raw, gzip, big endian shorts, a 4-D volume with a leading axis of 1.
head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 2 2\nencoding: raw\nspacings: 1 1 2\n\n"
put("nrrd", "raw.nrrd", head.encode() + voxels(12))
put("nrrd", "gzip.nrrd", head.replace("raw", "gzip").encode() + gzip.compress(voxels(12)))
put("nrrd", "short-be.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nendian: big\nencoding: raw\n\n".encode() + voxels(8, 2))
put("nrrd", "double.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 1 1 2\nencoding: raw\n\n".encode() + struct.pack("<2d", 0.5, 2.0))
put("nrrd", "4d.nrrd", "NRRD0004\ntype: float\ndimension: 4\nsizes: 1 2 1 1\nencoding: raw\n\n".encode() + struct.pack("<2f", 1, 2))
put("nrrd", "dirs.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nspace: RAS\nsizes: 1 1 1\nspace directions: (1,0,0) (0,2,0) (0,0,3)\nencoding: raw\n\n".encode() + b"\x07")


# NIfTI-1 single file: 348-byte header, 4-byte extension flag, data at 352.
def nifti(dims, datatype, bitpix, data, vox_offset=352.0):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, *dims, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 0, 0, 0, 0)
    struct.pack_into("<f", h, 108, vox_offset)
    h[344:348] = b"n+1\0"
    return bytes(h) + b"\0\0\0\0" + data


u8 = nifti((3, 2, 2), 2, 8, voxels(12))
put("nifti", "u8.nii", u8)
put("nifti", "f32.nii", nifti((2, 1, 1), 16, 32, struct.pack("<2f", 0.25, 4)))
put("nifti", "i16.nii", nifti((2, 2, 1), 4, 16, voxels(4, 2)))
put("nifti_gz", "u8.nii.gz", gzip.compress(u8))
put("nifti_gz", "f32.nii.gz", gzip.compress(nifti((2, 1, 1), 16, 32, struct.pack("<2f", 0.25, 4))))

# VolPack .den: version 1, nine triples (orig, extr, map: min, max, len), warps, length.
def den(dims):
    n = dims[0] * dims[1] * dims[2]
    h = struct.pack("<H", 1)
    for _ in range(2):
        h += struct.pack("<3h", 0, 0, 0) + struct.pack("<3h", *[d - 1 for d in dims]) + struct.pack("<3h", *dims)
    h += struct.pack("<3h", 0, 0, 0) + struct.pack("<3h", *[d - 1 for d in dims]) + struct.pack("<3h", *dims)
    h += struct.pack("<h", 0) + struct.pack("<i", n)
    return h + voxels(n)


put("den", "small.den", den((3, 2, 2)))
put("den", "one.den", den((1, 1, 1)))

# raw: 4 control bytes (dims - 1 mod 16, type and endianness), then the voxels.
put("raw", "u8.raw", bytes([2, 1, 1, 0]) + voxels(12))
put("raw", "f32.raw", bytes([1, 0, 0, 3]) + struct.pack("<2f", 1, 2))
put("raw", "u16be.raw", bytes([1, 1, 0, 5]) + voxels(4, 2))

# PFM: colour and grey, both byte orders.
put("pfm", "rgb.pfm", b"PF\n2 1\n-1.0\n" + struct.pack("<6f", 0, 0.5, 1, 0.25, 0.75, 1))
put("pfm", "grey-be.pfm", b"Pf\n1 2\n1.0\n" + struct.pack(">2f", 0.5, 1))

# The text parsers are also seeded with assets/tf, assets/events and assets/paths, which
# scripts/fuzz.sh passes as further corpus folders (not copied here).
put("tf", "small.tf", "# v r g b a\n0 0 0 0 0\n0.5 1 0.5 0 0.25  # a comment\n\n1 1 1 1 1\n")
put("camera_path", "small.path", "# azimuth elevation roll zoom panX panY\n0 20 0 1 0 0\n10 20 5 1.5 -3 4\n")
put("events", "every-action.events",
    '2 move 10 20\n3 click right @view 0.5 0.5\n6 dclick 4 4\n9 drag middle @tracker.pad 0.1 0.2 0.9 0.8 3\n'
    '20 wheel -2 1\n21 key ctrl+shift+f5\n22 type "a # b"\n23 resize 128 96\n24 screenshot "x.png"\n25 quit\n')

# The viewer's state file (view/session_state.h): a session with every key, as
# `tcvol view --state` writes it (the rest of a state file is not read), and a small one.
import json
settings = {"adaptive_depth": True, "azimuth": 40.0, "background": [0.0, 0.25, 0.0], "budget_ms": 33.0,
            "color_threshold": 0.03, "density_threshold": 0.02, "elevation": 10.0, "empty_skip": True, "ert": 0.99,
            "eye_separation": 4.0, "height": 400, "image_region": 1, "level": 1, "lod_scale": 0.8, "mode": "fast",
            "optimal_interpolation": True, "pan_x": 0.0, "pan_y": -3.5, "roll": 0.0, "schedule": "dynamic", "shading": True,
            "simd": True, "step": 0.0, "stereo": "off", "threads": 0, "width": 640, "zoom": 1.21}
session = {"version": 1, "volume": "builtin:spheres", "settings": settings,
           "tracker": {"x": 0.1, "y": 0.0, "z": -0.2, "yaw": 15.0, "pitch": 0.0, "roll": 0.0},
           "tf": [[0, 0, 0, 0, 0], [0.3, 0.2, 1, 0.3, 0.5], [1, 1, 1, 1, 1]],
           "render_scale": 1.0, "time_critical": True, "window": [640, 400]}
put("state", "session.json", json.dumps({"frames": 3, "session": session}, indent=2) + "\n")
session2 = dict(session, volume="/tmp/head.nii.gz", time_critical=False, render_scale=0.5,
                settings=dict(settings, mode="brute", schedule="balanced", stereo="anaglyph"))
put("state", "compact.json", json.dumps({"session": session2}, separators=(",", ":")))
