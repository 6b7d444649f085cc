//! Mesh optimisation: Lloyd (CVT), ODT, alternation with refinement, quality statistics, on random
//! domains and on a fixed suite of PSLGs, each output checked with the exact mesh checker.

mod common;

use common::domains::random_domain;
use common::Rng;
use crustmesh::check::check_mesh;
use crustmesh::lloyd::{cvt_cells, lloyd};
use crustmesh::mesh::angles;
use crustmesh::odt::{odt, odt_energy};
use crustmesh::optimize::{optimize, OptimizeOptions, Phase, Smoothing};
use crustmesh::quality::quality;
use crustmesh::ruppert::{refine, Encroachment, RefineOptions};
use crustmesh::smoothing::{Boundary, Density, SmoothOptions};
use crustmesh::{Mesh2D, Pslg};
use std::cell::Cell;
use std::f64::consts::TAU;
use std::rc::Rc;

fn circle(n: usize, r: f64, c: [f64; 2], clockwise: bool) -> Vec<f64> {
    (0..n)
        .flat_map(|i| {
            let t = TAU * i as f64 / n as f64 * if clockwise { -1.0 } else { 1.0 };
            [c[0] + r * t.cos(), c[1] + r * t.sin()]
        })
        .collect()
}

/// The fixed suite: a square, an L, an annulus, a notched rectangle with a triangular hole.
fn suite() -> Vec<(&'static str, Pslg)> {
    let mut annulus = circle(48, 0.5, [0.5, 0.5], false);
    annulus.extend(circle(16, 0.15, [0.5, 0.5], true));
    let mut notch = vec![0.0, 0.0, 1.2, 0.0, 1.2, 0.8, 0.7, 0.8, 0.6, 0.45, 0.5, 0.8, 0.0, 0.8];
    notch.extend([0.2, 0.2, 0.2, 0.4, 0.4, 0.3]);
    vec![
        ("square", Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], &[]).unwrap()),
        ("L", Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 1.0, 0.5, 0.5, 0.5, 0.5, 1.0, 0.0, 1.0], &[]).unwrap()),
        ("annulus", Pslg::polygon(&annulus, &[48]).unwrap()),
        ("notch", Pslg::polygon(&notch, &[7]).unwrap()),
    ]
}

fn suite_mesh(pslg: &Pslg) -> Mesh2D {
    let o =
        RefineOptions { min_angle: 28.0, max_area: 0.001, encroachment: Encroachment::Circle, ..Default::default() };
    refine(pslg, &o).unwrap()
}

fn random_mesh(rng: &mut Rng) -> (Pslg, Mesh2D) {
    let d = random_domain(rng);
    let o = RefineOptions { min_angle: 25.0, max_area: d.area() / 300.0, ..Default::default() };
    let mesh = refine(&d.pslg, &o).unwrap();
    (d.pslg, mesh)
}

/// Checks the smoothed mesh against its PSLG, and that it kept the input's vertex ids, segments and
/// area.
fn assert_valid(name: &str, pslg: &Pslg, before: &Mesh2D, after: &Mesh2D) {
    check_mesh(&pslg.validated().unwrap(), after).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(after.vertices.len(), before.vertices.len(), "{name}: vertex count");
    assert_eq!(after.segments, before.segments, "{name}: segments");
    assert_eq!(after.len(), after.triangle_attributes.len(), "{name}: attributes");
    let (a, b) = (before.area(), after.area());
    assert!((a - b).abs() <= 1e-9 * a, "{name}: area {b} vs {a}");
}

#[test]
fn lloyd_lowers_the_cvt_energy_at_every_iteration_on_random_domains() {
    let mut rng = Rng(0x11d);
    for case in 0..6 {
        let (pslg, mesh) = random_mesh(&mut rng);
        for keep in [true, false] {
            let o = SmoothOptions {
                iterations: 30,
                tolerance: 0.0,
                density: Density::Uniform,
                keep_angle_range: keep,
                ..Default::default()
            };
            let (smooth, h) = lloyd(&mesh, &o).unwrap();
            assert_valid(&format!("case {case}"), &pslg, &mesh, &smooth);
            assert!(h.iterations > 0 && h.energy.len() == h.iterations + 1, "case {case}: {h:?}");
            for (k, w) in h.energy.windows(2).enumerate() {
                assert!(
                    w[1] <= w[0] * (1.0 + 1e-12),
                    "case {case} (guard {keep}): energy rose at {k}: {} -> {}",
                    w[0],
                    w[1]
                );
            }
            assert!(h.energy.last().unwrap() < &h.energy[0], "case {case}: no progress");
        }
    }
}

