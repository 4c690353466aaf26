#!/usr/bin/env python3
"""Seed inputs for the fuzz targets (tests/fuzz, docs/fuzzing.md).

  fuzz_seeds.py repo OUT          small generated seeds: OUT/{scene,gltf,image,compare}/ (the
                                  committed tests/fuzz/corpus was made with it)
  fuzz_seeds.py shared ROOT OUT   the shared sample models of ROOT/models as self-contained seeds:
                                  OUT/gltf/ (.gltf with buffers and images inlined as data URIs,
                                  small .glb as they are), OUT/image/ (small images)
"""
import base64
import json
import os
import struct
import subprocess
import sys
import tempfile

MAX_SEED = 64 << 10  # bytes; libFuzzer mutates small inputs far faster (tools/fuzz.sh: -max_len)


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def data_uri(blob, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(blob).decode())


def glb(doc, blob):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob:
        chunks += struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


# A 2x1 RGB PNG (tests/assets/gltf_builder.cpp, kPngRgb2x1Base64).
PNG_2X1 = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAIAAAB7QOjdAAAAD0lEQVR4nGP4z8DAJSIHAAZlATySLPXrAAAAAElFTkSuQmCC")


def triangle_blob():
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    nrm = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
    uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    return pos + nrm + uv + idx


def triangle_doc(blob, uri=True, extra=None):
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 24},
            {"buffer": 0, "byteOffset": 96, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1],
                                                 "roughnessFactor": 0.4}}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    if uri:
        doc["buffers"][0]["uri"] = data_uri(blob)
    for key, value in (extra or {}).items():
        doc[key] = value
    return doc


