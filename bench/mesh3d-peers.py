#!/usr/bin/env python3
"""3D meshing of polyhedra, side by side: crustmesh::mesh3d (native and wasm) against TetGen.

    python3 bench/mesh3d-peers.py [--domains cube,sphere,torus,wedge30] [--settings 1.414,1.2/10]
                                  [--runs N] [--timeout S] [--max-volume V]

(or `bash scripts/bench-mesh3d-peers.sh`). Same surfaces, same machine:

- the domains are crustmesh's test polyhedra (`polyhedron::cube(1.0)`, `icosphere(1.0, 3)`,
  `torus(1.0, 0.4, 24, 12)`, `wedge(30.0)`), written as `.off` files by the example
  `mesh3d_file write` (shortest round-trip decimals) under `target/mesh3d-peers/`; TetGen 1.5.0 reads
  a `.smesh` copy of each (the same vertex and triangle lines: it aborts on the `#` comment line of
  these `.off` files, and from an `.off` it always writes a `.smesh` back);
- two settings: TetGen `-pq1.414` against crustmesh `radius_edge` 1.414, and TetGen `-pq1.2/10`
  (radius-edge 1.2 and a 10-degree smallest dihedral angle, both enforced by refinement) against
  crustmesh `radius_edge` 1.2. crustmesh has no dihedral-angle refinement bound: its default sliver
  removal (ODT smoothing, then perturbation, after refinement) aims at 15 degrees, and refinement
  splits only the boundary slivers (four boundary vertices) below 10 degrees;
- crustmesh native: the example `mesh3d_file mesh FILE.off R` (cargo build --release), which times
  the `mesh3d` call alone, by the thread's CPU time (/proc/thread-self/schedstat);
- crustmesh wasm: the npm package as built in dist/ (`npm run build`; not rebuilt here), in Node:
  the `mesh3d` call alone timed with `process.cpuUsage()` (the whole process: includes V8's
  compiler and GC threads), after one untimed call (V8 compiles wasm lazily, in tiers);
- TetGen: `tetgen -pqR[/A] -V -N -E -F FILE.smesh` (no output files): its own "Total running
  seconds" less its "Output seconds" (TetGen reads the input before its clock starts), i.e. every
  meshing phase from the Delaunay tetrahedralization to the mesh optimisation; its tetrahedra and
  "Smallest dihedral" from the -V statistics. TetGen's timer is `clock()`, CPU time, hence CPU time
  everywhere.

Reported per tool: the time, tetrahedra per second (final tetrahedra over that time), the ratio
crustmesh / TetGen, and the final tetrahedra, smallest dihedral angle and number of dihedral angles
below 10 degrees (six per tetrahedron; TetGen's -V histogram, bins 0-5 and 5-10).

Each tool's time is the best of `--runs` (default 1); the tools of one case run one after another, so
the ratios (crustmesh / TetGen) are comparable on a loaded machine. A tool not available (tetgen not
installed, no node, dist/ not built) is skipped ("-" in the table): this is a benchmark, not a test.
A tool that exceeds `--timeout` seconds (default 300) in one mesh3d call or TetGen run is stopped and
shown as a timeout; a crustmesh run whose `report.complete` is false is marked "incomplete".
"""

import argparse
import math
import os
import queue
import re
import shutil
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "target", "mesh3d-peers")
DOMAINS = {
    "cube": "cube(1.0)",
    "sphere": "icosphere(1.0, 3)",
    "torus": "torus(1.0, 0.4, 24, 12)",
    "wedge30": "wedge(30.0)",
}
# TetGen's -q argument -> crustmesh's radius_edge.
SETTINGS = {"1.414": 1.414, "1.2/10": 1.2}
TIMEOUT = 300.0


class Timeout(Exception):
    pass


def run(cmd, **kw):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT, **kw)
    except subprocess.TimeoutExpired:
        raise Timeout() from None


def run_per_call(cmd):
    """Runs `cmd`, which prints `call` after each mesh3d call: the timeout is per call (the warm-up
    one included), as for the native runs, which are one process each."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines, err = queue.Queue(), []
    threading.Thread(target=lambda: [lines.put(l) for l in p.stdout] + [lines.put(None)], daemon=True).start()
    threading.Thread(target=lambda: err.extend(p.stderr), daemon=True).start()
    out, deadline = [], time.monotonic() + TIMEOUT
    while True:
        try:
            line = lines.get(timeout=max(0.0, deadline - time.monotonic()))
        except queue.Empty:
            p.kill()
            p.wait()
            raise Timeout() from None
        if line is None:
            break
        out.append(line)
        if line.strip() == "call":
            deadline = time.monotonic() + TIMEOUT
    code = p.wait()
    time.sleep(0.05)  # let the stderr thread finish
    return code, "".join(out), "".join(err)


def smesh_file(off):
    """A TetGen .smesh with the .off's vertex and triangle lines, copied verbatim (same numbers)."""
    path = off[: -len(".off")] + ".smesh"
    if os.path.exists(path) and os.path.getmtime(path) >= os.path.getmtime(off):
        return path
    lines = [l.split("#")[0].strip() for l in open(off)]
    lines = [l for l in lines if l]
    assert lines[0] == "OFF", off
    nv, nf = (int(w) for w in lines[1].split()[:2])
    verts, faces = lines[2 : 2 + nv], lines[2 + nv : 2 + nv + nf]
    with open(path + ".tmp", "w") as f:
        f.write(f"{nv} 3 0 0\n")
        for i, v in enumerate(verts):
            f.write(f"{i} {v}\n")
        f.write(f"{nf} 0\n")
        for face in faces:
            f.write(face + "\n")
        f.write("0\n0\n")  # no holes, no regions
    os.replace(path + ".tmp", path)
    return path