#[test]
fn interior_vertices_converge_to_their_cell_centroids() {
    let mut rng = Rng(0xc0de);
    for case in 0..3 {
        let (_, mesh) = random_mesh(&mut rng);
        let offset = |m: &Mesh2D| {
            let cells = cvt_cells(m, Density::Uniform).unwrap();
            let on_segment: std::collections::HashSet<u32> = m.segments.iter().copied().collect();
            let (mut sum, mut count) = (0.0, 0);
            for (v, c) in cells.iter().enumerate() {
                if c.area > 0.0 && !on_segment.contains(&(v as u32)) {
                    let p = m.vertex(v as u32);
                    sum += (p[0] - c.centroid[0]).hypot(p[1] - c.centroid[1]);
                    count += 1;
                }
            }
            sum / count as f64
        };
        let o = SmoothOptions {
            iterations: 150,
            tolerance: 0.0,
            density: Density::Uniform,
            keep_angle_range: false,
            ..Default::default()
        };
        let (smooth, _) = lloyd(&mesh, &o).unwrap();
        let (before, after) = (offset(&mesh), offset(&smooth));
        assert!(after < 0.2 * before, "case {case}: mean centroid offset {before} -> {after}");
    }
}

#[test]
fn the_cells_partition_the_domain() {
    let mut rng = Rng(0xce11);
    for case in 0..4 {
        let d = random_domain(&mut rng);
        let o = RefineOptions {
            min_angle: 25.0,
            max_area: d.area() / 200.0,
            encroachment: Encroachment::Circle,
            ..Default::default()
        };
        let mesh = refine(&d.pslg, &o).unwrap();
        let cells = cvt_cells(&mesh, Density::Uniform).unwrap();
        let total: f64 = cells.iter().map(|c| c.area).sum();
        assert!((total - d.area()).abs() < 1e-9 * d.area(), "case {case}: cells cover {total} of {}", d.area());
        for c in &cells {
            for piece in &c.pieces {
                let centroid = piece.iter().fold([0.0, 0.0], |s, p| [s[0] + p[0], s[1] + p[1]]);
                let centroid = [centroid[0] / piece.len() as f64, centroid[1] / piece.len() as f64];
                assert!(d.inside(centroid), "case {case}: a piece of a cell outside the domain");
            }
        }
    }
}

#[test]
fn sliding_boundary_vertices_stay_on_their_segments() {
    let mut rng = Rng(0x51de);
    for case in 0..4 {
        let (pslg, mesh) = random_mesh(&mut rng);
        let inputs = mesh.vertices.len() / 2 - mesh.stats.steiner_points;
        for (name, f) in [("lloyd", lloyd as fn(&Mesh2D, &SmoothOptions) -> _), ("odt", odt)] {
            let o = SmoothOptions { iterations: 20, boundary: Boundary::Slide, ..Default::default() };
            let (smooth, _) = f(&mesh, &o).unwrap();
            assert_valid(&format!("{name} {case}"), &pslg, &mesh, &smooth);
            // Input vertices never move; split points stay on their input segment.
            assert_eq!(smooth.vertices[..2 * inputs], mesh.vertices[..2 * inputs], "{name} {case}: a corner moved");
            let mut moved = 0;
            for (s, e) in smooth.segments.chunks_exact(2).enumerate() {
                let src = smooth.segment_sources[s] as usize;
                let (a, b) = (pslg.segments[2 * src] as usize, pslg.segments[2 * src + 1] as usize);
                let (pa, pb) = (
                    [pslg.vertices[2 * a], pslg.vertices[2 * a + 1]],
                    [pslg.vertices[2 * b], pslg.vertices[2 * b + 1]],
                );
                let len = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
                for &v in e {
                    let p = smooth.vertex(v);
                    let cross = (pb[0] - pa[0]) * (p[1] - pa[1]) - (pb[1] - pa[1]) * (p[0] - pa[0]);
                    assert!(
                        cross.abs() / len <= 1e-12 * len,
                        "{name} {case}: vertex {v} left its segment by {}",
                        cross / len
                    );
                    let t = ((p[0] - pa[0]) * (pb[0] - pa[0]) + (p[1] - pa[1]) * (pb[1] - pa[1])) / (len * len);
                    assert!((-1e-12..=1.0 + 1e-12).contains(&t), "{name} {case}: vertex {v} beyond its segment");
                    moved += usize::from(p != mesh.vertex(v));
                }
            }
            assert!(moved > 0, "{name} {case}: no boundary vertex slid");
        }
    }
}

