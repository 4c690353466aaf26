#!/usr/bin/env python3
"""pbrender's benchmark suite: fixed cases, medians with min/max, per-stage times, peak RSS, the
three.js peer in the same run and the ratios, scaling sweeps, machine facts. See bench/README.md.

  bench/suite.py                       # every case, 5 runs each, peer when installed, sweeps
  bench/suite.py --runs 7 --only helmet-512
  bench/suite.py --baseline build-base/pbrender --only helmet   # interleaved before/after
  bench/suite.py --smoke               # one tiny case, one run (what ctest runs)

Speed is never asserted here: the suite prints numbers. Runs of all cases are interleaved
(run 1 of every case, then run 2, ...) so that load from other work on a shared machine spreads
over the cases instead of hitting one of them.
"""
import argparse
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HELMET = "models/DamagedHelmet/glTF/DamagedHelmet.gltf"
PANORAMA = "environments/royal_esplanade_1k.hdr"
# scenes/damaged-helmet.json as peer arguments: same camera, panorama, point light (three.js wants
# candela: pbrender's intensity i at reference distance r0 is I = i * r0^2), tone mapper, 4x MSAA.
PEER_HELMET = ["--cam-pos", "2.9,0.6,2.75", "--cam-target", "0,0,0", "--vfov", "40",
               "--light", "2,2,3,1,0.9,0.8,16", "--tonemap", "neutral"]


@dataclass
class Case:
    name: str
    args: list                      # pbrender arguments (outputs, --stats, --cache-dir are added)
    group: str = "cases"
    outputs: tuple = ("png", "exr")  # () = not a render (start-up cases)
    cold: bool = False              # a fresh pbrender cache folder for every run
    first_run: bool = False         # also a fresh Mesa shader cache (a machine's first render)
    env: dict = field(default_factory=dict)
    peer: list = None               # peer arguments when the three.js peer renders the same
    frames: int = 1                 # > 1: a batch; per-frame medians after set-up are reported
    note: str = ""


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def run_timed(cmd, env, log_path):
    """Runs cmd; returns (wall s, CPU s (user + sys, all threads), peak RSS MB, exit code)."""
    with open(log_path, "ab") as log:
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=log)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0, proc.returncode


