//! Quality meshing: Ruppert refinement, constrained and conforming triangulations, on random
//! polygons with holes and on small-angle inputs, checked with the exact mesh checker.

mod common;

use common::domains::{random_domain, Domain};
use common::Rng;
use crustmesh::check::check_mesh;
use crustmesh::mesh::min_angle;
use crustmesh::predicates::dot_sign;
use crustmesh::ruppert::{conforming, constrained, refine, Encroachment, Event, Order, RefineOptions, Refiner};
use crustmesh::{Mesh2D, Pslg};
use std::collections::HashMap;
use std::f64::consts::TAU;

fn assert_good(name: &str, d: &Domain, mesh: &Mesh2D, alpha: f64) {
    check_mesh(&d.pslg.validated().unwrap(), mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(mesh.stats.complete, "{name}: complete");
    assert!(mesh.stats.min_angle >= alpha, "{name}: min angle {} < {alpha}", mesh.stats.min_angle);
    let area = mesh.area();
    assert!((area - d.area()).abs() <= 1e-9 * d.area(), "{name}: area {area} vs {}", d.area());
    for t in mesh.triangles.chunks_exact(3) {
        let [a, b, c] = [mesh.vertex(t[0]), mesh.vertex(t[1]), mesh.vertex(t[2])];
        let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        assert!(d.inside(centroid), "{name}: a triangle outside the domain or in a hole");
    }
}

#[test]
fn random_polygons_with_holes_meet_the_angle_bound() {
    let mut rng = Rng(101);
    for k in 0..25 {
        let d = random_domain(&mut rng);
        for alpha in [20.0, 25.0, 30.0] {
            let mesh = refine(&d.pslg, &RefineOptions { min_angle: alpha, ..Default::default() }).unwrap();
            assert_good(&format!("domain {k} alpha {alpha}"), &d, &mesh, alpha);
            assert!(mesh.stats.unfixed.is_empty());
        }
    }
}

/// README.md: "bounds up to 33 degrees are met" on the test inputs, the 25 random polygons with
/// holes of the test above (no input angle below 60 degrees), within the default Steiner budget.
#[test]
fn random_polygons_with_holes_meet_a_33_degree_bound() {
    let mut rng = Rng(101);
    for k in 0..25 {
        let d = random_domain(&mut rng);
        let mesh = refine(&d.pslg, &RefineOptions { min_angle: 33.0, ..Default::default() }).unwrap();
        assert_good(&format!("domain {k} alpha 33"), &d, &mesh, 33.0);
        assert!(mesh.stats.unfixed.is_empty(), "domain {k}: {} unfixed", mesh.stats.unfixed.len());
    }
}

#[test]
fn the_area_bound_holds_and_regions_set_attributes() {
    let mut rng = Rng(7);
    let d = random_domain(&mut rng);
    let mesh = refine(&d.pslg, &RefineOptions { min_angle: 25.0, max_area: 0.5, ..Default::default() }).unwrap();
    assert_good("max area", &d, &mesh, 25.0);
    for t in mesh.triangles.chunks_exact(3) {
        assert!(crustmesh::mesh::area(mesh.vertex(t[0]), mesh.vertex(t[1]), mesh.vertex(t[2])) <= 0.5);
    }
    // Two regions of a square split by a segment: attributes 1 and 2, the right one finer.
    let square = Pslg::new(
        vec![0.0, 0.0, 2.0, 0.0, 4.0, 0.0, 4.0, 2.0, 2.0, 2.0, 0.0, 2.0],
        vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0, 1, 4],
    )
    .with_regions(vec![1.0, 1.0, 1.0, 0.0, 3.0, 1.0, 2.0, 0.05]);
    let mesh = refine(&square, &RefineOptions { min_angle: 20.0, ..Default::default() }).unwrap();
    let (mut left, mut right) = (0, 0);
    for (t, tri) in mesh.triangles.chunks_exact(3).enumerate() {
        let c = [0, 1, 2].map(|k| mesh.vertex(tri[k])).iter().fold(0.0, |s, p| s + p[0] / 3.0);
        let attr = mesh.triangle_attributes[t];
        if c < 2.0 {
            assert_eq!(attr, 1.0);
            left += 1;
        } else {
            assert_eq!(attr, 2.0);
            let [a, b, cc] = [0, 1, 2].map(|k| mesh.vertex(tri[k]));
            assert!(crustmesh::mesh::area(a, b, cc) <= 0.05);
            right += 1;
        }
    }
    assert!(right > 4 * left, "the region with the area bound is finer: {left} vs {right}");
}