#[test]
fn smoothing_keeps_the_smallest_angle_and_lowers_the_largest_on_the_suite() {
    for (name, pslg) in suite() {
        let mesh = suite_mesh(&pslg);
        for (smoother, f) in [("lloyd", lloyd as fn(&Mesh2D, &SmoothOptions) -> _), ("odt", odt)] {
            let (smooth, h) = f(&mesh, &SmoothOptions { iterations: 100, ..Default::default() }).unwrap();
            assert_valid(&format!("{name} {smoother}"), &pslg, &mesh, &smooth);
            let (lo, hi) = (mesh.stats.min_angle, mesh.stats.max_angle);
            let (lo2, hi2) = (smooth.stats.min_angle, smooth.stats.max_angle);
            assert!(lo2 >= lo, "{name} {smoother}: smallest angle {lo} -> {lo2}");
            // Lowered by 8.0 to 14.4 degrees on the square, the L and the annulus; the exact figure
            // moves with the refined mesh.
            if name == "notch" {
                // Its widest triangle (118.5 degrees, in the interior) barely moves: 118.0 (Lloyd)
                // and 118.1 (ODT); the largest angle still never rises.
                assert!(hi2 < hi, "{name} {smoother}: largest angle {hi} -> {hi2}");
            } else {
                assert!(hi2 <= hi - 4.0, "{name} {smoother}: largest angle {hi} -> {hi2}");
            }
            // The history agrees with the mesh, and its range never widens.
            assert!(
                (h.min_angle.last().unwrap() - lo2).abs() < 1e-9 && (h.max_angle.last().unwrap() - hi2).abs() < 1e-9
            );
            assert!(h.min_angle.iter().all(|&x| x >= lo - 1e-9) && h.max_angle.iter().all(|&x| x <= hi + 1e-9));
        }
    }
}

#[test]
fn odt_lowers_its_energy_on_the_suite() {
    for (name, pslg) in suite() {
        let mesh = suite_mesh(&pslg);
        let (smooth, h) = odt(&mesh, &SmoothOptions { iterations: 50, ..Default::default() }).unwrap();
        assert!((h.energy[0] - odt_energy(&mesh)).abs() <= 1e-12 * h.energy[0], "{name}: energy of the input");
        assert!((h.energy.last().unwrap() - odt_energy(&smooth)).abs() <= 1e-12 * h.energy[0], "{name}: final energy");
        assert!(
            odt_energy(&smooth) < 0.995 * odt_energy(&mesh),
            "{name}: {} -> {}",
            h.energy[0],
            h.energy.last().unwrap()
        );
    }
}

#[test]
fn alternating_refinement_and_smoothing_meets_the_bounds() {
    for (name, pslg) in suite() {
        for smoothing in [Smoothing::Lloyd, Smoothing::Odt] {
            let options = OptimizeOptions {
                refine: RefineOptions { min_angle: 30.0, max_area: 0.002, ..Default::default() },
                smoothing,
                steps: 10,
                rounds: 4,
                smooth: SmoothOptions { keep_angle_range: false, ..Default::default() },
            };
            let (mesh, phases) = optimize(&pslg, &options).unwrap();
            check_mesh(&pslg.validated().unwrap(), &mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(
                mesh.stats.complete && mesh.stats.min_angle >= 30.0,
                "{name} {smoothing:?}: {}",
                mesh.stats.min_angle
            );
            let q = quality(&mesh, Some(&|_, _| 0.002));
            assert!(q.size.unwrap().max <= 1.0 + 1e-12, "{name}: a triangle above the area bound");
            assert_eq!(phases[0].phase, Phase::Refine);
            assert!(phases.iter().any(|p| p.phase == Phase::Smooth), "{name}: no smoothing");
            assert_eq!(phases.last().unwrap().phase, Phase::Refine, "{name}: must end with a refinement");
            let last = phases.last().unwrap();
            assert_eq!((last.triangles, last.min_angle), (mesh.len(), mesh.stats.min_angle));
            for p in &phases {
                assert_eq!(p.angle_histogram.iter().map(|&c| c as usize).sum::<usize>(), 3 * p.triangles);
            }
        }
    }
}

#[test]
fn quality_agrees_with_a_direct_computation() {
    let (_, mesh) = random_mesh(&mut Rng(0x9a));
    let q = quality(&mesh, Some(&|_, _| 0.5));
    assert_eq!(q.triangles, mesh.len());
    assert_eq!(q.angle_histogram.iter().map(|&c| c as usize).sum::<usize>(), 3 * mesh.len());
    let mut worst = (f64::INFINITY, 0.0f64);
    let mut ratio = 0.0f64;
    for t in mesh.triangles.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| mesh.vertex(t[k]));
        let g = angles(a, b, c);
        let lo = g[0].min(g[1]).min(g[2]);
        worst = (worst.0.min(lo), worst.1.max(g[0].max(g[1]).max(g[2])));
        ratio = ratio.max(1.0 / (2.0 * lo.to_radians().sin()));
    }
    assert!((q.min_angle - worst.0).abs() < 1e-9 && (q.max_angle - worst.1).abs() < 1e-9);
    // The radius-edge ratio is 1 / (2 sin theta_min) (law of sines).
    assert!((q.radius_edge.max - ratio).abs() < 1e-9 * ratio, "{} vs {ratio}", q.radius_edge.max);
    assert!(q.radius_edge.min >= 1.0 / 3f64.sqrt() - 1e-12);
    let total: f64 = mesh.area();
    assert!((q.area.mean * q.triangles as f64 - total).abs() < 1e-9 * total);
    assert!((q.size.unwrap().mean - q.area.mean / 0.5).abs() < 1e-12);
}

