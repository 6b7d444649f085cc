//! `cargo bench -p crustmesh --bench refine`: Ruppert refinement against Shewchuk's Triangle (the
//! reference) and spade's `refine()`, side by side on the same inputs: a square with holes, a long
//! lake outline with islands, a gear with a keyed bore, and a square cut by a segment at 5 degrees.
//!
//! Table 1: Steiner points and the smallest angle reached at alpha = 20, 30 and 33 degrees for
//! crustmesh with off-centres, with circumcentres, Triangle (`-pq<alpha>`; its off-centres are on
//! by default) and spade (circumcentres, first in first out; angle limits above 30 may not end, so
//! it gets a vertex budget). Table 2: time with an area bound large enough to make ~10^5
//! triangles, where Triangle's millisecond timer is precise enough (its own phase timings, file
//! output excluded: `-V`). Median of several runs.
//!
//! Triangle is found at $TRIANGLE_BIN or .cache/triangle/triangle (`bash scripts/setup.sh
//! --triangle` builds it); without it the Triangle columns say "-". The inputs are also written
//! to target/bench-poly/*.poly for bench/refine.mjs (the npm package's timings).

use crustmesh::formats::triangle::{read_ele, read_node, read_poly, write_poly, NodeFile, PolyFile};
use crustmesh::ruppert::{refine, RefineOptions};
use crustmesh::Pslg;
use spade::{AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation as _};
use std::f64::consts::{PI, TAU};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Rings (closed, each counter-clockwise or not) to a PSLG.
fn rings(rings: &[Vec<[f64; 2]>], holes: Vec<f64>) -> Pslg {
    let mut vertices = Vec::new();
    let mut segments = Vec::new();
    for r in rings {
        let base = (vertices.len() / 2) as u32;
        for (i, p) in r.iter().enumerate() {
            vertices.extend_from_slice(p);
            segments.extend_from_slice(&[base + i as u32, base + ((i + 1) % r.len()) as u32]);
        }
    }
    Pslg::new(vertices, segments).with_holes(holes)
}

fn circle(c: [f64; 2], r: f64, n: usize, phase: f64) -> Vec<[f64; 2]> {
    (0..n).map(|i| phase + TAU * i as f64 / n as f64).map(|t| [c[0] + r * t.cos(), c[1] + r * t.sin()]).collect()
}

/// A 10 x 10 square with a 6 x 6 grid of round holes (32 vertices each).
fn square_with_holes() -> Pslg {
    let mut rs = vec![vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]];
    let mut holes = Vec::new();
    for i in 0..6 {
        for j in 0..6 {
            let c = [1.5 + 1.4 * i as f64, 1.5 + 1.4 * j as f64];
            let r = 0.3 + 0.05 * ((i * 7 + j * 3) % 5) as f64;
            rs.push(circle(c, r, 32, 0.1 * (i + j) as f64));
            holes.extend_from_slice(&c);
        }
    }
    rings(&rs, holes)
}

/// A lake: a star-shaped wiggly outline of 8000 vertices (radius a sum of sines with decaying
/// amplitudes, fixed phases) with three islands.
fn lake() -> Pslg {
    let n = 8000;
    let r = |t: f64| {
        let mut s = 0.0;
        for k in 1..60 {
            let kf = k as f64;
            s += (0.35 / kf.powf(1.1)) * (kf * t + (k * k) as f64 * 0.37).sin();
        }
        10.0 * (1.0 + 0.45 * s)
    };
    let outline: Vec<[f64; 2]> =
        (0..n).map(|i| TAU * i as f64 / n as f64).map(|t| [r(t) * t.cos(), r(t) * t.sin()]).collect();
    let mut rs = vec![outline];
    let mut holes = Vec::new();
    for (k, &(a, d, s)) in [(0.3, 0.35, 0.8), (2.4, 0.3, 0.6), (4.2, 0.4, 1.0)].iter().enumerate() {
        let c = [d * r(a) * f64::cos(a), d * r(a) * f64::sin(a)];
        let island: Vec<[f64; 2]> = (0..200)
            .map(|i| TAU * i as f64 / 200.0)
            .map(|t| {
                let rr = s * (1.0 + 0.2 * (3.0 * t + k as f64).sin() + 0.1 * (7.0 * t).sin());
                [c[0] + rr * t.cos(), c[1] + rr * t.sin()]
            })
            .collect();
        rs.push(island);
        holes.extend_from_slice(&c);
    }
    rings(&rs, holes)
}