/// A wedge with its apex at `degrees`, closed by an arc of segments.
fn wedge(degrees: f64) -> Pslg {
    let a = degrees.to_radians();
    let mut v = vec![0.0, 0.0];
    let steps = 6;
    for k in 0..=steps {
        let t = a * k as f64 / steps as f64;
        v.extend_from_slice(&[10.0 * t.cos(), 10.0 * t.sin()]);
    }
    let n = (v.len() / 2) as u32;
    let seg: Vec<u32> = (0..n).flat_map(|i| [i, (i + 1) % n]).collect();
    Pslg::new(v, seg)
}

/// A comb: teeth of width 1 and height 6 along a bar.
fn comb(teeth: usize) -> Pslg {
    let mut pts = vec![[0.0, 0.0], [2.0 * teeth as f64, 0.0]];
    for i in (0..teeth).rev() {
        let x = 2.0 * i as f64;
        pts.extend_from_slice(&[[x + 2.0, 1.0], [x + 1.5, 7.0], [x + 1.0, 1.0]]);
    }
    pts.push([0.0, 1.0]);
    let v: Vec<f64> = pts.iter().flatten().copied().collect();
    let n = pts.len() as u32;
    Pslg::new(v, (0..n).flat_map(|i| [i, (i + 1) % n]).collect())
}

/// A spiral polygon: a thick spiral arm.
fn spiral() -> Pslg {
    let mut outer = Vec::new();
    let mut inner = Vec::new();
    for k in 0..=60 {
        let t = k as f64 / 60.0 * 2.5 * TAU;
        let r = 1.0 + 0.6 * t;
        outer.push([(r + 0.5) * t.cos(), (r + 0.5) * t.sin()]);
        inner.push([r * t.cos(), r * t.sin()]);
    }
    inner.reverse();
    let pts: Vec<[f64; 2]> = outer.into_iter().chain(inner).collect();
    let n = pts.len() as u32;
    Pslg::new(pts.iter().flatten().copied().collect(), (0..n).flat_map(|i| [i, (i + 1) % n]).collect())
}

#[test]
fn small_input_angles_terminate_and_report_what_they_cannot_fix() {
    let cases: Vec<(String, Pslg)> = vec![
        ("1 degree".into(), wedge(1.0)),
        ("5 degrees".into(), wedge(5.0)),
        ("10 degrees".into(), wedge(10.0)),
        ("comb".into(), comb(6)),
        ("spiral".into(), spiral()),
    ];
    for (name, pslg) in cases {
        for alpha in [20.0, 30.0] {
            let mesh =
                refine(&pslg, &RefineOptions { min_angle: alpha, max_steiner: 200_000, ..Default::default() }).unwrap();
            assert!(
                mesh.stats.complete,
                "{name} alpha {alpha}: finished within the budget ({} points)",
                mesh.stats.steiner_points
            );
            check_mesh(&pslg.validated().unwrap(), &mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
            // Every triangle meets the bound or is reported.
            let reported: std::collections::BTreeSet<u32> = mesh.stats.unfixed.iter().map(|u| u.0).collect();
            for (t, tri) in mesh.triangles.chunks_exact(3).enumerate() {
                let a = min_angle(mesh.vertex(tri[0]), mesh.vertex(tri[1]), mesh.vertex(tri[2]));
                assert!(
                    a >= alpha || reported.contains(&(t as u32)),
                    "{name}: triangle {t} ({a:.2} degrees) is neither good nor reported"
                );
            }
        }
    }
}

/// For every subsegment and every triangle apex beside it: the angle at the apex, degrees.
fn apex_angles(mesh: &Mesh2D) -> Vec<f64> {
    let segments: std::collections::HashSet<(u32, u32)> =
        mesh.segments.chunks_exact(2).map(|s| (s[0].min(s[1]), s[0].max(s[1]))).collect();
    let mut out = Vec::new();
    for t in mesh.triangles.chunks_exact(3) {
        for k in 0..3 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            if segments.contains(&(a.min(b), a.max(b))) {
                let (pa, pb, pc) = (mesh.vertex(a), mesh.vertex(b), mesh.vertex(c));
                // Exact: is the apex strictly inside the diametral circle?
                let inside = dot_sign(pa, pb, pc) < 0;
                let (u, v) = ([pa[0] - pc[0], pa[1] - pc[1]], [pb[0] - pc[0], pb[1] - pc[1]]);
                let angle = (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]).abs().to_degrees();
                out.push(if inside { angle.max(90.0 + 1e-9) } else { angle.min(90.0) });
            }
        }
    }
    out
}