#[test]
fn a_time_limit_stops_the_run_and_says_so() {
    let (_, mesh) = random_mesh(&mut Rng(7));
    let now = Rc::new(Cell::new(0.0));
    let clock = now.clone();
    let o = SmoothOptions {
        iterations: 1000,
        tolerance: 0.0,
        time_limit_ms: 5.0,
        clock: Some(Rc::new(move || {
            clock.set(clock.get() + 1.0);
            clock.get()
        })),
        ..Default::default()
    };
    let (_, h) = lloyd(&mesh, &o).unwrap();
    assert!(!h.complete && h.iterations < 10, "{h:?}");
    let (_, h) = lloyd(&mesh, &SmoothOptions { iterations: 3, tolerance: 0.0, ..Default::default() }).unwrap();
    assert!(h.complete && h.iterations <= 3);
    assert!(now.get() > 0.0);
}

#[test]
fn bad_meshes_and_options_are_errors() {
    let square = vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    let flipped = Mesh2D::from_parts(square.clone(), vec![0, 2, 1, 0, 3, 2], vec![]);
    assert!(flipped.unwrap_err().to_string().contains("triangle 0"));
    let missing = Mesh2D::from_parts(square.clone(), vec![0, 1, 7], vec![]);
    assert!(missing.unwrap_err().to_string().contains("triangles"));
    let not_an_edge = Mesh2D::from_parts(square.clone(), vec![0, 1, 2, 0, 2, 3], vec![1, 3]);
    assert!(not_an_edge.unwrap_err().to_string().contains("segment 0"));
    let mut nan = square.clone();
    nan[3] = f64::NAN;
    assert!(Mesh2D::from_parts(nan, vec![0, 1, 2], vec![]).unwrap_err().to_string().contains("vertices"));
    let mesh = Mesh2D::from_parts(square, vec![0, 1, 2, 0, 2, 3], vec![]).unwrap();
    let e = lloyd(&mesh, &SmoothOptions { tolerance: f64::NAN, ..Default::default() }).unwrap_err();
    assert!(e.to_string().contains("tolerance"), "{e}");
    let e = odt(&mesh, &SmoothOptions { time_limit_ms: -1.0, ..Default::default() }).unwrap_err();
    assert!(e.to_string().contains("timeLimit"), "{e}");
    // A mesh given as arrays: its boundary edges are kept, nothing breaks.
    let (smooth, _) = lloyd(&mesh, &SmoothOptions::default()).unwrap();
    assert_eq!(smooth.vertices, mesh.vertices);
    assert!((smooth.area() - 1.0).abs() < 1e-15);
}

#[test]
fn the_angle_guard_does_not_freeze_a_coarse_mesh() {
    // A coarse annulus (about 340 triangles): long chains of dependent moves once made the guard
    // give up and move nothing at all.
    let (_, annulus) = suite().swap_remove(2);
    let o =
        RefineOptions { min_angle: 25.0, max_area: 0.004, encroachment: Encroachment::Circle, ..Default::default() };
    let mesh = refine(&annulus, &o).unwrap();
    let (smooth, h) = lloyd(&mesh, &SmoothOptions { iterations: 100, ..Default::default() }).unwrap();
    assert!(h.iterations >= 50, "{} iterations", h.iterations);
    assert!(smooth.stats.min_angle >= mesh.stats.min_angle);
    assert!(
        smooth.stats.max_angle <= mesh.stats.max_angle - 5.0,
        "{} -> {}",
        mesh.stats.max_angle,
        smooth.stats.max_angle
    );
}