/// A gear: 30 trapezoid teeth on radius 8.5 to 10, a round bore of radius 3 with a key slot.
fn gear() -> Pslg {
    let teeth = 30;
    let mut outer = Vec::new();
    for k in 0..teeth {
        let t0 = TAU * k as f64 / teeth as f64;
        let w = TAU / teeth as f64;
        for (dt, r) in [(0.0, 8.5), (0.15 * w, 8.5), (0.3 * w, 10.0), (0.55 * w, 10.0), (0.7 * w, 8.5)] {
            outer.push([r * (t0 + dt).cos(), r * (t0 + dt).sin()]);
        }
    }
    // The bore: a circle from angle a to 2 pi - a, then the key slot (a 1.2 wide, 0.8 deep notch).
    let a = (0.6f64 / 3.0).asin();
    let mut bore: Vec<[f64; 2]> =
        (0..=46).map(|i| a + (TAU - 2.0 * a) * i as f64 / 46.0).map(|t| [3.0 * t.cos(), 3.0 * t.sin()]).collect();
    bore.push([3.0 * a.cos() + 0.8, -0.6]);
    bore.push([3.0 * a.cos() + 0.8, 0.6]);
    rings(&[outer, bore], vec![0.0, 0.0])
}

/// A 20 x 20 square cut by a segment from a corner at 5 degrees to the bottom side: a sharp input
/// angle inside the domain.
fn sharp() -> Pslg {
    let h = 20.0 * (5.0 * PI / 180.0).tan();
    Pslg::new(vec![0.0, 0.0, 20.0, 0.0, 20.0, h, 20.0, 20.0, 0.0, 20.0], vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 0, 0, 2])
}

/// A thin strip, 10 x 0.01.
fn strip() -> Pslg {
    Pslg::new(vec![0.0, 0.0, 10.0, 0.0, 10.0, 0.01, 0.0, 0.01], vec![0, 1, 1, 2, 2, 3, 3, 0])
}

/// Triangle's own example `la.poly`, from its distribution next to the binary (if there).
fn la(bin: Option<&Path>) -> Option<Pslg> {
    let path = bin?.parent()?.join("triangle-20200424/triangle/data/la.poly");
    Some(read_poly(&std::fs::read_to_string(path).ok()?, None).ok()?.pslg())
}

/// The triangles below `alpha` degrees of a mesh.
fn count_below(vertices: &[f64], triangles: &[u32], alpha: f64) -> usize {
    let p = |v: u32| [vertices[2 * v as usize], vertices[2 * v as usize + 1]];
    triangles.chunks_exact(3).filter(|t| crustmesh::mesh::min_angle(p(t[0]), p(t[1]), p(t[2])) < alpha).count()
}

/// Triangle's triangles below `alpha` with `-pq<alpha>` (its output files read back).
fn triangle_below(bin: &Path, poly: &Path, alpha: f64) -> Option<usize> {
    Command::new(bin).arg(format!("-pq{alpha}Q")).arg(poly).status().ok()?.success().then_some(())?;
    // Triangle writes <name>.1.node beside <name>.poly (names may hold other dots).
    let stem = poly.to_str()?.strip_suffix(".poly")?;
    let node = read_node(&std::fs::read_to_string(format!("{stem}.1.node")).ok()?).ok()?;
    let ele = read_ele(&std::fs::read_to_string(format!("{stem}.1.ele")).ok()?, node.first_index, node.len()).ok()?;
    Some(count_below(&node.coords, &ele.triangles, alpha))
}

fn triangle_bin() -> Option<PathBuf> {
    let path = std::env::var_os("TRIANGLE_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../.cache/triangle/triangle"));
    path.is_file().then_some(path)
}