def parse_ours(text):
    """The `key value key value ...` line of the example (and of the wasm snippet): the final quality."""
    for line in text.splitlines():
        w = line.split()
        if w[:1] == ["tetrahedra"] and len(w) % 2 == 0:
            kv = dict(zip(w[::2], w[1::2]))
            try:
                return {
                    "seconds": float(kv["seconds"]),
                    "tets": int(kv["tetrahedra"]),
                    "min_dihedral": float(kv["min_dihedral"]),
                    "angles10": int(kv["angles10"]),
                    "complete": kv["complete"] == "true",
                }
            except (KeyError, ValueError):
                return None
    return None


def time_native(binary, off, radius_edge, max_volume, runs):
    best = None
    for _ in range(runs):
        cmd = [binary, "mesh", off, str(radius_edge)] + ([str(max_volume)] if max_volume else [])
        p = run(cmd)
        r = parse_ours(p.stdout)
        if p.returncode != 0 or not r:
            return None, f"crustmesh failed: {p.stderr.strip()[-200:]}"
        if best is None or r["seconds"] < best["seconds"]:
            best = r
    return best, None


WASM_SNIPPET = r"""
import { readFileSync } from 'node:fs';
const [distIndex, offPath, radiusEdge, maxVolume, runsArg] = process.argv.slice(1);
const { default: init, mesh3d, readSurface } = await import(distIndex);
await init();
const surface = readSurface(readFileSync(offPath), 'off');
const options = { radiusEdge: Number(radiusEdge) };
if (maxVolume !== 'inf') options.maxVolume = Number(maxVolume);
// One untimed call first: V8 compiles wasm lazily (a baseline tier, then the optimizing one).
let m = mesh3d(surface, options);
console.log('call');
let best = Infinity;
for (let r = 0; r < parseInt(runsArg, 10); r++) {
  const c = process.cpuUsage();
  m = mesh3d(surface, options);
  const d = process.cpuUsage(c);
  best = Math.min(best, (d.user + d.system) * 1e-6);
  console.log('call');
}
const q = m.report.quality;
console.log(`tetrahedra ${m.tetrahedra.length / 4} seconds ${best} min_dihedral ${q.minDihedral} ` +
  `max_radius_edge ${q.maxRadiusEdge} angles10 ${q.histogram[0]} complete ${m.report.complete}`);
"""


def time_wasm(dist_index, off, radius_edge, max_volume, runs):
    node = shutil.which("node")
    if not node or not dist_index:
        return None, "wasm skipped (needs node and the package built in dist/: npm run build)"
    code, out, err = run_per_call([node, "--input-type=module", "-e", WASM_SNIPPET, dist_index, off,
                                   str(radius_edge), str(max_volume) if max_volume else "inf", str(runs)])
    r = parse_ours(out)
    if code != 0 or not r:
        return None, f"wasm failed: {err.strip()[-300:]}"
    return r, None