/// FNV-1a (64 bits) of a byte stream: the fixture's fingerprint of an array (tests/optimize.test.mjs
/// computes the same over the package's arrays).
fn fnv1a(bytes: impl IntoIterator<Item = u8>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn json_f64s(a: &[f64]) -> String {
    // `{:?}` is the shortest decimal that reads back to the same double (JSON.parse included).
    format!("[{}]", a.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(","))
}

fn json_u32s(a: &[u32]) -> String {
    format!("[{}]", a.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(","))
}

const SMOOTHING_FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/smoothing-native.json");

/// Native Lloyd and ODT, the reference the npm package is held to: the fixture holds an input mesh
/// (the notch with its hole, refined at 28 degrees) and, for each run, the fingerprints of the
/// native output's vertices (f64 bits) and triangles (counter-clockwise, y up) and its energies and
/// angles; `tests/optimize.test.mjs` runs the package's `lloyd` and `odt` (wasm) on the same input
/// and compares. This test fails when the native results no longer match the fixture;
/// `CRUSTMESH_WRITE_FIXTURES=1` writes it again (then the package must match the new one).
#[test]
fn native_smoothing_matches_the_fixture_the_package_is_compared_with() {
    let (_, pslg) = suite().into_iter().find(|(name, _)| *name == "notch").unwrap();
    let o = RefineOptions { min_angle: 28.0, max_area: 0.01, encroachment: Encroachment::Circle, ..Default::default() };
    let mesh = refine(&pslg, &o).unwrap();
    let mut runs = Vec::new();
    for (smoother, f) in [("lloyd", lloyd as fn(&Mesh2D, &SmoothOptions) -> _), ("odt", odt)] {
        for (boundary, js_boundary) in [(Boundary::Fixed, "fixed"), (Boundary::Slide, "slide")] {
            for (density, js_density) in [(Density::MeshSize, "meshSize"), (Density::Uniform, "uniform")] {
                if smoother == "odt" && density == Density::Uniform {
                    continue; // ODT has no density
                }
                let options = SmoothOptions { iterations: 15, tolerance: 0.0, boundary, density, ..Default::default() };
                let (m, h) = f(&mesh, &options).unwrap();
                assert_valid(&format!("{smoother} {js_boundary} {js_density}"), &pslg, &mesh, &m);
                assert_ne!(m.vertices, mesh.vertices, "{smoother}: something moved");
                runs.push(format!(
                    "    {{\"smoother\": \"{smoother}\", \"options\": {{\"iterations\": 15, \"tolerance\": 0, \
                     \"boundary\": \"{js_boundary}\", \"density\": \"{js_density}\"}},\n     \"vertexCount\": {}, \
                     \"triangleCount\": {}, \"vertices\": \"{}\", \"triangles\": \"{}\",\n     \"energy\": {},\n     \
                     \"minAngle\": {:?}, \"maxAngle\": {:?}}}",
                    m.vertices.len() / 2,
                    m.triangles.len() / 3,
                    fnv1a(m.vertices.iter().flat_map(|x| x.to_le_bytes())),
                    fnv1a(m.triangles.iter().flat_map(|x| x.to_le_bytes())),
                    json_f64s(&h.energy),
                    m.stats.min_angle,
                    m.stats.max_angle,
                ));
            }
        }
    }
    let fixture = format!(
        "{{\n  \"about\": \"native Lloyd and ODT (crates/crustmesh/tests/optimize.rs), compared with the package's in \
         tests/optimize.test.mjs; vertices and triangles are FNV-1a 64 of the little-endian bytes (f64 bits; u32 ids, \
         triangles counter-clockwise with y up)\",\n  \"input\": {{\n    \"vertices\": {},\n    \"triangles\": {},\n    \
         \"segments\": {},\n    \"segmentSources\": {}\n  }},\n  \"runs\": [\n{}\n  ]\n}}\n",
        json_f64s(&mesh.vertices),
        json_u32s(&mesh.triangles),
        json_u32s(&mesh.segments),
        json_u32s(&mesh.segment_sources),
        runs.join(",\n")
    );
    if std::env::var_os("CRUSTMESH_WRITE_FIXTURES").is_some() {
        std::fs::write(SMOOTHING_FIXTURE, &fixture).unwrap();
    }
    let stored = std::fs::read_to_string(SMOOTHING_FIXTURE).unwrap_or_default();
    assert!(
        stored == fixture,
        "{SMOOTHING_FIXTURE} does not hold the native results (CRUSTMESH_WRITE_FIXTURES=1 writes them)"
    );
}