def gltf_seeds(out):
    blob = triangle_blob()
    dump = lambda d: json.dumps(d, indent=1)
    write(f"{out}/gltf/triangle.gltf", dump(triangle_doc(blob)))
    write(f"{out}/gltf/triangle.glb", glb(triangle_doc(blob, uri=False), blob))
    # A textured material, its image a PNG in a data URI, with KHR_texture_transform.
    textured = triangle_doc(blob)
    textured["images"] = [{"uri": data_uri(PNG_2X1, "image/png")}]
    textured["samplers"] = [{"magFilter": 9729, "wrapS": 33648}]
    textured["textures"] = [{"source": 0, "sampler": 0}]
    textured["extensionsUsed"] = ["KHR_texture_transform"]
    textured["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {
        "index": 0, "extensions": {"KHR_texture_transform": {"scale": [2, 2], "rotation": 0.5}}}
    textured["materials"][0]["normalTexture"] = {"index": 0, "scale": 0.5}
    write(f"{out}/gltf/textured.gltf", dump(textured))
    # Sparse accessor: two of three positions replaced.
    sparse_blob = blob + struct.pack("<2H", 0, 2) + struct.pack("<6f", 0, 0, 1, 0, 1, 1)
    sparse = triangle_doc(sparse_blob)
    sparse["bufferViews"] += [{"buffer": 0, "byteOffset": 104, "byteLength": 4},
                              {"buffer": 0, "byteOffset": 108, "byteLength": 24}]
    sparse["accessors"][0]["sparse"] = {
        "count": 2, "indices": {"bufferView": 4, "componentType": 5123},
        "values": {"bufferView": 5}}
    write(f"{out}/gltf/sparse.gltf", dump(sparse))
    # A node graph: matrix, TRS, children, two scenes, a camera, a punctual light; an animation.
    graph = triangle_doc(blob + struct.pack("<2f", 0, 1) + struct.pack("<8f", 0, 0, 0, 1, 0, 0.7, 0, 0.7))
    graph["bufferViews"] += [{"buffer": 0, "byteOffset": 104, "byteLength": 8},
                             {"buffer": 0, "byteOffset": 112, "byteLength": 32}]
    graph["accessors"] += [
        {"bufferView": 4, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": 5, "componentType": 5126, "count": 2, "type": "VEC4"}]
    graph["nodes"] = [
        {"name": "root", "children": [1, 2], "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]},
        {"name": "spin", "mesh": 0, "rotation": [0, 0.7071, 0, 0.7071], "scale": [2, 2, 2]},
        {"name": "eye", "camera": 0, "translation": [0, 0, 5], "children": [3]},
        {"name": "lamp", "extensions": {"KHR_lights_punctual": {"light": 0}}}]
    graph["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}]
    graph["extensionsUsed"] = ["KHR_lights_punctual"]
    graph["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "spot", "intensity": 5,
                                                               "spot": {"outerConeAngle": 0.5}}]}}
    graph["scenes"] = [{"nodes": [0]}, {"nodes": [1]}]
    graph["animations"] = [{"channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}],
                            "samplers": [{"input": 4, "output": 5, "interpolation": "LINEAR"}]}]
    write(f"{out}/gltf/graph-animated.gltf", dump(graph))
    # Quantized positions (KHR_mesh_quantization), no indices, no normals.
    qblob = struct.pack("<9h", 0, 0, 0, 32767, 0, 0, 0, 32767, 0) + b"\0\0"
    quant = {"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_mesh_quantization"],
             "extensionsRequired": ["KHR_mesh_quantization"],
             "buffers": [{"byteLength": len(qblob), "uri": data_uri(qblob)}],
             "bufferViews": [{"buffer": 0, "byteLength": 18}],
             "accessors": [{"bufferView": 0, "componentType": 5122, "normalized": True, "count": 3,
                            "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
             "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
             "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]}
    write(f"{out}/gltf/quantized.gltf", dump(quant))


def image_seeds(out):
    with tempfile.TemporaryDirectory() as tmp:
        jobs = [
            ("rgba8.png", ["--pattern", "fill:topleft=1,0,0,1:topright=0,1,0,0.5:bottomleft=0,0,1,1:bottomright=1,1,1,0", "8x8", "4", "-d", "uint8"]),
            ("grey16.png", ["--pattern", "fill:top=0:bottom=1", "8x8", "1", "-d", "uint16"]),
            ("rgb.jpg", ["--pattern", "checker:width=2:height=2", "8x8", "3", "-d", "uint8", "--attrib", "Compression", "jpeg:80"]),
            ("panorama.hdr", ["--pattern", "fill:left=0.1,0.2,4:right=2,1,0.5", "16x8", "3"]),
            ("rgba-half.exr", ["--pattern", "fill:top=0,0,0,1:bottom=8,4,2,1", "8x8", "4", "-d", "half"]),
            ("rgb-float.exr", ["--pattern", "noise:type=uniform", "8x8", "3", "-d", "float"]),
        ]
        for name, args in jobs:
            path = os.path.join(tmp, name)
            subprocess.run(["oiiotool", *args, "-o", path], check=True)
            with open(path, "rb") as f:
                write(f"{out}/image/{name}", f.read())


def compare_seeds(out):
    tolerance = {"threshold": 0.01, "fail_fraction": 0.001, "shift_radius": 1,
                 "flip": {"mean": 0.01, "p99": 0.1}, "warn": {"threshold": 0.001}}
    text = json.dumps(tolerance).encode()
    pixels = struct.pack("<64f", *[(i % 7) / 7 for i in range(64)])
    write(f"{out}/compare/synthesized", text + b"\0\0" + bytes([4, 4, 0]) + pixels + pixels[::-1])
    write(f"{out}/compare/synthesized-hdr-nan", b'{"combine": "any_of", "flip": {"p95": 0.2}}\0\0' +
          bytes([2, 2, 5]) + struct.pack("<16f", *[float("nan"), 1, 2, 1] * 4) + b"\xff" * 64 + b"\x01\x00\x01\x01")
    png = os.path.join(out, "image", "rgba8.png")
    if os.path.exists(png):
        with open(png, "rb") as f:
            data = f.read()
        write(f"{out}/compare/files-png", b'{"threshold": 0.1}\0\x03' + struct.pack("<H", len(data)) + data + data)


def shared_seeds(root, out):
    models = os.path.join(root, "models")
    for dirpath, _, files in sorted(os.walk(models)):
        for name in sorted(files):
            path = os.path.join(dirpath, name)
            stem = os.path.relpath(path, models).split(os.sep)[0] + "-" + os.path.basename(dirpath)
            if name.endswith(".glb") and os.path.getsize(path) <= MAX_SEED:
                with open(path, "rb") as f:
                    write(f"{out}/gltf/{stem}-{name}", f.read())
            elif name.endswith(".gltf"):
                inlined = inline_resources(path)
                if inlined and len(inlined) <= MAX_SEED:
                    write(f"{out}/gltf/{stem}-{name}", inlined)
            elif name.lower().endswith((".png", ".jpg", ".jpeg", ".hdr", ".exr")) and os.path.getsize(path) <= 64 << 10:
                with open(path, "rb") as f:
                    write(f"{out}/image/{stem}-{name}", f.read())


def inline_resources(path):
    """The .gltf with every external buffer and image as a data URI; None if one is missing."""
    try:
        with open(path, "rb") as f:
            doc = json.load(f)
        base = os.path.dirname(path)
        for key, mime in (("buffers", "application/octet-stream"), ("images", "image/png")):
            for item in doc.get(key, []):
                uri = item.get("uri", "")
                if uri and not uri.startswith("data:"):
                    file = os.path.join(base, uri.replace("%20", " "))
                    if os.path.getsize(file) > MAX_SEED:
                        return None
                    with open(file, "rb") as f:
                        item["uri"] = data_uri(f.read(), "image/jpeg" if uri.lower().endswith((".jpg", ".jpeg")) else mime)
        return json.dumps(doc).encode()
    except (OSError, ValueError):
        return None


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "repo":
        gltf_seeds(sys.argv[2])
        image_seeds(sys.argv[2])
        compare_seeds(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "shared":
        shared_seeds(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