#[test]
fn diametral_circles_and_lenses_leave_no_segment_encroached() {
    let mut rng = Rng(77);
    for k in 0..8 {
        let d = random_domain(&mut rng);
        for order in [Order::ShortestEdgeFirst, Order::WorstFirst] {
            for (encroachment, alpha) in
                [(Encroachment::Circle, 25.0), (Encroachment::Lens, 25.0), (Encroachment::Lens, 30.0)]
            {
                let options = RefineOptions { min_angle: alpha, encroachment, order, ..Default::default() };
                let mesh = refine(&d.pslg, &options).unwrap();
                let name = format!("domain {k} {order:?} {encroachment:?} alpha {alpha}");
                assert_good(&name, &d, &mesh, alpha);
                // No apex sees a subsegment at an angle the rule calls encroaching: 90 degrees for
                // circles (decided exactly), 180 - 2 alpha for lenses.
                let limit = if encroachment == Encroachment::Circle { 90.0 } else { 180.0 - 2.0 * alpha + 1e-9 };
                let worst = apex_angles(&mesh).into_iter().fold(0.0, f64::max);
                assert!(worst <= limit, "{name}: a subsegment seen at {worst} degrees");
            }
        }
    }
}

#[test]
fn off_centers_need_fewer_points_than_circumcenters() {
    let mut rng = Rng(55);
    let (mut off, mut circ) = (0usize, 0usize);
    for _ in 0..10 {
        let d = random_domain(&mut rng);
        let o = refine(&d.pslg, &RefineOptions { min_angle: 30.0, off_centers: true, ..Default::default() }).unwrap();
        let c = refine(&d.pslg, &RefineOptions { min_angle: 30.0, off_centers: false, ..Default::default() }).unwrap();
        assert_good("off-centres", &d, &o, 30.0);
        assert_good("circumcentres", &d, &c, 30.0);
        off += o.stats.steiner_points;
        circ += c.stats.steiner_points;
    }
    eprintln!("Steiner points at 30 degrees: off-centres {off}, circumcentres {circ}");
    assert!((off as f64) < 0.9 * circ as f64, "off-centres {off} vs circumcentres {circ}");
}

#[test]
fn constrained_and_conforming_triangulations() {
    let mut rng = Rng(3);
    for k in 0..10 {
        let d = random_domain(&mut rng);
        let cdt = constrained(&d.pslg).unwrap();
        check_mesh(&d.pslg.validated().unwrap(), &cdt).unwrap();
        assert_eq!(cdt.stats.steiner_points, 0);
        assert_eq!(cdt.vertices.len(), d.pslg.vertices.len());
        assert!((cdt.area() - d.area()).abs() <= 1e-9 * d.area());
        let cd = conforming(&d.pslg, 100_000).unwrap();
        check_mesh(&d.pslg.validated().unwrap(), &cd).unwrap();
        assert!((cd.area() - d.area()).abs() <= 1e-9 * d.area());
        // Conforming Delaunay: Delaunay across every interior edge, segments included. (Edges
        // paired by their ends here: `Triangulation::from_triangles` wants one boundary loop, and
        // these domains have holes.)
        let mut apexes: HashMap<(u32, u32), Vec<(usize, u32)>> = HashMap::new();
        for (t, tr) in cd.triangles.chunks_exact(3).enumerate() {
            for j in 0..3 {
                let (a, b, apex) = (tr[j], tr[(j + 1) % 3], tr[(j + 2) % 3]);
                apexes.entry((a.min(b), a.max(b))).or_default().push((t, apex));
            }
        }
        let mut interior = 0;
        for (edge, sides) in &apexes {
            assert!(sides.len() <= 2, "domain {k}: edge {edge:?} in {} triangles", sides.len());
            if sides.len() < 2 {
                continue;
            }
            interior += 1;
            for (&(t, _), &(_, far)) in [(&sides[0], &sides[1]), (&sides[1], &sides[0])] {
                let tr = &cd.triangles[3 * t..3 * t + 3];
                assert!(
                    crustmesh::predicates::incircle(
                        cd.vertex(tr[0]),
                        cd.vertex(tr[1]),
                        cd.vertex(tr[2]),
                        cd.vertex(far)
                    ) <= 0.0,
                    "domain {k}: edge {edge:?} is not Delaunay"
                );
            }
        }
        assert!(interior > 0, "domain {k}: no interior edge checked");
    }
}

