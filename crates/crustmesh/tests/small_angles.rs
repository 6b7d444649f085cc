//! Small input angles: Triangle's rule for the skinny triangles left unrefined (its `testtriangle`;
//! Miller, Pav and Walkington), checked exactly on a generated family of PSLGs with small angles,
//! and the number of triangles left below the bound compared with Triangle's on the same files.
//!
//! Every triangle below the bound must be in `stats.unfixed` as `SmallInputAngle`, and its corner
//! must be true: the triangle's shortest edge joins two split points (not input vertices), one on
//! each of the corner's two input segments, which share the corner's apex as an endpoint, at
//! squared distances from the apex within 0.1% of each other.
//!
//! Triangle (`.cache/triangle/triangle`, built by `bash scripts/setup.sh --triangle`, or
//! `$TRIANGLE_BIN`) meshes the same `.poly` files with `-pq<alpha>`; crustmesh must leave at most
//! Triangle's number of triangles below the bound over the family, and at most Triangle's plus two
//! on each input. Without Triangle the comparison is skipped (and says so) unless
//! `CRUSTMESH_REQUIRE_TRIANGLE` is set, as `npm test` sets it.

mod common;

use common::Rng;
use crustmesh::check::check_mesh;
use crustmesh::formats::triangle::{read_ele, read_node, write_poly, NodeFile, PolyFile};
use crustmesh::mesh::{min_angle, Unfixed};
use crustmesh::ruppert::{refine, RefineOptions};
use crustmesh::{Mesh2D, Pslg};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A 10 x 10 square cut from its corner (0, 0) by one segment at `deg` degrees above the bottom
/// edge: a wedge of `deg` degrees.
fn wedge(deg: f64) -> Pslg {
    let h = 10.0 * (deg * PI / 180.0).tan();
    Pslg::new(vec![0.0, 0.0, 10.0, 0.0, 10.0, h, 10.0, 10.0, 0.0, 10.0], vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 0, 0, 2])
}

/// A fan of segments from the corner (0, 0) of a 10 x 10 square, the gaps between them drawn from
/// 3..15 degrees; each segment ends on the square's boundary.
fn fan(rng: &mut Rng) -> Pslg {
    let mut angles = Vec::new();
    let mut a = 0.0;
    loop {
        a += 3.0 + 12.0 * rng.next_f64();
        if a > 87.0 {
            break;
        }
        angles.push(a);
    }
    // Boundary vertices in counter-clockwise order: the bottom edge's end, points on the right
    // edge, the top-right corner, points on the top edge, the top-left corner.
    let mut right = Vec::new();
    let mut top = Vec::new();
    for &a in &angles {
        let t = (a * PI / 180.0).tan();
        if t <= 1.0 {
            right.push([10.0, 10.0 * t]);
        } else {
            top.push([10.0 / t, 10.0]);
        }
    }
    let mut vertices = vec![[0.0, 0.0], [10.0, 0.0]];
    let mut rays = Vec::new();
    for p in right {
        rays.push(vertices.len() as u32);
        vertices.push(p);
    }
    if vertices.last() != Some(&[10.0, 10.0]) {
        vertices.push([10.0, 10.0]);
    }
    for p in top {
        if p != [10.0, 10.0] {
            rays.push(vertices.len() as u32);
            vertices.push(p);
        }
    }
    vertices.push([0.0, 10.0]);
    let n = vertices.len() as u32;
    let mut segments: Vec<u32> = (0..n).flat_map(|i| [i, (i + 1) % n]).collect();
    for r in rays {
        segments.extend_from_slice(&[0, r]);
    }
    Pslg::new(vertices.into_iter().flatten().collect(), segments)
}

/// A star polygon with `spikes` acute spikes (tip angles of 4..20 degrees) between blunt valleys.
fn spiky(rng: &mut Rng, spikes: usize) -> Pslg {
    let mut ring = Vec::new();
    for k in 0..spikes {
        let t = 2.0 * PI * k as f64 / spikes as f64;
        let valley = t + PI / spikes as f64;
        let (r_tip, r_valley) = (10.0, 4.0 + 2.0 * rng.next_f64());
        // The tip's half-angle sets the spike's width at the valley radius.
        let half = (2.0 + 8.0 * rng.next_f64()) * PI / 180.0;
        let w = (r_tip - r_valley) * half.tan() / r_valley;
        ring.push([r_valley * (t - w).cos(), r_valley * (t - w).sin()]);
        ring.push([r_tip * t.cos(), r_tip * t.sin()]);
        ring.push([r_valley * (t + w).cos(), r_valley * (t + w).sin()]);
        ring.push([r_valley * valley.cos(), r_valley * valley.sin()]);
    }
    let n = ring.len() as u32;
    Pslg::new(ring.into_iter().flatten().collect(), (0..n).flat_map(|i| [i, (i + 1) % n]).collect())
}