/// Triangle's result: Steiner points, smallest angle, milliseconds in its meshing phases.
struct TriangleRun {
    steiner: usize,
    min_angle: f64,
    ms: f64,
}

fn run_triangle(bin: &Path, poly: &Path, switches: &str, input_vertices: usize) -> Option<TriangleRun> {
    let out = Command::new(bin).arg(format!("-{switches}VNEP")).arg(poly).output().ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    let field = |name: &str| -> Option<f64> {
        let line = text.lines().find(|l| l.trim_start().starts_with(name))?;
        line.split(name).nth(1)?.split_whitespace().next()?.parse().ok()
    };
    let ms = ["Delaunay milliseconds:", "Segment milliseconds:", "Hole milliseconds:", "Quality milliseconds:"]
        .iter()
        .filter_map(|n| field(n))
        .sum();
    Some(TriangleRun {
        steiner: field("Mesh vertices:")? as usize - input_vertices,
        min_angle: field("Smallest angle:")?,
        ms,
    })
}

/// spade's refine on the same PSLG: Steiner points, smallest angle of the kept faces, completion.
fn run_spade(p: &Pslg, alpha: f64, max_area: Option<f64>) -> (usize, f64, bool) {
    let points: Vec<Point2<f64>> = p.vertices.chunks_exact(2).map(|c| Point2::new(c[0], c[1])).collect();
    let edges: Vec<[usize; 2]> = p.segments.chunks_exact(2).map(|s| [s[0] as usize, s[1] as usize]).collect();
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(points, edges).unwrap();
    let n0 = cdt.num_vertices();
    let mut params = RefinementParameters::<f64>::new()
        .exclude_outer_faces(true)
        .keep_constraint_edges()
        .with_angle_limit(AngleLimit::from_deg(alpha))
        .with_max_additional_vertices(2_000_000);
    if let Some(a) = max_area {
        params = params.with_max_allowed_area(a);
    }
    let result = cdt.refine(params);
    let excluded: std::collections::HashSet<_> = result.excluded_faces.iter().copied().collect();
    let mut min = 180.0f64;
    for f in cdt.inner_faces() {
        if excluded.contains(&f.fix()) {
            continue;
        }
        let [a, b, c] = f.vertices().map(|v| [v.position().x, v.position().y]);
        min = min.min(crustmesh::mesh::min_angle(a, b, c));
    }
    (cdt.num_vertices() - n0, min, result.refinement_complete)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn ms<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let r = f();
    (r, t.elapsed().as_secs_f64() * 1e3)
}

