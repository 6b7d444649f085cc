#!/usr/bin/env python3
"""3D Delaunay, side by side: crustmesh::delaunay3d (native, release) against TetGen and Qhull (scipy).

    python3 bench/delaunay3d-peers.py [--cases cube-100k,cube-1m,sphere-100k,torus-100k] [--runs N]

(or `bash scripts/bench-delaunay3d-peers.sh`). One run, same points, same machine:

- the points are generated here with a fixed seed (Python's `random`, so no numpy needed) and written
  once as TetGen `.node` files with round-trip precision (`repr`), under `target/delaunay3d-peers/`;
- TetGen: `tetgen -V -N -E -F FILE.node` (Delaunay only, no output files); its own "Delaunay seconds"
  line is reported, not the wall time with file I/O;
- Qhull: `scipy.spatial.Delaunay(points)` (its default options), the call alone timed, in a fresh
  Python process (the first interpreter found with scipy: $PYTHON, this one, ~/.cache/scipy-venv);
- crustmesh: the example `delaunay3d_file` (cargo build --release), which times `delaunay3d` alone;
- crustmesh in wasm: the same example built for wasm32-unknown-unknown (its two exported functions,
  no wasm-bindgen), run by Node (V8), the `delaunay3d` call alone timed, after one untimed call (V8
  compiles wasm lazily, in tiers), skipped without node or the target.

All three times are CPU time, not wall time: TetGen's own timer is `clock()`, so Qhull is timed with
`time.process_time()`, crustmesh with the thread's CPU time (/proc/thread-self/schedstat), wasm with
Node's `process.cpuUsage()` (the whole process: includes V8's compiler and GC threads). On a
shared, loaded machine the wall time of a single-threaded run mostly measures the other processes.

Each tool's time is the best of `--runs` (default 1); the tools of one case run one after another, so
the ratios (crustmesh / peer) are comparable even on a loaded machine. A peer that is not installed is
skipped ("-" in the table): this is a benchmark, not a test. A tool that exceeds `--timeout` seconds
(default 300; Qhull on cospherical points is very slow) is stopped and shown as a timeout.
"""

import argparse
import math
import os
import random
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "target", "delaunay3d-peers")
CASES = {
    "cube-100k": ("cube", 100_000),
    "cube-1m": ("cube", 1_000_000),
    "sphere-100k": ("sphere", 100_000),
    "torus-100k": ("torus", 100_000),
}


def generate(shape, n, seed=0x5EED):
    r = random.Random(seed)
    pts = []
    if shape == "cube":
        for _ in range(n):
            pts.append((r.random(), r.random(), r.random()))
    elif shape == "sphere":
        # Uniform on the unit sphere: z uniform in [-1, 1], longitude uniform.
        for _ in range(n):
            z = 2.0 * r.random() - 1.0
            t = 2.0 * math.pi * r.random()
            s = math.sqrt(max(0.0, 1.0 - z * z))
            pts.append((s * math.cos(t), s * math.sin(t), z))
    elif shape == "torus":
        # Uniform on the torus surface R = 1, r = 0.4 (rejection on the tube angle).
        big, small = 1.0, 0.4
        while len(pts) < n:
            u = 2.0 * math.pi * r.random()
            v = 2.0 * math.pi * r.random()
            if r.random() * (big + small) > big + small * math.cos(v):
                continue
            w = big + small * math.cos(v)
            pts.append((w * math.cos(u), w * math.sin(u), small * math.sin(v)))
    else:
        raise ValueError(shape)
    return pts


def node_file(name):
    path = os.path.join(OUT, name + ".node")
    if not os.path.exists(path):
        shape, n = CASES[name]
        pts = generate(shape, n)
        os.makedirs(OUT, exist_ok=True)
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            f.write(f"{len(pts)} 3 0 0\n")
            for i, (x, y, z) in enumerate(pts):
                f.write(f"{i} {x!r} {y!r} {z!r}\n")
        os.replace(tmp, path)
    return path


TIMEOUT = 300.0


class Timeout(Exception):
    pass


def run(cmd, **kw):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT, **kw)
    except subprocess.TimeoutExpired:
        raise Timeout() from None


def time_ours(binary, path, runs):
    p = run([binary, path, str(runs)])
    m = re.search(r"tetrahedra (\d+) seconds ([0-9.eE+-]+)", p.stdout)
    if p.returncode != 0 or not m:
        return None, f"crustmesh failed: {p.stderr.strip()[-200:]}"
    return (float(m.group(2)), int(m.group(1))), None


def time_tetgen(path, runs):
    exe = shutil.which("tetgen")
    if not exe:
        return None, "tetgen not installed (apt-get install tetgen)"
    best, tets = math.inf, None
    for _ in range(runs):
        p = run([exe, "-V", "-N", "-E", "-F", path])
        d = re.search(r"Delaunay seconds:\s*([0-9.eE+-]+)", p.stdout)
        t = re.search(r"Mesh tetrahedra:\s*(\d+)", p.stdout)
        if p.returncode != 0 or not d:
            return None, f"tetgen failed: {(p.stdout + p.stderr).strip()[-200:]}"
        best = min(best, float(d.group(1)))
        tets = int(t.group(1)) if t else None
    return (best, tets), None