/// A wedge of `deg` degrees with a square hole near its apex, inside the wedge.
fn wedge_with_hole(deg: f64) -> Pslg {
    let mut p = wedge(deg);
    let (x, s) = (4.0, 0.15);
    let y = 0.5 * x * (deg * PI / 180.0).tan();
    let n = (p.vertices.len() / 2) as u32;
    p.vertices.extend_from_slice(&[x - s, y - s / 4.0, x + s, y - s / 4.0, x + s, y + s / 4.0, x - s, y + s / 4.0]);
    p.segments.extend_from_slice(&[n, n + 1, n + 1, n + 2, n + 2, n + 3, n + 3, n]);
    p.holes = vec![x, y];
    p
}

fn family() -> Vec<(String, Pslg)> {
    let mut out = Vec::new();
    for deg in [3.0, 6.0, 10.0, 15.0] {
        out.push((format!("wedge-{deg}"), wedge(deg)));
    }
    for deg in [6.0, 12.0] {
        out.push((format!("wedge-{deg}-hole"), wedge_with_hole(deg)));
    }
    let mut rng = Rng(0x5eed_a11e);
    for k in 0..3 {
        out.push((format!("fan-{k}"), fan(&mut rng)));
    }
    for (k, spikes) in [5, 8, 11].into_iter().enumerate() {
        out.push((format!("spiky-{k}"), spiky(&mut rng, spikes)));
    }
    out
}

/// The triangles below `alpha` degrees.
fn below(vertices: &[f64], triangles: &[u32], alpha: f64) -> Vec<u32> {
    let p = |v: u32| [vertices[2 * v as usize], vertices[2 * v as usize + 1]];
    (0..triangles.len() / 3)
        .filter(|&t| {
            let [a, b, c] = [0, 1, 2].map(|k| p(triangles[3 * t + k]));
            min_angle(a, b, c) < alpha
        })
        .map(|t| t as u32)
        .collect()
}

/// The exact check of every unfixed triangle's reason (see the module docs).
fn check_unfixed(name: &str, pslg: &Pslg, mesh: &Mesh2D, alpha: f64) {
    let s = &mesh.stats;
    assert_eq!(s.unfixed.len(), s.unfixed_corners.len(), "{name}: one corner entry per unfixed triangle");
    let mut listed: Vec<u32> = s.unfixed.iter().map(|u| u.0).collect();
    listed.sort_unstable();
    assert_eq!(listed, below(&mesh.vertices, &mesh.triangles, alpha), "{name}: unfixed = the triangles below {alpha}");
    let n_input = (pslg.vertices.len() / 2) as u32;
    // The input segment a split point lies on: the source of the mesh segment edges at it.
    let mut on_segment = vec![u32::MAX; mesh.vertices.len() / 2];
    for (k, e) in mesh.segments.chunks_exact(2).enumerate() {
        for &v in e {
            if v >= n_input {
                on_segment[v as usize] = mesh.segment_sources[k];
            }
        }
    }
    let p = |v: u32| [mesh.vertices[2 * v as usize], mesh.vertices[2 * v as usize + 1]];
    let d2 = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2);
    for (&(t, why), corner) in s.unfixed.iter().zip(&s.unfixed_corners) {
        assert_eq!(why, Unfixed::SmallInputAngle, "{name}: triangle {t} left for {why:?}");
        let c = corner.unwrap_or_else(|| panic!("{name}: triangle {t} has no corner"));
        let tri = [0, 1, 2].map(|k| mesh.triangles[3 * t as usize + k]);
        let (u, v) = [(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])]
            .into_iter()
            .min_by(|x, y| d2(p(x.0), p(x.1)).total_cmp(&d2(p(y.0), p(y.1))))
            .unwrap();
        assert!(u >= n_input && v >= n_input, "{name}: triangle {t}: its shortest edge ends at an input vertex");
        let mut seen = [on_segment[u as usize], on_segment[v as usize]];
        let mut named = c.segments;
        seen.sort_unstable();
        named.sort_unstable();
        assert_eq!(seen, named, "{name}: triangle {t}: its shortest edge is not on the corner's two segments");
        assert_ne!(named[0], named[1], "{name}: triangle {t}: one segment");
        for s in named {
            let ends = [pslg.segments[2 * s as usize], pslg.segments[2 * s as usize + 1]];
            assert!(ends.contains(&c.apex), "{name}: triangle {t}: segment {s} does not end at apex {}", c.apex);
        }
        let (du, dv) = (d2(p(u), p(c.apex)), d2(p(v), p(c.apex)));
        assert!(du < 1.001 * dv && du > 0.999 * dv, "{name}: triangle {t}: shell distances {du} and {dv} differ");
    }
}

fn triangle_bin() -> Option<PathBuf> {
    let path = std::env::var_os("TRIANGLE_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../.cache/triangle/triangle"));
    let found = path.is_file().then_some(path);
    if found.is_none() && std::env::var_os("CRUSTMESH_REQUIRE_TRIANGLE").is_some() {
        panic!("Triangle not found (bash scripts/setup.sh --triangle builds it)");
    }
    found
}