fn main() {
    let mut inputs: Vec<(&str, Pslg)> = vec![
        ("square with holes", square_with_holes()),
        ("lake", lake()),
        ("gear", gear()),
        ("5-degree cut", sharp()),
        ("strip 10 x 0.01", strip()),
    ];
    if let Some(p) = la(triangle_bin().as_deref()) {
        inputs.push(("la.poly", p));
    }
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/bench-poly");
    std::fs::create_dir_all(&dir).unwrap();
    let mut files = Vec::new();
    for (name, p) in &inputs {
        let file = PolyFile {
            nodes: NodeFile { coords: p.vertices.clone(), first_index: 0, ..Default::default() },
            segments: p.segments.clone(),
            holes: p.holes.clone(),
            ..Default::default()
        };
        // Dots become dashes: Triangle reads a name ending in .N as an iteration number.
        let path = dir.join(format!("{}.poly", name.replace([' ', '.'], "-")));
        std::fs::write(&path, write_poly(&file)).unwrap();
        files.push(path);
    }
    let triangle = triangle_bin();
    if triangle.is_none() {
        println!("(Triangle not found: run `bash scripts/setup.sh --triangle`, or set TRIANGLE_BIN)");
    }
    let dash = || "-".to_string();

    println!("### Steiner points and the smallest angle reached\n");
    println!("| input (vertices) | alpha | crustmesh, off-centres | crustmesh, circumcentres | Triangle | spade refine() | off-centres / circumcentres | crustmesh / Triangle | below the bound, crustmesh / Triangle |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for ((name, p), file) in inputs.iter().zip(&files) {
        let n = p.vertex_count();
        for alpha in [20.0, 30.0, 33.0] {
            let off = refine(p, &RefineOptions { min_angle: alpha, ..Default::default() }).unwrap();
            let circ =
                refine(p, &RefineOptions { min_angle: alpha, off_centers: false, ..Default::default() }).unwrap();
            let tri = triangle.as_ref().and_then(|b| run_triangle(b, file, &format!("pq{alpha}"), n));
            let sp = if alpha <= 30.0 { Some(run_spade(p, alpha, None)) } else { None };
            let cell = |m: &crustmesh::Mesh2D| {
                format!(
                    "{} ({:.1}{})",
                    m.stats.steiner_points,
                    m.stats.min_angle,
                    if m.stats.complete { "" } else { ", budget" }
                )
            };
            let below = tri.as_ref().and_then(|_| triangle_below(triangle.as_deref()?, file, alpha));
            println!(
                "| {name} ({n}) | {alpha} | {} | {} | {} | {} | {:.2} | {} | {} / {} |",
                cell(&off),
                cell(&circ),
                tri.as_ref().map_or_else(dash, |t| format!("{} ({:.1})", t.steiner, t.min_angle)),
                sp.map_or_else(
                    || "(no end above 30)".to_string(),
                    |s| format!("{} ({:.1}{})", s.0, s.1, if s.2 { "" } else { ", budget" })
                ),
                off.stats.steiner_points as f64 / circ.stats.steiner_points.max(1) as f64,
                tri.as_ref()
                    .map_or_else(dash, |t| format!("{:.2}", off.stats.steiner_points as f64 / t.steiner.max(1) as f64)),
                count_below(&off.vertices, &off.triangles, alpha),
                below.map_or_else(dash, |b| b.to_string()),
            );
        }
    }

    println!("\n### Time with an area bound (alpha 30, ~10^5 triangles)\n");
    println!("| input | max area | crustmesh (ms) | triangles | Triangle (ms) | triangles | spade refine() (ms) | crustmesh / Triangle |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for ((name, p), file) in inputs.iter().zip(&files) {
        let domain = refine(p, &RefineOptions { min_angle: 0.0, ..Default::default() }).unwrap().area();
        let max_area = domain / 50_000.0;
        let runs = 5;
        let (mut ours, mut theirs, mut spade_t) = (Vec::new(), Vec::new(), Vec::new());
        let (mut our_tris, mut their_tris) = (0, 0);
        for _ in 0..runs {
            let (m, t) = ms(|| refine(p, &RefineOptions { min_angle: 30.0, max_area, ..Default::default() }).unwrap());
            our_tris = m.triangles.len() / 3;
            ours.push(t);
            if let Some(b) = &triangle {
                if let Some(r) = run_triangle(b, file, &format!("pq30a{max_area:.10}"), p.vertex_count()) {
                    theirs.push(r.ms);
                    their_tris = 2 * (r.steiner + p.vertex_count()); // approximately; replaced below
                }
            }
            let (_, t) = ms(|| run_spade(p, 30.0, Some(max_area)));
            spade_t.push(t);
        }
        if let Some(b) = &triangle {
            let out = Command::new(b).arg(format!("-pq30a{max_area:.10}VNEP")).arg(file).output().unwrap();
            let text = String::from_utf8_lossy(&out.stdout);
            if let Some(l) = text.lines().find(|l| l.trim_start().starts_with("Mesh triangles:")) {
                their_tris = l.split(':').nth(1).and_then(|v| v.trim().parse().ok()).unwrap_or(their_tris);
            }
        }
        let o = median(ours);
        let t = if theirs.is_empty() { None } else { Some(median(theirs)) };
        println!(
            "| {name} | {max_area:.3e} | {o:.1} | {our_tris} | {} | {} | {:.1} | {} |",
            t.map_or_else(dash, |t| format!("{t:.0}")),
            if t.is_some() { their_tris.to_string() } else { dash() },
            median(spade_t),
            t.map_or_else(dash, |t| format!("{:.2}", o / t.max(1.0))),
        );
    }
}