WASM_SNIPPET = r"""
const fs = require("fs");
const [wasmPath, nodePath, runsArg] = process.argv.slice(1);
const text = fs.readFileSync(nodePath, "utf8").split("\n");
const n = parseInt(text[0].trim().split(/\s+/)[0], 10);
const inst = new WebAssembly.Instance(new WebAssembly.Module(fs.readFileSync(wasmPath)), {});
const { buffer, triangulate, memory } = inst.exports;
const ptr = buffer(3 * n);
const view = new Float64Array(memory.buffer, ptr, 3 * n);
for (let i = 0; i < n; i++) {
  const w = text[i + 1].trim().split(/\s+/);
  view[3 * i] = Number(w[1]);
  view[3 * i + 1] = Number(w[2]);
  view[3 * i + 2] = Number(w[3]);
}
// One untimed call first: V8 compiles wasm lazily (a baseline tier, then the optimizing one).
let tets = triangulate();
let best = Infinity;
for (let r = 0; r < parseInt(runsArg, 10); r++) {
  const c = process.cpuUsage();
  tets = triangulate();
  const d = process.cpuUsage(c);
  best = Math.min(best, (d.user + d.system) * 1e-6);
}
console.log(`tetrahedra ${tets} seconds ${best}`);
"""


def time_wasm(wasm, path, runs):
    node = shutil.which("node")
    if not node or not wasm:
        return None, "wasm skipped (needs node and the wasm32-unknown-unknown target)"
    p = run([node, "-e", WASM_SNIPPET, wasm, path, str(runs)])
    m = re.search(r"tetrahedra (\d+) seconds ([0-9.eE+-]+)", p.stdout)
    if p.returncode != 0 or not m or int(m.group(1)) < 0:
        return None, f"wasm failed: {p.stderr.strip()[-200:]}"
    return (float(m.group(2)), int(m.group(1))), None


QHULL_SNIPPET = r"""
import sys, time
import numpy as np
from scipy.spatial import Delaunay
path, runs = sys.argv[1], int(sys.argv[2])
pts = np.loadtxt(path, skiprows=1, usecols=(1, 2, 3), dtype=np.float64)
best = float("inf")
for _ in range(runs):
    t = time.process_time()
    d = Delaunay(pts)
    best = min(best, time.process_time() - t)
print("tetrahedra", len(d.simplices), "seconds", best)
"""


def scipy_python():
    candidates = [os.environ.get("PYTHON"), sys.executable, os.path.expanduser("~/.cache/scipy-venv/bin/python")]
    for py in candidates:
        if py and os.path.exists(py) and run([py, "-c", "import scipy.spatial"]).returncode == 0:
            return py
    return None


def time_qhull(py, path, runs):
    if py is None:
        return None, "scipy not found (pip install scipy, or a venv at ~/.cache/scipy-venv)"
    p = run([py, "-c", QHULL_SNIPPET, path, str(runs)])
    m = re.search(r"tetrahedra (\d+) seconds ([0-9.eE+-]+)", p.stdout)
    if p.returncode != 0 or not m:
        return None, f"qhull failed: {p.stderr.strip()[-200:]}"
    return (float(m.group(2)), int(m.group(1))), None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", default=",".join(CASES), help="comma-separated, from: " + ", ".join(CASES))
    ap.add_argument("--runs", type=int, default=1, help="best of N runs per tool (default 1)")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per tool and case (default 300)")
    ap.add_argument("--no-build", action="store_true", help="use the existing release example binary")
    args = ap.parse_args()
    global TIMEOUT
    TIMEOUT = args.timeout
    names = [c for c in args.cases.split(",") if c]
    for c in names:
        if c not in CASES:
            ap.error(f"unknown case {c}")

    if not args.no_build:
        b = subprocess.run(
            ["cargo", "build", "-q", "--release", "-p", "crustmesh", "--example", "delaunay3d_file"], cwd=ROOT
        )
        if b.returncode != 0:
            sys.exit("cargo build failed")
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    binary = os.path.join(target, "release", "examples", "delaunay3d_file")
    wasm = os.path.join(target, "wasm32-unknown-unknown", "release", "examples", "delaunay3d_file.wasm")
    if not args.no_build and shutil.which("node"):
        w = subprocess.run(
            ["cargo", "build", "-q", "--release", "-p", "crustmesh", "--example", "delaunay3d_file",
             "--target", "wasm32-unknown-unknown"],
            cwd=ROOT,
        )
        if w.returncode != 0:
            wasm = None
    if wasm and not os.path.exists(wasm):
        wasm = None
    py = scipy_python()
    notes = set()

    def fmt(r):
        if r is None:
            return "-"
        return f"> {TIMEOUT:.0f} s (timeout)" if math.isinf(r[0]) else f"{r[0]:.3f} s"

    def ratio(a, b):
        if a is None or b is None or math.isinf(a[0]):
            return "-"
        return f"< {a[0] / TIMEOUT:.3f}x" if math.isinf(b[0]) else f"{a[0] / b[0]:.2f}x"

    rows = []
    for name in names:
        path = node_file(name)
        results = []
        for f, a in ((time_ours, (binary,)), (time_wasm, (wasm,)), (time_tetgen, ()), (time_qhull, (py,))):
            try:
                results.append(f(*a, path, args.runs))
            except Timeout:
                results.append(((math.inf, None), None))
        (ours, e1), (wa, e4), (tg, e2), (qh, e3) = results
        for e in (e1, e2, e3, e4):
            if e:
                notes.add(e)
        tets = [r[1] for r in (ours, tg, qh) if r is not None and r[1] is not None]
        row = (
            name,
            fmt(ours),
            fmt(wa),
            fmt(tg),
            fmt(qh),
            ratio(ours, tg),
            ratio(wa, tg),
            ratio(ours, qh),
            "/".join(map(str, tets)),
        )
        rows.append(row)
        print(" | ".join(row), file=sys.stderr, flush=True)

    print("| input | crustmesh native | crustmesh wasm | TetGen (Delaunay phase) | Qhull (scipy) "
          "| native / TetGen | wasm / TetGen | native / Qhull | tetrahedra (crustmesh/TetGen/Qhull) |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    for n in sorted(notes):
        print(f"note: {n}")


if __name__ == "__main__":
    main()
