#!/usr/bin/python3
"""Fidelity score of a render against a path-traced reference (issue 10's measure).

score = mean |reference − candidate| over linear RGB after a 5 × 5 box blur of both images (the
blur removes the reference's Monte Carlo noise), on the whole frame and on the "bright set": the
1.2 % of pixels where the blurred reference's luminance is highest (near-mirror metal reflecting
the panorama's lamps, where most of the error sits).

  score.py REFERENCE.exr CANDIDATE.exr      prints {"score": …, "bright": …} as JSON
Needs python3-numpy and python3-openimageio (tools/fidelity/README.md).
"""
import json
import sys

import numpy as np
import OpenImageIO as oiio

BRIGHT_FRACTION = 0.012


def read_rgb(path):
    buf = oiio.ImageBuf(path)
    if buf.has_error:
        raise SystemExit(f"score.py: {path}: {buf.geterror()}")
    pixels = buf.get_pixels(oiio.FLOAT)
    if pixels is None or pixels.ndim != 3 or pixels.shape[2] < 3:
        raise SystemExit(f"score.py: {path}: expected an RGB(A) image")
    return pixels[:, :, :3].astype(np.float64)


def box_blur(img, radius=2):
    padded = np.pad(img, ((radius, radius), (radius, radius), (0, 0)), mode="edge")
    out = np.zeros_like(img)
    size = 2 * radius + 1
    for dy in range(size):
        for dx in range(size):
            out += padded[dy:dy + img.shape[0], dx:dx + img.shape[1]]
    return out / (size * size)


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    ref, cand = read_rgb(sys.argv[1]), read_rgb(sys.argv[2])
    if ref.shape != cand.shape:
        raise SystemExit(f"score.py: sizes differ: {ref.shape[1]}x{ref.shape[0]} vs {cand.shape[1]}x{cand.shape[0]}")
    ref, cand = box_blur(ref), box_blur(cand)
    diff = np.abs(ref - cand).mean(axis=2)
    luminance = ref @ np.array([0.2126, 0.7152, 0.0722])
    bright = luminance >= np.quantile(luminance, 1.0 - BRIGHT_FRACTION)
    print(json.dumps({"score": float(diff.mean()), "bright": float(diff[bright].mean())}))


if __name__ == "__main__":
    main()