def time_tetgen(smesh, setting, max_volume, runs):
    exe = shutil.which("tetgen")
    if not exe:
        return None, "tetgen not installed (apt-get install tetgen)"
    best = None
    for _ in range(runs):
        switches = f"-pq{setting}" + (f"a{max_volume}" if max_volume else "")
        p = run([exe, switches, "-V", "-N", "-E", "-F", smesh])
        total = re.search(r"Total running seconds:\s*([0-9.eE+-]+)", p.stdout)
        output = re.search(r"Output seconds:\s*([0-9.eE+-]+)", p.stdout)
        tets = re.search(r"Mesh tetrahedra:\s*(\d+)", p.stdout)
        dihedral = re.search(r"Smallest dihedral:\s*([0-9.eE+-]+)", p.stdout)
        if p.returncode != 0 or not (total and tets and dihedral):
            return None, f"tetgen failed: {(p.stdout + p.stderr).strip()[-200:]}"
        seconds = float(total.group(1)) - (float(output.group(1)) if output else 0.0)
        # Its -V histogram of dihedral angles: the 0-5 and 5-10 degree bins.
        low = re.search(r"0 -\s*5 degrees:\s*(\d+).*?\n.*?5 - 10 degrees:\s*(\d+)", p.stdout)
        r = {"seconds": seconds, "tets": int(tets.group(1)), "min_dihedral": float(dihedral.group(1)),
             "angles10": int(low.group(1)) + int(low.group(2)) if low else None, "complete": True}
        if best is None or r["seconds"] < best["seconds"]:
            best = r
    return best, None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--domains", default=",".join(DOMAINS), help="comma-separated, from: " + ", ".join(DOMAINS))
    ap.add_argument("--settings", default=",".join(SETTINGS), help="TetGen -q arguments, from: " + ", ".join(SETTINGS))
    ap.add_argument("--runs", type=int, default=1, help="best of N runs per tool (default 1)")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per tool and case (default 300)")
    ap.add_argument("--max-volume", type=float, default=None,
                    help="also a volume bound: TetGen -aV, crustmesh max_volume V (default none)")
    ap.add_argument("--no-build", action="store_true", help="use the existing release example binary")
    args = ap.parse_args()
    global TIMEOUT
    TIMEOUT = args.timeout
    domains = [d for d in args.domains.split(",") if d]
    settings = [s for s in args.settings.split(",") if s]
    for d in domains:
        if d not in DOMAINS:
            ap.error(f"unknown domain {d}")
    for s in settings:
        if s not in SETTINGS:
            ap.error(f"unknown setting {s}")

    if not args.no_build:
        b = subprocess.run(["cargo", "build", "-q", "--release", "-p", "crustmesh", "--example", "mesh3d_file"], cwd=ROOT)
        if b.returncode != 0:
            sys.exit("cargo build failed")
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    binary = os.path.join(target, "release", "examples", "mesh3d_file")
    w = subprocess.run([binary, "write", OUT], capture_output=True, text=True)
    if w.returncode != 0:
        sys.exit(f"mesh3d_file write failed: {w.stderr}")
    dist_index = os.path.join(ROOT, "dist", "index.js")
    dist_index = "file://" + dist_index if os.path.exists(dist_index) else None
    notes = set()

    def fmt_time(r):
        if r is None:
            return "-"
        if math.isinf(r["seconds"]):
            return f"> {TIMEOUT:.0f} s (timeout)"
        s = f"{r['seconds']:.3f} s" if r["seconds"] >= 0.001 else f"{r['seconds'] * 1e3:.2f} ms"
        return s if r["complete"] else s + " (incomplete)"

    def fmt_rate(r):
        if r is None or math.isinf(r["seconds"]):
            return "-"
        if r["seconds"] <= 0:
            return "-"
        return f"{r['tets'] / r['seconds']:,.0f}"

    def fmt_q(r):
        if r is None or math.isinf(r["seconds"]):
            return "-"
        a = "?" if r["angles10"] is None else r["angles10"]
        return f"{r['tets']} / {r['min_dihedral']:.1f} / {a}"

    def ratio(a, b):
        if a is None or b is None or math.isinf(a["seconds"]) or b["seconds"] <= 0:
            return "-"
        if math.isinf(b["seconds"]):
            return f"< {a['seconds'] / TIMEOUT:.3f}x"
        return f"{a['seconds'] / b['seconds']:.1f}x"

    rows = []
    for setting in settings:
        radius_edge = SETTINGS[setting]
        for name in domains:
            off = os.path.join(OUT, name + ".off")
            smesh = smesh_file(off)
            results = []
            for f, a in (
                (time_native, (binary, off, radius_edge, args.max_volume)),
                (time_wasm, (dist_index, off, radius_edge, args.max_volume)),
                (time_tetgen, (smesh, setting, args.max_volume)),
            ):
                try:
                    results.append(f(*a, args.runs))
                except Timeout:
                    results.append(({"seconds": math.inf}, None))
            (ours, e1), (wa, e2), (tg, e3) = results
            for e in (e1, e2, e3):
                if e:
                    notes.add(e)
            cmd = f"-q{setting}" + (f"a{args.max_volume:g}" if args.max_volume else "")
            row = (
                f"{name}, {cmd} / radius_edge {radius_edge}"
                + (f", max_volume {args.max_volume:g}" if args.max_volume else ""),
                fmt_time(ours),
                fmt_time(wa),
                fmt_time(tg),
                ratio(ours, tg),
                ratio(wa, tg),
                fmt_rate(ours),
                fmt_rate(wa),
                fmt_rate(tg),
                fmt_q(ours),
                fmt_q(wa),
                fmt_q(tg),
            )
            rows.append(row)
            print(" | ".join(row), file=sys.stderr, flush=True)

    print("| domain, TetGen / crustmesh bound | crustmesh native | crustmesh wasm | TetGen | native / TetGen "
          "| wasm / TetGen | tets/s native | tets/s wasm | tets/s TetGen "
          "| tetrahedra / min dihedral / dihedral angles < 10: native | wasm | TetGen |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    for n in sorted(notes):
        print(f"note: {n}")


if __name__ == "__main__":
    main()