/// Triangle's triangles below `alpha` on `pslg`, meshed from a `.poly` file with `-pq<alpha>`.
/// Also Triangle's vertex count.
fn triangle_below(bin: &Path, name: &str, pslg: &Pslg, alpha: f64) -> (usize, usize) {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("small-angles");
    std::fs::create_dir_all(&dir).unwrap();
    let file = PolyFile {
        nodes: NodeFile { coords: pslg.vertices.clone(), first_index: 0, ..Default::default() },
        segments: pslg.segments.clone(),
        holes: pslg.holes.clone(),
        ..Default::default()
    };
    let poly = dir.join(format!("{name}.poly"));
    std::fs::write(&poly, write_poly(&file)).unwrap();
    triangle_below_file(bin, &poly, alpha)
}

fn triangle_below_file(bin: &Path, poly: &Path, alpha: f64) -> (usize, usize) {
    let out = Command::new(bin).arg(format!("-pq{alpha}Q")).arg(poly).output().unwrap();
    assert!(out.status.success(), "Triangle failed on {}", poly.display());
    // Triangle writes <name>.1.node beside <name>.poly (names may hold other dots).
    let stem = poly.to_str().unwrap().strip_suffix(".poly").unwrap();
    let node = read_node(&std::fs::read_to_string(format!("{stem}.1.node")).unwrap()).unwrap();
    let ele =
        read_ele(&std::fs::read_to_string(format!("{stem}.1.ele")).unwrap(), node.first_index, node.len()).unwrap();
    (below(&node.coords, &ele.triangles, alpha).len(), node.len())
}

#[test]
fn every_triangle_left_below_the_bound_is_at_a_true_shell_corner_and_no_more_than_triangles() {
    let triangle = triangle_bin();
    if triangle.is_none() {
        eprintln!("Triangle not found: the comparison with it is skipped");
    }
    let (mut ours_total, mut theirs_total) = (0, 0);
    let (mut table, mut worse) = (Vec::new(), Vec::new());
    for alpha in [25.0, 30.0] {
        for (name, pslg) in family() {
            let mesh = refine(&pslg, &RefineOptions { min_angle: alpha, ..Default::default() })
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            check_mesh(&pslg.validated().unwrap(), &mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(mesh.stats.complete, "{name} at {alpha}: complete");
            check_unfixed(&name, &pslg, &mesh, alpha);
            let ours = mesh.stats.unfixed.len();
            if let Some(bin) = &triangle {
                let (theirs, vertices) = triangle_below(bin, &format!("{name}-{alpha}"), &pslg, alpha);
                let ours_vertices = mesh.vertices.len() / 2;
                table.push(format!(
                    "{name} at {alpha}: below the bound crustmesh {ours}, Triangle {theirs}; vertices {ours_vertices}, {vertices}"
                ));
                if ours > theirs + 2 {
                    worse.push(format!("{name} at {alpha}: {ours} triangles below the bound, Triangle {theirs}"));
                }
                ours_total += ours;
                theirs_total += theirs;
            }
        }
    }
    eprintln!("{}", table.join("\n"));
    assert!(worse.is_empty(), "{}", worse.join("\n"));
    assert!(ours_total <= theirs_total, "over the family: crustmesh {ours_total}, Triangle {theirs_total}");
}

/// Triangle's own example `la.poly` (in its distribution, which the set-up unpacks next to the
/// binary): at most Triangle's count below 30 degrees plus two.
#[test]
fn triangles_own_la_poly() {
    let Some(bin) = triangle_bin() else {
        eprintln!("Triangle not found: skipped");
        return;
    };
    let la = bin.parent().unwrap().join("triangle-20200424/triangle/data/la.poly");
    let text = std::fs::read_to_string(&la).unwrap_or_else(|e| panic!("{}: {e}", la.display()));
    let file = crustmesh::formats::triangle::read_poly(&text, None).unwrap();
    let pslg = file.pslg();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("small-angles");
    std::fs::create_dir_all(&dir).unwrap();
    let copy = dir.join("la.poly");
    std::fs::write(&copy, &text).unwrap();
    let (theirs, vertices) = triangle_below_file(&bin, &copy, 30.0);
    let mesh = refine(&pslg, &RefineOptions { min_angle: 30.0, ..Default::default() }).unwrap();
    check_mesh(&pslg.validated().unwrap(), &mesh).unwrap();
    assert!(mesh.stats.complete);
    check_unfixed("la", &pslg, &mesh, 30.0);
    let ours = mesh.stats.unfixed.len();
    eprintln!(
        "la.poly at 30: below the bound crustmesh {ours}, Triangle {theirs}; vertices {}, {vertices}",
        mesh.vertices.len() / 2
    );
    assert!(ours <= theirs + 2, "la.poly: {ours} against Triangle's {theirs}");
}
