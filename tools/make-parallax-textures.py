#!/usr/bin/python3
"""Writes the procedural brick relief of scenes/parallax.json (docs/shading.md, "Parallax
occlusion mapping"): a greyscale height map (white = the brick faces, black = the mortar's
bottom) and the tangent-space normal map of the same relief, so shading and parallax agree.

    tools/make-parallax-textures.py [OUT_DIR]   # default scenes/textures

Deterministic (no noise): rerunning it rewrites the committed images byte for byte. Needs numpy
and OpenImageIO's Python module (python3-numpy, python3-openimageio)."""
import os
import sys

import numpy as np
import OpenImageIO as oiio

SIZE = 256          # texels per side; the pattern tiles
ROWS = 4            # brick courses per texture
BRICKS = 2          # bricks per course (alternate courses offset by half a brick)
MORTAR = 0.06       # mortar width as a fraction of a course's height
BEVEL = 0.10        # rounded brick edge, same units
NORMAL_DEPTH = 0.04 # relief depth in UV units the normal map is made for (the scene's heightScale)


def brick_height(size=SIZE):
    v, u = np.mgrid[0:size, 0:size].astype(np.float64)
    u = (u + 0.5) / size
    v = (v + 0.5) / size
    course = np.floor(v * ROWS)
    y = v * ROWS - course                                # [0, 1) inside a course
    x = u * BRICKS + 0.5 * (course % 2)                  # alternate courses shifted
    x = x - np.floor(x)
    aspect = ROWS / BRICKS                               # a brick is `aspect` courses wide
    # Distance to the nearest brick edge in course heights, then a mortar gap and a bevel.
    edge = np.minimum(np.minimum(y, 1.0 - y), np.minimum(x, 1.0 - x) * aspect)
    t = np.clip((edge - MORTAR / 2) / BEVEL, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)                       # smoothstep: 0 mortar, 1 brick face


def normal_map(height, depth=NORMAL_DEPTH):
    size = height.shape[0]
    # Central differences per UV unit, wrapping like the texture's repeat sampler.
    dh_du = (np.roll(height, -1, axis=1) - np.roll(height, 1, axis=1)) * size / 2.0
    dh_dv = (np.roll(height, -1, axis=0) - np.roll(height, 1, axis=0)) * size / 2.0
    # Surface z = depth·h(x, y) in tangent space, x along +U, y along −V (glTF's bitangent).
    n = np.stack([-depth * dh_du, depth * dh_dv, np.ones_like(height)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return n * 0.5 + 0.5


def write(path, pixels):
    pixels = np.ascontiguousarray(np.round(np.clip(pixels, 0.0, 1.0) * 255.0).astype(np.uint8))
    if pixels.ndim == 2:
        pixels = pixels[:, :, np.newaxis]  # OpenImageIO reads (height, width, channels)
    channels = pixels.shape[2]
    out = oiio.ImageOutput.create(path)
    if not out or not out.open(path, oiio.ImageSpec(pixels.shape[1], pixels.shape[0], channels, oiio.UINT8)):
        sys.exit(f"cannot write {path}: {oiio.geterror()}")
    out.write_image(pixels)
    out.close()


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "scenes", "textures")
    os.makedirs(out_dir, exist_ok=True)
    height = brick_height()
    write(os.path.join(out_dir, "bricks-height.png"), height)
    write(os.path.join(out_dir, "bricks-normal.png"), normal_map(height))


if __name__ == "__main__":
    main()