class Suite:
    def __init__(self, opts):
        self.opts = opts
        self.assets = os.environ.get("PBRENDER_ASSET_ROOT", os.path.join(ROOT, "..", "shared", "assets"))
        self.assets = os.path.abspath(self.assets)
        self.work = tempfile.mkdtemp(prefix="pbrender-bench-")
        self.warm_cache = os.path.join(self.work, "cache-warm")
        self.peer_dir = opts.peer_dir
        self.results = {}  # case name -> {exe label -> list of run dicts}
        self.peer_results = {}
        self.exes = [("new", os.path.abspath(opts.exe))]
        if opts.baseline:
            self.exes.insert(0, ("base", os.path.abspath(opts.baseline)))

    # --- environment -------------------------------------------------------------------------
    def have_assets(self):
        return os.path.isfile(os.path.join(self.assets, HELMET))

    def have_peer(self):
        return (not self.opts.no_peer and os.path.isfile(os.path.join(self.peer_dir, "render_three.mjs"))
                and os.path.isdir(os.path.join(self.peer_dir, "node_modules"))
                and shutil.which("chromium") is not None and shutil.which("node") is not None)

    def env_for(self, case, run_dir):
        env = dict(os.environ)
        env["PBRENDER_ASSET_ROOT"] = self.assets
        env.update(case.env)
        if case.first_run:
            env["MESA_SHADER_CACHE_DIR"] = os.path.join(run_dir, "mesa-cache")
        return env

    # --- one pbrender run --------------------------------------------------------------------
    def pbrender_cmd(self, exe, case, run_dir):
        cmd = [exe] + case.args
        if not case.outputs:
            return cmd, None
        for ext in case.outputs:
            pattern = "out_####." if case.frames > 1 else "out."
            cmd += ["-o", os.path.join(run_dir, pattern + ext)]
        stats = os.path.join(run_dir, "stats.json")
        cache = os.path.join(run_dir, "cache") if case.cold else self.warm_cache
        cmd += ["--stats", stats, "--cache-dir", cache]
        return cmd, stats

    def run_pbrender(self, label, exe, case, index):
        run_dir = os.path.join(self.work, f"{case.name}-{label}-{index}")
        os.makedirs(run_dir, exist_ok=True)
        cmd, stats_path = self.pbrender_cmd(exe, case, run_dir)
        log = os.path.join(run_dir, "log.txt")
        wall, cpu, rss, rc = run_timed(cmd, self.env_for(case, run_dir), log)
        if rc != 0:
            sys.exit(f"{case.name}: pbrender exited {rc}:\n  {' '.join(cmd)}\n" + open(log).read()[-2000:])
        run = {"wall": wall, "cpu": cpu, "rss": rss}
        if stats_path:
            s = json.load(open(stats_path))
            run["stages"] = s["stagesMs"]
            run["stats"] = {k: s.get(k) for k in ("device", "width", "height", "msaa", "triangles", "iblCache")}
            if case.frames > 1:
                frames = [f for f in s["frames"] if not f["skipped"]][1:]
                run["per_frame"] = median([f["frameMs"] for f in frames])
                run["frame_stages"] = {k: median([f["stagesMs"].get(k, 0.0) for f in frames])
                                       for k in ("render", "readback", "encode", "wait")}
        if not self.opts.keep:
            shutil.rmtree(run_dir, ignore_errors=True)
        return run

    # --- one peer run ------------------------------------------------------------------------
    def run_peer(self, case, index):
        run_dir = os.path.join(self.work, f"{case.name}-peer-{index}")
        os.makedirs(run_dir, exist_ok=True)
        width, height = self.size_of(case)
        cmd = ["node", os.path.join(self.peer_dir, "render_three.mjs"), "--gl", "egl",
               "--gltf", os.path.join(self.assets, HELMET), "--hdr", os.path.join(self.assets, PANORAMA),
               "--width", str(width), "--height", str(height)] + case.peer
        if "png" in case.outputs:
            cmd += ["--out-png", os.path.join(run_dir, "peer.png")]
        if "exr" in case.outputs:
            cmd += ["--out-exr", os.path.join(run_dir, "peer.exr")]
        timing = os.path.join(run_dir, "peer.json")
        cmd += ["--timing-json", timing]
        log = os.path.join(run_dir, "log.txt")
        wall, cpu, rss, rc = run_timed(cmd, dict(os.environ), log)
        if rc != 0:
            print(f"  three.js peer failed on {case.name} (exit {rc}); see {log}", file=sys.stderr)
            return None
        t = json.load(open(timing))
        run = {"wall": wall, "cpu": cpu, "rss": rss}
        if case.frames > 1:
            run["per_frame"] = median([f["frame_total_ms"] for f in t["frames"][1:]])
        if not self.opts.keep:
            shutil.rmtree(run_dir, ignore_errors=True)
        return run

    @staticmethod
    def size_of(case):
        def value(flag, default):
            return int(case.args[case.args.index(flag) + 1]) if flag in case.args else default
        return value("--width", 512), value("--height", 512)

    # --- cases -------------------------------------------------------------------------------
    def scene(self, name):
        return os.path.join(ROOT, "scenes", name)

    def main_cases(self):
        helmet = [ "render", self.scene("damaged-helmet.json")]
        cases = [
            Case("version", ["--version"], outputs=()),
            Case("help", ["--help"], outputs=()),
            Case("default-512", ["render", "--width", "512", "--height", "512"], note="sphere grid, studio"),
        ]
        if not self.have_assets():
            return cases
        size = lambda n: ["--width", str(n), "--height", str(n)]
        cases += [
            Case("helmet-512", helmet + size(512), peer=PEER_HELMET, note="importance 16 spp, PNG+EXR"),
            Case("helmet-512-png", helmet + size(512), outputs=("png",), peer=PEER_HELMET, note="PNG only"),
            Case("helmet-512-split-sum", helmet + size(512) + ["--ibl", "split-sum"]),
            Case("helmet-1024", helmet + size(1024), peer=PEER_HELMET),
            Case("helmet-1024-split-sum", helmet + size(1024) + ["--ibl", "split-sum"]),
            Case("helmet-512-cold", helmet + size(512), cold=True, note="empty pbrender cache"),
            Case("helmet-512-split-sum-cold", helmet + size(512) + ["--ibl", "split-sum"], cold=True),
            Case("helmet-512-first-run", helmet + size(512), cold=True, first_run=True,
                 note="also an empty Mesa shader cache"),
            Case("helmet-512-basecolor", helmet + size(512) + ["--view", "basecolor"], note="raster floor"),
            Case("helmet-512-msaa1", helmet + size(512) + ["--msaa", "1"]),
            Case("helmet-512-ibl-off", helmet + size(512) + ["--ibl", "off"]),
            Case("turntable-72", ["render", self.scene("helmet-turntable.json")], outputs=("png",), frames=72,
                 peer=["--cam-pos", "0,0.6,4", "--cam-target", "0,0,0", "--vfov", "40",
                       "--light", "2,2,3,1,0.9,0.8,16", "--tonemap", "neutral", "--turntable", "72"],
                 note="split-sum, 512², PNG; per frame after set-up"),
        ]
        if self.supports_quality():
            cases.append(Case("helmet-512-final", helmet + size(512) + ["--quality", "final"]))
        return cases

    def supports_quality(self):
        out = subprocess.run([self.exes[-1][1], "render", "--help"], capture_output=True, text=True).stdout
        return "--quality" in out

    def sweep_cases(self):
        if not self.have_assets():
            return []
        helmet = ["render", self.scene("damaged-helmet.json")]
        cases = []
        for n in (256, 512, 1024, 2048, 4096):
            cases.append(Case(f"res-{n}", helmet + ["--width", str(n), "--height", str(n)], group="resolution"))
        for n in (1, 4, 16, 64):
            # The grid's glTF links the shared helmet's buffer and textures: outside its folder.
            cases.append(Case(f"helmets-{n}", ["render", self.helmet_grid_scene(n), "--allow-external-paths"],
                              group="triangles"))
        for n in (1, 4, 16, 64, 256):
            cases.append(Case(f"lights-{n}", ["render", self.lights_scene(n)], group="lights"))
        for n in (1, 2):
            cases.append(Case(f"threads-{n}", helmet + ["--width", "512", "--height", "512"], group="threads",
                              env={"LP_NUM_THREADS": str(n)}))
        return cases

    def helmet_grid_scene(self, n):
        """One glTF drawing the helmet mesh n times (nodes sharing one mesh: loaded and uploaded once)."""
        folder = os.path.join(self.work, f"grid-{n}")
        os.makedirs(folder, exist_ok=True)
        src_dir = os.path.dirname(os.path.join(self.assets, HELMET))
        doc = json.load(open(os.path.join(self.assets, HELMET)))
        for f in os.listdir(src_dir):  # buffers and images next to the generated file
            if not f.endswith(".gltf") and not os.path.exists(os.path.join(folder, f)):
                os.symlink(os.path.join(src_dir, f), os.path.join(folder, f))
        side = int(round(n ** 0.5))
        mesh = doc["nodes"][doc["scenes"][doc.get("scene", 0)]["nodes"][0]]
        doc["nodes"] = []
        for i in range(n):
            node = {k: v for k, v in mesh.items() if k in ("mesh", "rotation", "scale")}
            node["translation"] = [2.2 * (i % side - (side - 1) / 2), 2.2 * (i // side - (side - 1) / 2), 0]
            doc["nodes"].append(node)
        doc["scenes"] = [{"nodes": list(range(n))}]
        doc["scene"] = 0
        gltf = os.path.join(folder, "grid.gltf")
        json.dump(doc, open(gltf, "w"))
        scene = {"version": 1, "models": [{"path": gltf}],
                 "lights": [{"type": "point", "position": [2, 2, 3 + side], "intensity": 1, "r0": 4}],
                 "environment": {"type": "panorama", "file": PANORAMA},
                 "render": {"width": 512, "height": 512}}
        path = os.path.join(folder, "scene.json")
        json.dump(scene, open(path, "w"))
        return path

    def lights_scene(self, n):
        scene = json.load(open(self.scene("damaged-helmet.json")))
        lights = []
        for i in range(n):  # a Fibonacci sphere of radius 4 around the helmet, total power kept
            y = 1 - 2 * (i + 0.5) / n
            r = (1 - y * y) ** 0.5
            phi = i * 2.399963229728653
            lights.append({"type": "point", "position": [4 * r * math.cos(phi), 4 * y, 4 * r * math.sin(phi)],
                           "color": [1, 0.9, 0.8], "intensity": 1.0 / n, "r0": 4})
        scene["lights"] = lights
        scene.pop("output", None)
        path = os.path.join(self.work, f"lights-{n}.json")
        json.dump(scene, open(path, "w"))
        return path

    # --- running -----------------------------------------------------------------------------
    def warm_up(self, cases):
        """One untimed run of each render case per executable (fills the warm cache, page cache)."""
        for case in cases:
            if not case.outputs or case.cold:
                continue
            for label, exe in self.exes:
                self.run_pbrender(label, exe, case, "warmup")

    def run_cases(self, cases, runs, peer):
        self.warm_up(cases)
        for i in range(runs):
            for case in cases:
                for label, exe in self.exes:
                    self.results.setdefault(case.name, {}).setdefault(label, []).append(
                        self.run_pbrender(label, exe, case, i))
                if peer and case.peer is not None:
                    r = self.run_peer(case, i)
                    if r:
                        self.peer_results.setdefault(case.name, []).append(r)
            print(f"  run {i + 1}/{runs} done", file=sys.stderr)

    # --- report ------------------------------------------------------------------------------
    STAGE_ORDER = ["device", "parse", "load", "environment", "pipelines", "upload", "render", "readback", "encode"]

    @classmethod
    def stage_text(cls, runs):
        stages = {}
        for r in runs:
            for k, v in r.get("stages", {}).items():
                stages.setdefault(k, []).append(v)
        order = [k for k in cls.STAGE_ORDER if k in stages] + sorted(k for k in stages if k not in cls.STAGE_ORDER)
        return " · ".join(f"{k} {median(stages[k]):.0f}" for k in order)

    def table(self, cases, title):
        lines = [f"### {title}", ""]
        base = len(self.exes) > 1
        head = "| case | median s | min | max | CPU s | peak RSS MB |"
        if base:
            head += " baseline median s | new / baseline |"
        head += " peer median s | pbrender / peer | stages (median ms) | note |"
        lines += [head, "|" + "---|" * (head.count("|") - 1)]
        for case in cases:
            runs = self.results[case.name]["new"]
            key = "per_frame" if case.frames > 1 else "wall"
            scale = 1.0 if key == "wall" else 1.0 / 1000.0
            vals = [r[key] * scale for r in runs]
            row = (f"| {case.name} | {median(vals):.3f} | {min(vals):.3f} | {max(vals):.3f} | "
                   f"{median([r['cpu'] for r in runs]):.3f} | {median([r['rss'] for r in runs]):.0f} |")
            if base:
                b = [r[key] * scale for r in self.results[case.name]["base"]]
                row += f" {median(b):.3f} | {median(vals) / median(b):.2f} |"
            peer = self.peer_results.get(case.name)
            if peer:
                p = median([r[key] * scale for r in peer])
                row += f" {p:.3f} | {median(vals) / p:.2f} |"
            else:
                row += " — | — |"
            note = case.note
            if case.frames > 1:
                fs = {k: median([r["frame_stages"][k] for r in runs]) for k in ("render", "readback", "encode", "wait")}
                note += (f"; per frame: " + " · ".join(f"{k} {v:.0f}" for k, v in fs.items()) +
                         f"; whole process {median([r['wall'] for r in runs]):.2f} s")
                if peer:
                    note += f", peer {median([r['wall'] for r in peer]):.2f} s"
            row += f" {self.stage_text(runs)} | {note} |"
            lines.append(row)
        return "\n".join(lines) + "\n"

    def machine_facts(self):
        def first(cmd):
            try:
                return subprocess.run(cmd, capture_output=True, text=True, timeout=20).stdout.strip()
            except (OSError, subprocess.SubprocessError):
                return ""
        cpu = re.search(r"Model name:\s*(.*)", first(["lscpu"]))
        mem = re.search(r"MemTotal:\s*(\d+)", open("/proc/meminfo").read())
        device = ""
        for runs in self.results.values():
            for r in runs.get("new", []):
                device = device or r.get("stats", {}).get("device", "")
        facts = [f"CPU: {cpu.group(1) if cpu else '?'}, {os.cpu_count()} cores; "
                 f"RAM {int(mem.group(1)) / 1048576:.0f} GiB; kernel {platform.release()}",
                 f"Vulkan device: {device or '?'}; pbrender {first([self.exes[-1][1], '--version'])}",
                 f"load average at start {self.load_start}, at end {os.getloadavg()[0]:.2f} "
                 f"{os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f}"]
        if self.peer_results:
            facts.append(f"peer: three.js in {first(['chromium', '--version']).splitlines()[0]}, "
                         "--gl egl (ANGLE on llvmpipe), same camera, light, panorama, tone mapper, outputs")
        return "\n".join("- " + f for f in facts)

    def run(self):
        self.load_start = " ".join(f"{x:.2f}" for x in os.getloadavg())
        opts = self.opts
        peer = self.have_peer()
        if opts.smoke:
            cases = [Case("default-64", ["render", "--width", "64", "--height", "64", "--msaa", "1"])]
            sweeps = []
            runs = 1
            peer = False
        else:
            cases = self.main_cases()
            sweeps = [] if opts.no_sweeps else self.sweep_cases()
            runs = opts.runs
        if opts.only:
            pattern = re.compile(opts.only)
            cases = [c for c in cases if pattern.search(c.name)]
            sweeps = [c for c in sweeps if pattern.search(c.name)]
        if not self.have_assets():
            print(f"shared assets not found at {self.assets}: only the built-in scene is measured", file=sys.stderr)
        if not peer and not opts.smoke and not opts.no_peer:
            print("three.js peer not installed (../shared/peers/three/README.md): pbrender only", file=sys.stderr)
        self.run_cases(cases, runs, peer)
        if sweeps:
            self.run_cases(sweeps, opts.sweep_runs, False)
        out = [f"## pbrender benchmark ({runs} runs per case, medians; seconds, whole process)", "",
               self.machine_facts(), ""]
        if cases:
            out.append(self.table(cases, "Cases"))
        for group in ("resolution", "triangles", "lights", "threads"):
            group_cases = [c for c in sweeps if c.group == group]
            if group_cases:
                out.append(self.table(group_cases, f"Scaling: {group} ({opts.sweep_runs} runs)"))
        text = "\n".join(out)
        print(text)
        if opts.smoke:  # the smoke run checks that a render was timed and its stages read
            run = self.results["default-64"]["new"][0]
            if not (run["wall"] > 0 and run.get("stages", {}).get("render", 0) > 0):
                sys.exit("smoke run: no timings for default-64")
        if opts.json:
            json.dump({"cases": self.results, "peer": self.peer_results}, open(opts.json, "w"), indent=1)
        if not opts.keep:
            shutil.rmtree(self.work, ignore_errors=True)
        else:
            print(f"kept {self.work}", file=sys.stderr)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--exe", default=os.environ.get("PBRENDER", os.path.join(ROOT, "build", "pbrender")))
    p.add_argument("--baseline", help="a second pbrender to run interleaved with --exe (before/after)")
    p.add_argument("--runs", type=int, default=5, help="timed runs per case (default 5)")
    p.add_argument("--sweep-runs", type=int, default=3, help="timed runs per sweep point (default 3)")
    p.add_argument("--only", help="regular expression: only cases whose name matches")
    p.add_argument("--no-peer", action="store_true", help="do not run the three.js peer")
    p.add_argument("--no-sweeps", action="store_true", help="skip the scaling sweeps")
    p.add_argument("--peer-dir", default=os.environ.get("PEER_THREE", os.path.join(ROOT, "build", "peer-three")))
    p.add_argument("--json", help="also write every run's numbers to this file")
    p.add_argument("--keep", action="store_true", help="keep the work folder (outputs, logs)")
    p.add_argument("--smoke", action="store_true", help="one tiny case, one run, no peer (the ctest smoke run)")
    opts = p.parse_args()
    if not os.access(opts.exe, os.X_OK):
        sys.exit(f"no pbrender executable at {opts.exe} (build it, or give --exe)")
    Suite(opts).run()


if __name__ == "__main__":
    main()