#[test]
fn the_step_api_reports_every_kind_of_event() {
    // A long bar with a square hole: its long sides must be split, and candidates near them rejected.
    let outer = vec![[0.0, 0.0], [12.0, 0.0], [12.0, 1.5], [0.0, 1.5]];
    let hole = vec![[5.5, 0.5], [6.0, 0.5], [6.0, 1.0], [5.5, 1.0]];
    let mut v: Vec<f64> = outer.iter().chain(hole.iter()).flatten().copied().collect();
    v.truncate(16);
    let seg = vec![0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4];
    let d = Domain { pslg: Pslg::new(v, seg).with_holes(vec![5.75, 0.75]), outer, holes: vec![hole] };
    let mut r = Refiner::new(&d.pslg, RefineOptions { min_angle: 30.0, ..Default::default() }).unwrap();
    let (mut splits, mut offs, mut rejects, mut steps) = (0, 0, 0, 0);
    loop {
        steps += 1;
        match r.step() {
            Event::SplitSegment { .. } => splits += 1,
            Event::InsertOffCenter { .. } | Event::InsertCircumcenter { .. } => offs += 1,
            Event::RejectCandidate { encroached, .. } => {
                assert!(!encroached.is_empty());
                rejects += 1
            }
            Event::SkipTriangle { .. } => {}
            Event::Done { complete } => {
                assert!(complete);
                break;
            }
        }
        assert!(steps < 1_000_000);
    }
    assert!(splits > 0 && offs > 0 && rejects > 0, "splits {splits}, insertions {offs}, rejections {rejects}");
    let mesh = r.mesh();
    assert_good("step by step", &d, &mesh, 30.0);
    assert_eq!(mesh.stats.steiner_points, splits + offs);
}

#[test]
fn the_budget_ends_the_work_and_says_so() {
    let mut rng = Rng(13);
    let d = random_domain(&mut rng);
    let mesh =
        refine(&d.pslg, &RefineOptions { min_angle: 33.0, max_area: 0.001, max_steiner: 50, ..Default::default() })
            .unwrap();
    assert!(!mesh.stats.complete);
    assert_eq!(mesh.stats.steiner_points, 50);
    check_mesh(&d.pslg.validated().unwrap(), &mesh).unwrap();
}

#[test]
fn bad_input_is_an_error() {
    let square = || Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
    let e = refine(&square().with_holes(vec![5.0, 5.0]), &RefineOptions::default()).err().unwrap();
    assert!(e.to_string().contains("hole 0 at (5, 5) is outside the domain"), "{e}");
    let e = refine(&Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 2.0, 0.0], vec![0, 1, 1, 2]), &RefineOptions::default())
        .err()
        .unwrap();
    assert!(e.to_string().contains("no area"), "{e}");
    let e = refine(&square(), &RefineOptions { min_angle: 70.0, ..Default::default() }).err().unwrap();
    assert!(e.to_string().contains("minAngle"), "{e}");
    let e =
        refine(&Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 2, 1, 3]), &RefineOptions::default())
            .err()
            .unwrap();
    assert!(e.to_string().contains("cross"), "{e}");
    // An open polyline encloses no area either.
    let e = refine(&Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0], vec![0, 1, 1, 2]), &RefineOptions::default())
        .err()
        .unwrap();
    assert!(e.to_string().contains("no area"), "{e}");
}

#[test]
fn every_intermediate_mesh_is_valid() {
    let mut rng = Rng(9);
    let mut cases: Vec<(Pslg, RefineOptions)> =
        vec![(comb(4), RefineOptions { min_angle: 25.0, max_area: 0.5, ..Default::default() })];
    for _ in 0..4 {
        cases.push((random_domain(&mut rng).pslg, RefineOptions { min_angle: 30.0, ..Default::default() }));
    }
    for (k, (pslg, options)) in cases.into_iter().enumerate() {
        let valid = pslg.validated().unwrap();
        let mut r = Refiner::new(&pslg, options).unwrap();
        for step in 0.. {
            check_mesh(&valid, &r.mesh()).unwrap_or_else(|e| panic!("case {k} after {step} steps: {e}"));
            if let Event::Done { .. } = r.step() {
                break;
            }
        }
    }
}
