#!/usr/bin/env python3
"""Loads a `palpebra dataset` folder with numpy only (and Python's json and zlib).

    python3 docs/examples/load_dataset.py DIR [INDEX]

Prints sample INDEX's gaze, its left eye's landmarks and its mask's label
counts, and checks that the 3-D landmarks re-project onto the 2-D ones
(u ~ K (R X + t), docs/dataset.md)."""
import json
import struct
import sys
import zlib

import numpy as np


def read_png(path):
    """8-bit grey, RGB or RGBA PNG (what palpebra writes) -> HxWxC uint8 array."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat = 8, b""
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and body[12] == 0, "8-bit, not interlaced"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    c = {0: 1, 2: 3, 6: 4}[colour]
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(h, 1 + w * c)
    out = np.zeros((h, w * c), np.int32)
    prev = np.zeros(w * c, np.int32)
    for y in range(h):
        f, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        row = np.zeros(w * c, np.int32)
        if f == 0:
            row = line
        elif f == 2:
            row = (line + prev) & 255
        else:  # Sub, Average, Paeth depend on the pixel to the left: per pixel
            for x in range(0, w * c, c):
                a = row[x - c:x] if x else np.zeros(c, np.int32)
                b = prev[x:x + c]
                d = prev[x - c:x] if x else np.zeros(c, np.int32)
                if f == 1:
                    p = a
                elif f == 3:
                    p = (a + b) // 2
                else:
                    pa, pb, pc = np.abs(b - d), np.abs(a - d), np.abs(a + b - 2 * d)
                    p = np.where((pa <= pb) & (pa <= pc), a, np.where(pb <= pc, b, d))
                row[x:x + c] = (line[x:x + c] + p) & 255
        out[y], prev = row, row
    return out.astype(np.uint8).reshape(h, w, c)


def landmarks(entry):
    """A landmark list -> (px Nx2, head_mm Nx3, camera_mm Nx3, visible N) arrays."""
    return (np.array(entry["px"]), np.array(entry["head_mm"]), np.array(entry["camera_mm"]),
            np.array(entry["visible"], bool))


def main():
    root = sys.argv[1]
    index = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    manifest = json.load(open(f"{root}/dataset.json"))
    record = json.load(open(f"{root}/samples/{index:08d}.json"))
    if record["kind"] == "clip":  # a clip's record lists one record per frame
        record = json.load(open(f"{root}/{record['frames'][0]['record']}"))
        image_path, mask_path = record["image"], record["mask"]
    else:
        files = {f["role"]: f["path"] for f in record["files"]}
        image_path, mask_path = files["image"], files["mask"]
    image = read_png(f"{root}/{image_path}")
    mask = read_png(f"{root}/{mask_path}")[:, :, 0]
    cam = record["camera"]
    K, R, t = np.array(cam["K"]), np.array(cam["R"]), np.array(cam["t_mm"])
    eye = record["eyes"]["left"]
    print(f"sample {index}: image {image.shape}, camera fx {cam['fx_px']:.1f} px")
    g = eye["gaze"]
    print(f"left gaze: head yaw {g['yaw_head_deg']:.2f} pitch {g['pitch_head_deg']:.2f} deg; "
          f"camera yaw {g['yaw_camera_deg']:.2f} pitch {g['pitch_camera_deg']:.2f} deg")
    worst = 0.0
    for name in ("upper_lid", "lower_lid", "iris", "pupil"):
        px, head, camera, visible = landmarks(eye["landmarks"][name])
        x = (R @ head.T).T + t                 # head frame -> camera frame (OpenCV), mm
        uv = (K @ x.T).T
        uv = uv[:, :2] / uv[:, 2:]             # pixels, origin at the top-left pixel's corner
        worst = max(worst, float(np.abs(uv - px).max()))
        print(f"{name}: {len(px)} points, {visible.sum()} visible")
    labels = {v: k for k, v in manifest["mask_labels"].items()}
    counts = {labels[int(v)]: int(n) for v, n in zip(*np.unique(mask, return_counts=True))}
    print(f"mask labels: {counts}")
    print(f"worst re-projection error: {worst:.4f} px")
    return 0 if worst < 0.5 else 1


if __name__ == "__main__":
    sys.exit(main())
