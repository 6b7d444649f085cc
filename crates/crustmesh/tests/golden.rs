//! Golden hashes: every public function of the crate that produces a result, run on a fixed, seeded
//! corpus of small inputs, each result hashed (FNV-1a 64 of its `Debug` text, f64 being exact
//! round-trip there) and compared with `tests/golden/outputs.txt`, one `name hash` line per case.
//! Any change of any result (a coordinate's last bit, an order, an error message) shows as a
//! differing line; the test lists every differing, missing and new name.
//!
//! Structs are hashed field by field (their public fields, by name) rather than by their own
//! `Debug`, so that renaming or merging a result struct without changing what it holds keeps the
//! hashes. Error cases are named `error:...` (their hash is that of the `Display` text).
//!
//! `CRUSTMESH_BLESS=1 cargo test -p crustmesh --test golden` rewrites the file;
//! `CRUSTMESH_GOLDEN_TIMES=1` prints the time each section takes; `CRUSTMESH_GOLDEN_DUMP=dir` writes
//! the hashed text of every case into `dir` (one file per case), so that two runs, before and
//! after a change, can be diffed where their hashes differ.

use std::collections::BTreeMap;
use std::fmt::Debug;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::rc::Rc;
use std::time::Instant;

use crustmesh::cocone::{cocone, CoconeOptions};
use crustmesh::crust3d::{crust3d, Crust3dOptions, Reconstruction3d};
use crustmesh::curve::Shape as CurveShape;
use crustmesh::delaunay::{triangulate, triangulate_oriented, Orientation, Triangulation};
use crustmesh::delaunay3d::power::{critical_weight, power_test};
use crustmesh::delaunay3d::{delaunay3d, insphere, insphere_perturbed, orient3d, Delaunay3d, TetMesh};
use crustmesh::fem::{
    assemble_poisson, conjugate_gradient, error_points, lanczos, lanczos_from_cg, solve_poisson, tridiagonal_extremes,
    Poisson, PoissonSolution, Preconditioner, SolveOptions,
};
use crustmesh::formats::{points3d, tetmesh, triangle};
use crustmesh::lfs::FeatureSize;
use crustmesh::lloyd::{cvt_cells, cvt_energy, lloyd};
use crustmesh::manifold::{self, ManifoldReport};
use crustmesh::medial_axis::{medial_axis, MedialAxis};
use crustmesh::mesh3d::{self, ConformOptions, ConformingMesh, Mesh3d, Mesh3dOptions, SliverOptions, TetQuality};
use crustmesh::odt::{odt, odt_energy};
use crustmesh::optimize::{optimize, OptimizeOptions, Smoothing};
use crustmesh::poles::{poles, poles_from_mesh, Poles};
use crustmesh::polyhedron::{self, Polyhedron};
use crustmesh::quality::{quality, Quality, Spread};
use crustmesh::ruppert::{Encroachment, Event, Order};
use crustmesh::sampling::{
    epsilon_sample, epsilon_sample_with, sampling_epsilon, sampling_epsilon_with, Sample, SampleOptions,
};
use crustmesh::sampling3d::{poisson_disk, Shape as SurfaceShape};
use crustmesh::smoothing::{Boundary, Density, History, SmoothOptions};
use crustmesh::structured::{
    advancing_front_steps, front_after, quadtree_cells, structured_mesh, StructuredKind, StructuredOptions,
};
use crustmesh::{
    conforming, constrained, crust, crust_stages, crust_with_delaunay, nn_crust, refine, voronoi, Curve, Error, Mesh2D,
    Pslg, Reconstruction, RefineOptions, Refiner,
};

// ---------------------------------------------------------------------------------------------
// Hashing and the golden file.

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The text of one case: `name=Debug;` per field, in the order given.
#[derive(Default)]
struct H(String);

impl H {
    fn new() -> H {
        H::default()
    }

    /// Adds a field.
    fn f<T: Debug + ?Sized>(mut self, name: &str, v: &T) -> H {
        write!(self.0, "{name}={v:?};").unwrap();
        self
    }

    /// Adds an already built group of fields.
    fn g(mut self, name: &str, inner: H) -> H {
        write!(self.0, "{name}{{{}}};", inner.0).unwrap();
        self
    }
}

/// Field-by-field hashing of a struct: `fields!(h, value; a, b, c)`.
macro_rules! fields {
    ($h:expr, $v:expr; $($f:ident),* $(,)?) => {{
        let v = &$v;
        let h: H = $h;
        $( let h = h.f(stringify!($f), &v.$f); )*
        h
    }};
}

struct Golden {
    lines: BTreeMap<String, u64>,
    times: Vec<(String, f64)>,
    section: (String, Instant),
}

impl Golden {
    fn new() -> Golden {
        Golden { lines: BTreeMap::new(), times: Vec::new(), section: (String::new(), Instant::now()) }
    }

    fn section(&mut self, name: &str) {
        let (prev, start) = std::mem::replace(&mut self.section, (name.to_string(), Instant::now()));
        if !prev.is_empty() {
            self.times.push((prev, start.elapsed().as_secs_f64()));
        }
    }

    fn put_text(&mut self, name: &str, text: &str) {
        assert!(!name.contains(char::is_whitespace), "case names have no spaces: {name:?}");
        let hash = fnv1a(text.as_bytes());
        if let Some(dir) = std::env::var_os("CRUSTMESH_GOLDEN_DUMP") {
            // One file per case with the hashed text, to diff two runs when a hash differs.
            let file = PathBuf::from(dir).join(name.replace('/', "__"));
            std::fs::create_dir_all(file.parent().unwrap()).unwrap();
            std::fs::write(file, text).unwrap();
        }
        assert!(self.lines.insert(name.to_string(), hash).is_none(), "duplicate case name {name:?}");
    }

    /// A case from fields.
    fn put(&mut self, name: &str, h: H) {
        self.put_text(name, &h.0);
    }

    /// A case hashed by its whole `Debug` (plain data: numbers, vectors, tuples, enums).
    fn val<T: Debug + ?Sized>(&mut self, name: &str, v: &T) {
        self.put_text(name, &format!("{v:?}"));
    }

    /// A result: `Ok` through `ok` (which adds its own cases under `name`), an `Err` hashed by its
    /// message under `name` (so an unexpected error shows as a change).
    fn res<T>(&mut self, name: &str, r: Result<T, Error>, ok: impl FnOnce(&mut Golden, &str, T)) {
        match r {
            Ok(v) => ok(self, name, v),
            Err(e) => {
                eprintln!("golden: {name}: unexpected error: {e}");
                self.put_text(name, &format!("unexpected error: {e}"))
            }
        }
    }

    /// An error case: the message of an expected error, as `error:name`.
    fn err<T: Debug>(&mut self, name: &str, r: Result<T, Error>) {
        let text = match r {
            Ok(v) => {
                eprintln!("golden: error:{name}: unexpected success");
                format!("unexpected success: {v:?}")
            }
            Err(e) => format!("{e}"),
        };
        self.put_text(&format!("error:{name}"), &text);
    }

    /// An error case of a function returning a `String` error (the check helpers).
    fn err_string<T: Debug>(&mut self, name: &str, r: Result<T, String>) {
        let text = match r {
            Ok(v) => format!("unexpected success: {v:?}"),
            Err(e) => e,
        };
        self.put_text(&format!("error:{name}"), &text);
    }
}

// ---------------------------------------------------------------------------------------------
// Hashing the result types field by field.

fn h_tri(t: &Triangulation) -> H {
    fields!(H::new(), t; triangles, halfedges, hull).f("orientation", &t.orientation())
}

fn h_recon(r: &Reconstruction) -> H {
    fields!(H::new(), r; edges, curves, closed, manifold)
}

fn h_mesh_arrays(m: &Mesh2D) -> H {
    fields!(H::new(), m; vertices, triangles, segments, segment_sources, triangle_attributes)
}

fn h_mesh_stats(m: &Mesh2D) -> H {
    fields!(H::new(), m.stats; complete, min_angle, max_angle, angle_histogram, steiner_points, unfixed, unfixed_corners, segment_splits, rejected)
}

/// A 2D mesh as two cases: `name/mesh` (the arrays) and `name/stats`.
fn put_mesh(g: &mut Golden, name: &str, m: &Mesh2D) {
    g.put(&format!("{name}/mesh"), h_mesh_arrays(m));
    g.put(&format!("{name}/stats"), h_mesh_stats(m));
}

fn h_spread(s: &Spread) -> H {
    fields!(H::new(), s; min, max, mean, std)
}

fn h_quality(q: &Quality) -> H {
    let h = fields!(H::new(), q; triangles, vertices, min_angle, max_angle, angle_histogram)
        .g("triangle_min_angle", h_spread(&q.triangle_min_angle))
        .g("radius_edge", h_spread(&q.radius_edge))
        .g("area", h_spread(&q.area))
        .g("edge_length", h_spread(&q.edge_length));
    let h = match &q.size {
        Some(s) => h.g("size", h_spread(s)),
        None => h.f("size", "none"),
    };
    fields!(h, q; below_20, above_120)
}

fn h_history(hist: &History) -> H {
    fields!(H::new(), hist; energy, min_angle, max_angle, iterations, reverted, converged, complete)
}

fn h_medial(m: &MedialAxis) -> H {
    fields!(H::new(), m; vertices, edges, inner, radius)
}

fn h_sample(s: &Sample) -> H {
    fields!(H::new(), s; points, curve, vertex, complete)
}

fn h_tetmesh(m: &TetMesh) -> H {
    fields!(H::new(), m; vertices, tetrahedra, neighbors).f("hull", &m.hull()).f("circumcenters", &m.circumcenters())
}

fn h_poles(p: &Poles) -> H {
    fields!(H::new(), p; positive, negative, normals, at_infinity)
}

fn h_manifold(r: &ManifoldReport) -> H {
    fields!(H::new(), r; vertices, edges, faces, non_manifold_edges, misoriented_edges, non_manifold_vertices,
        boundary_loops, components, degenerate_faces)
    .f("euler", &r.euler_characteristic())
    .f("oriented_manifold", &r.is_oriented_manifold())
    .f("closed_manifold", &r.is_closed_manifold())
    .f("genus", &r.genus())
}

fn put_recon3d(g: &mut Golden, name: &str, r: &Reconstruction3d) {
    g.put(
        &format!("{name}/surface"),
        H::new().f("vertices", &r.surface.vertices).f("triangles", &r.surface.triangles).f("unused", &r.unused),
    );
    g.put(&format!("{name}/report"), h_manifold(&r.report));
    if let Some(s) = &r.stages {
        g.put(
            &format!("{name}/stages"),
            fields!(H::new().g("poles", h_poles(&s.poles)), s; candidates, filtered, pruned),
        );
    }
}

fn h_tet_quality(q: &TetQuality) -> H {
    fields!(H::new(), q; tetrahedra, min_dihedral, max_dihedral, mean_min_dihedral, max_radius_edge, min_volume,
        total_volume, slivers, histogram)
}

fn put_mesh3d(g: &mut Golden, name: &str, m: &Mesh3d) {
    g.put(
        &format!("{name}/mesh"),
        fields!(H::new(), m; vertices, features, edges, tetrahedra, boundary, boundary_faces, facets, weights),
    );
    let r = &m.report;
    let mut h = fields!(H::new(), r; complete)
        .g(
            "conform",
            fields!(H::new(), r.conform; complete, edge_points, face_points, bad_subsegments, bad_subfaces,
            missing_subfaces, inconsistent_faces, duplicates),
        )
        .g("refine", fields!(H::new(), r.refine; complete, passes, interior_points, yielded, bad_left, protected_left))
        .g("exudation", fields!(H::new(), r.exudation; rounds, pumped, weighted));
    for s in &r.stages {
        h = h.f("stage", s.stage).g("stage_quality", h_tet_quality(&s.quality));
    }
    g.put(&format!("{name}/report"), h.g("quality", h_tet_quality(&r.quality)));
}

fn put_conforming(g: &mut Golden, name: &str, m: &ConformingMesh) {
    g.put(
        &format!("{name}/mesh"),
        fields!(H::new(), m; vertices, features, edges, tetrahedra, boundary, boundary_faces, facets)
            .f("volumes", &m.volumes()),
    );
    g.put(
        &format!("{name}/report"),
        fields!(H::new(), m.report; complete, edge_points, face_points, bad_subsegments, bad_subfaces, missing_subfaces,
            inconsistent_faces, duplicates),
    );
}

fn h_solution(s: &PoissonSolution) -> H {
    fields!(H::new(), s; u, iterations, preconditioner, converged, residual, l2_error, max_error, h1_error, condition,
        lambda_min, lambda_max, preconditioned_condition, unknowns, boundary_vertices, nonzeros)
}

fn h_polyhedron(p: &Polyhedron) -> H {
    fields!(H::new(), p; vertices, triangles)
        .f("vertex_count", &p.vertex_count())
        .f("triangle_count", &p.triangle_count())
        .f("volume", &p.volume())
        .f("bounding_box", &p.bounding_box())
        .f("sharp_edges_30", &p.sharp_edges(30.0))
        .f("sharp_edges_100", &p.sharp_edges(100.0))
        .g("report", h_manifold(&p.report()))
}

fn h_node(n: &triangle::NodeFile) -> H {
    fields!(H::new(), n; coords, attributes_per_point, attributes, markers, first_index)
}

// ---------------------------------------------------------------------------------------------
// The corpus.

/// xorshift64*: the corpus's own reproducible stream.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [0, 1), 53 bits.
    fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.f64()
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    fn points(&mut self, n: usize, dim: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n * dim).map(|_| self.range(lo, hi)).collect()
    }
}

/// The 2D point sets.
fn point_sets() -> Vec<(&'static str, Vec<f64>)> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let random = rng.points(60, 2, 0.0, 10.0);
    let grid: Vec<f64> = (0..36).flat_map(|i| [(i % 6) as f64, (i / 6) as f64]).collect();
    let circle: Vec<f64> = (0..24)
        .flat_map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 24.0;
            [3.0 * t.cos(), 3.0 * t.sin()]
        })
        .collect();
    // Exactly cocircular: the lattice points of the circle of radius 5, and its centre.
    let lattice = vec![
        5.0, 0.0, 4.0, 3.0, 3.0, 4.0, 0.0, 5.0, -3.0, 4.0, -4.0, 3.0, -5.0, 0.0, -4.0, -3.0, -3.0, -4.0, 0.0, -5.0,
        3.0, -4.0, 4.0, -3.0, 0.0, 0.0,
    ];
    let collinear: Vec<f64> = (0..8).flat_map(|i| [i as f64 * 0.5, i as f64 * 0.25 + 1.0]).collect();
    let mut dupes = rng.points(12, 2, -1.0, 1.0);
    dupes.extend_from_within(0..8);
    dupes.extend_from_slice(&[0.0, 0.0, 0.0, 0.0]);
    // A cluster of nearly coincident points (ulp-scale offsets) inside a triangle.
    let mut tiny = vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0];
    for k in 1..=10 {
        let e = k as f64 * f64::EPSILON;
        tiny.extend_from_slice(&[0.25 + e, 0.25 - e * 0.5]);
    }
    let scaled: Vec<f64> = random.iter().take(40).map(|v| v * 1e-7 + 1e3).collect();
    vec![
        ("random60", random),
        ("grid6x6", grid),
        ("circle24", circle),
        ("lattice-circle", lattice),
        ("collinear", collinear),
        ("duplicates", dupes),
        ("ulp-cluster", tiny),
        ("offset-small", scaled),
        ("one-point", vec![1.0, 2.0]),
        ("empty", vec![]),
    ]
}

fn curves() -> Vec<(&'static str, Vec<Curve>)> {
    vec![
        ("ellipse", vec![Curve::parametric(CurveShape::Ellipse { a: 2.0, b: 1.0 }, 60)]),
        ("superellipse", vec![Curve::parametric(CurveShape::Superellipse { a: 1.5, b: 1.0, p: 4.0 }, 70)]),
        ("rose", vec![Curve::parametric(CurveShape::Rose { a: 0.4, k: 5 }, 120)]),
        ("spiral", vec![Curve::parametric(CurveShape::SpiralBand { turns: 1.5, width: 0.3 }, 160)]),
        ("neck", vec![Curve::parametric(CurveShape::Neck { neck: 0.3 }, 100)]),
        (
            "two-curves",
            vec![
                Curve::parametric(CurveShape::Ellipse { a: 1.0, b: 1.0 }, 40),
                Curve::new((0..20).flat_map(|i| [3.0 + 0.1 * i as f64, (0.3 * i as f64).sin()]).collect(), false)
                    .unwrap(),
            ],
        ),
    ]
}

fn square() -> Pslg {
    Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0])
}

fn l_shape() -> Pslg {
    Pslg::new(
        vec![0.0, 0.0, 2.0, 0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.0, 2.0],
        vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0],
    )
}

/// A square with an octagonal hole.
fn holed() -> Pslg {
    let mut v = vec![0.0, 0.0, 2.0, 0.0, 2.0, 2.0, 0.0, 2.0];
    let mut s = vec![0, 1, 1, 2, 2, 3, 3, 0];
    for k in 0..8u32 {
        let t = std::f64::consts::TAU * k as f64 / 8.0;
        v.extend_from_slice(&[1.0 + 0.4 * t.cos(), 1.0 + 0.4 * t.sin()]);
        s.extend_from_slice(&[4 + k, 4 + (k + 1) % 8]);
    }
    Pslg::new(v, s).with_holes(vec![1.0, 1.0])
}

/// A polygon with a 15-degree corner and an inner segment, two regions with attributes and areas.
fn wedge_regions() -> Pslg {
    let a = 15f64.to_radians();
    let v = vec![0.0, 0.0, 3.0, 0.0, 3.0 * a.cos(), 3.0 * a.sin(), 1.5, 0.05, 2.5, 0.1];
    Pslg::new(v, vec![0, 1, 1, 2, 2, 0, 3, 4]).with_regions(vec![2.0, 0.2, 7.0, 0.05])
}

/// A random star-shaped polygon with a random triangular hole.
fn random_domain(rng: &mut Rng) -> Pslg {
    let n = 7 + rng.below(6);
    let mut v = Vec::new();
    let mut s = Vec::new();
    for i in 0..n {
        let t = std::f64::consts::TAU * i as f64 / n as f64;
        let r = 4.0 * (1.0 + 0.2 * (2.0 * rng.f64() - 1.0));
        v.extend_from_slice(&[r * t.cos(), r * t.sin()]);
        s.extend_from_slice(&[i as u32, ((i + 1) % n) as u32]);
    }
    let c = [rng.range(-0.5, 0.5), rng.range(-0.5, 0.5)];
    for k in 0..3 {
        let t = std::f64::consts::TAU * k as f64 / 3.0 + rng.f64();
        v.extend_from_slice(&[c[0] + t.cos(), c[1] + t.sin()]);
        s.extend_from_slice(&[(n + k) as u32, (n + (k + 1) % 3) as u32]);
    }
    Pslg::new(v, s).with_holes(c.to_vec())
}

fn domains() -> Vec<(&'static str, Pslg)> {
    let mut rng = Rng(42);
    vec![
        ("square", square()),
        ("l-shape", l_shape()),
        ("holed", holed()),
        ("wedge-regions", wedge_regions()),
        ("random-a", random_domain(&mut rng)),
        ("random-b", random_domain(&mut rng)),
    ]
}

fn sign(v: f64) -> i8 {
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else if v == 0.0 {
        0
    } else {
        9 // NaN
    }
}

// ---------------------------------------------------------------------------------------------
// The sections.

fn predicates_2d(g: &mut Golden) {
    use crustmesh::predicates::{closer_sign, dot_sign, incircle, orient2d};
    let mut rng = Rng(7);
    // Random points, grid points (exactly collinear and cocircular quadruples), the lattice circle
    // of radius 5, and points a few ulps off a line (the classic orient2d stress).
    let mut pool: Vec<[f64; 2]> = (0..40).map(|_| [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)]).collect();
    pool.extend((0..16).map(|i| [(i % 4) as f64, (i / 4) as f64]));
    pool.extend([[5.0, 0.0], [4.0, 3.0], [3.0, 4.0], [0.0, 5.0], [-3.0, -4.0], [-5.0, 0.0], [0.0, -5.0], [4.0, -3.0]]);
    let ulp = f64::EPSILON * 0.5;
    pool.extend((0..12).map(|i| [0.5 + (i % 4) as f64 * ulp, 0.5 + (i / 4) as f64 * ulp]));
    pool.extend([[12.0, 12.0], [24.0, 24.0], [1e-30, 1e-30], [1e30, 1e30]]);
    let n = pool.len();
    let pick = |rng: &mut Rng| pool[rng.below(n)];
    let mut o = Vec::new();
    let mut ic = Vec::new();
    let mut ds = Vec::new();
    let mut cs = Vec::new();
    for _ in 0..600 {
        let (a, b, c, d) = (pick(&mut rng), pick(&mut rng), pick(&mut rng), pick(&mut rng));
        o.push(sign(orient2d(a, b, c)));
        ic.push(sign(incircle(a, b, c, d)));
        ds.push(dot_sign(a, b, c));
        cs.push(closer_sign(a, b, c));
    }
    // The near-collinear grid: every ulp point against the long diagonal.
    let mut near = Vec::new();
    for i in 0..16 {
        for j in 0..16 {
            let p = [0.5 + i as f64 * ulp, 0.5 + j as f64 * ulp];
            near.push(sign(orient2d(p, [12.0, 12.0], [24.0, 24.0])));
            near.push(sign(incircle([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0 + i as f64 * ulp, 1.0 - j as f64 * ulp])));
        }
    }
    g.val("predicates/orient2d", &o);
    g.val("predicates/incircle", &ic);
    g.val("predicates/dot_sign", &ds);
    g.val("predicates/closer_sign", &cs);
    g.val("predicates/near-degenerate-2d", &near);
}

fn predicates_3d(g: &mut Golden) {
    let mut rng = Rng(11);
    let mut pool: Vec<[f64; 3]> =
        (0..40).map(|_| [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)]).collect();
    // Grid points (coplanar and cospherical sets) and the lattice points of the sphere of radius 3.
    pool.extend((0..27).map(|i| [(i % 3) as f64, ((i / 3) % 3) as f64, (i / 9) as f64]));
    pool.extend([
        [1.0, 2.0, 2.0],
        [2.0, 1.0, 2.0],
        [2.0, 2.0, 1.0],
        [-1.0, 2.0, 2.0],
        [2.0, -2.0, 1.0],
        [3.0, 0.0, 0.0],
        [0.0, 3.0, 0.0],
        [0.0, 0.0, -3.0],
        [-2.0, -1.0, -2.0],
    ]);
    let ulp = f64::EPSILON * 0.5;
    pool.extend(
        (0..8).map(|i| [0.5 + (i % 2) as f64 * ulp, 0.5 + ((i / 2) % 2) as f64 * ulp, 0.5 + (i / 4) as f64 * ulp]),
    );
    let n = pool.len();
    let mut o = Vec::new();
    let mut ins = Vec::new();
    let mut pert = Vec::new();
    let mut pow = Vec::new();
    let mut crit = Vec::new();
    for _ in 0..500 {
        let mut ids = [0u32; 5];
        for id in ids.iter_mut() {
            *id = rng.below(n) as u32;
        }
        let p = ids.map(|i| pool[i as usize]);
        let or = orient3d(p[0], p[1], p[2], p[3]);
        o.push(sign(or));
        ins.push(sign(insphere(p[0], p[1], p[2], p[3], p[4])));
        let distinct = (0..5).all(|i| (0..i).all(|j| ids[i] != ids[j]));
        if distinct && or != 0.0 {
            // The perturbed test and the power test want a positive tetrahedron.
            let (p, ids) = if or > 0.0 {
                (p, ids)
            } else {
                ([p[1], p[0], p[2], p[3], p[4]], [ids[1], ids[0], ids[2], ids[3], ids[4]])
            };
            pert.push(insphere_perturbed(p, ids) as i8);
            let w = [0, 1, 2, 3, 4].map(|_| if rng.below(3) == 0 { 0.0 } else { rng.range(0.0, 0.5) });
            pow.push(sign(power_test(p, w)));
            pow.push(sign(power_test(p, [0.0; 5])));
            crit.push(critical_weight([p[0], p[1], p[2], p[3]], [w[0], w[1], w[2], w[3]], p[4]));
        }
    }
    // Cospherical: the radius-3 lattice points against each other, exact zeros expected.
    let s = [[1.0, 2.0, 2.0], [2.0, 1.0, 2.0], [2.0, 2.0, 1.0], [-1.0, 2.0, 2.0], [2.0, -2.0, 1.0], [3.0, 0.0, 0.0]];
    let mut cosph = Vec::new();
    for e in 0..6 {
        let t = [s[(e + 1) % 6], s[(e + 2) % 6], s[(e + 3) % 6], s[(e + 4) % 6]];
        let o = orient3d(t[0], t[1], t[2], t[3]);
        cosph.push((sign(o), sign(insphere(t[0], t[1], t[2], t[3], s[e]))));
        // Tiny pushes off the sphere.
        for k in [-2.0, -1.0, 1.0, 2.0] {
            let q = [s[e][0] * (1.0 + k * ulp), s[e][1], s[e][2]];
            cosph.push((k as i8, sign(insphere(t[0], t[1], t[2], t[3], q))));
        }
    }
    g.val("predicates/orient3d", &o);
    g.val("predicates/insphere", &ins);
    g.val("predicates/insphere_perturbed", &pert);
    g.val("predicates/power_test", &pow);
    g.val("predicates/critical_weight", &crit);
    g.val("predicates/cospherical", &cosph);
}

fn geometry(g: &mut Golden) {
    use crustmesh::geometry::{
        atan2_portable, circumcenter, circumcenters, circumcircle, cross3, degrees, distance, dot3, normalized3,
        polygon_area, sub3,
    };
    use crustmesh::mesh::{angles, area, min_angle, sin2_min_angle};
    let mut rng = Rng(13);
    let mut cc = Vec::new();
    let mut circ = Vec::new();
    let mut misc = Vec::new();
    for i in 0..100 {
        let a = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
        let b = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
        // Every fifth triangle nearly flat.
        let c = if i % 5 == 0 {
            [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]) + 1e-12]
        } else {
            [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)]
        };
        cc.push(circumcenter(a, b, c));
        let k = circumcircle(a, b, c);
        circ.push((k.center, k.radius));
        misc.push((
            distance(a, b),
            polygon_area(&[a, b, c]),
            angles(a, b, c),
            min_angle(a, b, c),
            sin2_min_angle(a, b, c),
            area(a, b, c),
        ));
    }
    g.val("geometry/circumcenter", &cc);
    g.val("geometry/circumcircle", &circ);
    g.val("geometry/triangle-measures", &misc);
    let coords = rng.points(30, 2, 0.0, 1.0);
    let t = triangulate(&coords).unwrap();
    g.val("geometry/circumcenters", &circumcenters(&coords, &t.triangles));
    let mut v3 = Vec::new();
    let mut c3 = Vec::new();
    for _ in 0..60 {
        let p: Vec<[f64; 3]> =
            (0..4).map(|_| [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)]).collect();
        c3.push(crustmesh::delaunay3d::circumcenter(p[0], p[1], p[2], p[3]));
        v3.push((sub3(p[0], p[1]), dot3(p[0], p[1]), cross3(p[0], p[1]), normalized3(p[2])));
    }
    c3.push(crustmesh::delaunay3d::circumcenter([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]));
    g.val("geometry/circumcenter3d", &c3);
    g.val("geometry/vectors3d", &v3);
    let angles_list: Vec<f64> = (0..40)
        .map(|i| {
            let t = i as f64 * 0.37 - 7.0;
            degrees(atan2_portable(t.sin(), t.cos() * 0.7))
        })
        .collect();
    g.val("geometry/atan2_portable", &angles_list);
    g.val("geometry/normalized3-zero", &normalized3([0.0; 3]));

    let mut off = Vec::new();
    for i in 0..60 {
        let a = [rng.range(0.0, 1.0), rng.range(0.0, 1.0)];
        let b = [a[0] + rng.range(0.1, 1.0), a[1]];
        let c = [a[0] + rng.range(-0.5, 1.5), a[1] + rng.range(0.01, 0.3)];
        let alpha = [20.0, 30.0, 33.0][i % 3];
        off.push((steiner(a, b, c, alpha, true), steiner(a, b, c, alpha, false)));
    }
    g.val("off_center/steiner_point", &off);
}

fn steiner(a: [f64; 2], b: [f64; 2], c: [f64; 2], alpha: f64, use_off: bool) -> ([f64; 2], bool) {
    crustmesh::off_center::steiner_point(a, b, c, alpha, use_off)
}

fn delaunay_2d(g: &mut Golden) {
    use crustmesh::check::check_triangulation;
    use crustmesh::kdtree::KdTree;
    for (name, coords) in point_sets() {
        g.res(&format!("triangulate/{name}"), triangulate(&coords), |g, n, t| {
            g.put(n, h_tri(&t));
            let count = coords.len() / 2;
            let inedges = t.inedges(count);
            g.val(&format!("{n}/inedges"), &inedges);
            g.val(&format!("{n}/neighbors"), &t.neighbors(count));
            let finds: Vec<Option<usize>> = (0..count.min(10))
                .map(|i| t.find(&coords, coords[2 * i] + 0.01, coords[2 * i + 1] - 0.02, 0))
                .collect();
            g.val(&format!("{n}/find"), &finds);
            let finds_with: Vec<Option<usize>> =
                (0..count.min(10)).map(|i| t.find_with(&coords, &inedges, 0.5, 0.5, i)).collect();
            g.val(&format!("{n}/find_with"), &finds_with);
            let mut around = Vec::new();
            if let Some(e) = inedges.iter().position(|&e| e >= 0) {
                t.for_each_triangle_around(inedges[e] as usize, |x| around.push(x));
            }
            g.val(&format!("{n}/for_each_triangle_around"), &around);
            g.val(&format!("{n}/check"), &check_triangulation(&coords, &t));
            let mut r = t.clone();
            r.reverse_orientation();
            g.put(&format!("{n}/reversed"), h_tri(&r));
            g.res(
                &format!("{n}/from_triangles"),
                Triangulation::from_triangles(count, t.triangles.clone(), Orientation::CounterClockwise),
                |g, n, u| g.put(n, h_tri(&u)),
            );
            g.res(
                &format!("{n}/from_parts"),
                Triangulation::from_parts(
                    count,
                    t.triangles.clone(),
                    t.halfedges.clone(),
                    t.hull.clone(),
                    Orientation::CounterClockwise,
                ),
                |g, n, u| g.put(n, h_tri(&u)),
            );
        });
        g.res(
            &format!("triangulate_oriented/{name}/cw"),
            triangulate_oriented(&coords, Orientation::Clockwise),
            |g, n, t| g.put(n, h_tri(&t)),
        );
        let bounds = [-1.0, -1.0, 11.0, 11.0];
        if let Ok(t) = triangulate(&coords) {
            g.res(&format!("voronoi/{name}"), voronoi(&coords, &t, bounds), |g, n, v| {
                let cells: Vec<Vec<[f64; 2]>> = (0..v.len()).map(|i| v.cell(i)).collect();
                g.put(
                    n,
                    fields!(H::new(), v; circumcenters, cell_coords, offsets, bounds)
                        .f("orientation", &v.orientation())
                        .f("len", &v.len())
                        .f("cells", &cells),
                );
            });
            let cw = triangulate_oriented(&coords, Orientation::Clockwise).unwrap();
            g.res(&format!("voronoi/{name}/cw"), voronoi(&coords, &cw, [-7.0, -6.0, 8.0, 9.0]), |g, n, v| {
                g.put(
                    n,
                    fields!(H::new(), v; circumcenters, cell_coords, offsets, bounds)
                        .f("orientation", &v.orientation()),
                )
            });
        }
        if !coords.is_empty() {
            let tree = KdTree::new(&coords);
            let q: Vec<Option<(usize, f64)>> =
                (0..20).map(|i| tree.nearest([i as f64 * 0.37 - 1.0, 5.0 - i as f64 * 0.29])).collect();
            g.val(&format!("kdtree/{name}"), &(tree.len(), q));
        }
    }
}

fn reconstruction_2d(g: &mut Golden) {
    let mut sets: Vec<(String, Vec<f64>)> = point_sets().into_iter().map(|(n, c)| (n.to_string(), c)).collect();
    for (name, cs) in curves() {
        sets.push((format!("curve-{name}"), cs.iter().flat_map(|c| c.points.clone()).collect()));
    }
    for (name, coords) in &sets {
        g.res(&format!("crust/{name}"), crust(coords), |g, n, r| g.put(n, h_recon(&r)));
        g.res(&format!("nn_crust/{name}"), nn_crust(coords), |g, n, r| g.put(n, h_recon(&r)));
        g.res(&format!("crust_stages/{name}"), crust_stages(coords), |g, n, s| {
            g.put(
                n,
                fields!(H::new().g("delaunay", h_tri(&s.delaunay)).g("combined", h_tri(&s.combined)).g("result", h_recon(&s.result)),
                    s; voronoi_vertices, combined_points, kept, discarded),
            )
        });
        g.res(&format!("crust_with_delaunay/{name}"), crust_with_delaunay(coords), |g, n, s| {
            g.put(n, fields!(H::new().g("result", h_recon(&s.result)).g("delaunay", h_tri(&s.delaunay)), s; voronoi_vertices))
        });
    }
    for (name, cs) in curves() {
        g.put(
            &format!("curve/{name}"),
            cs.iter().fold(H::new(), |h, c| {
                fields!(h, c; points, closed)
                    .f("len", &c.len())
                    .f("edge_count", &c.edge_count())
                    .f("length", &c.length())
                    .f("is_simple", &c.is_simple())
                    .f("contains", &[c.contains([0.0, 0.0]), c.contains([0.9, 0.1]), c.contains([5.0, 5.0])])
            }),
        );
        g.put(
            &format!("curve/{name}/resampled"),
            cs.iter().fold(H::new(), |h, c| h.f("points", &c.resampled(37).points)),
        );
        g.res(&format!("medial_axis/{name}"), medial_axis(&cs), |g, n, m| g.put(n, h_medial(&m)));
        g.res(&format!("lfs/{name}"), crustmesh::lfs::lfs(&cs), |g, n, l| g.val(n, &l));
        g.res(&format!("feature_size/{name}"), FeatureSize::new(&cs), |g, n, f| {
            let probes: Vec<[f64; 2]> =
                (0..25).map(|i| [(i % 5) as f64 * 0.5 - 1.0, (i / 5) as f64 * 0.4 - 0.8]).collect();
            let at: Vec<f64> = probes.iter().map(|&p| f.at(p)).collect();
            let nearest: Vec<(usize, f64)> = probes.iter().map(|&p| f.nearest(p, 0)).collect();
            let along: Vec<Vec<f64>> = cs.iter().map(|c| f.along(c)).collect();
            g.put(
                n,
                H::new()
                    .f("at", &at)
                    .f("nearest", &nearest)
                    .f("along", &along)
                    .g("medial_axis", h_medial(f.medial_axis())),
            );
            for (eps, opts) in [
                (0.5, SampleOptions::default()),
                (0.25, SampleOptions::default()),
                (0.4, SampleOptions { min_spacing: 0.05, safety: 0.9 }),
            ] {
                let tag = format!("{eps}-{}-{}", opts.min_spacing, opts.safety);
                g.res(&format!("epsilon_sample/{name}/{tag}"), epsilon_sample(&cs, eps, &opts), |g, n, s| {
                    g.put(n, h_sample(&s));
                    g.res(&format!("sampling_epsilon/{name}/{tag}"), sampling_epsilon(&s.points, &cs), |g, n, e| {
                        g.val(n, &e)
                    });
                    g.res(
                        &format!("sampling_epsilon_with/{name}/{tag}"),
                        sampling_epsilon_with(&s.points, &cs, &f),
                        |g, n, e| g.val(n, &e),
                    );
                });
                g.res(
                    &format!("epsilon_sample_with/{name}/{tag}"),
                    epsilon_sample_with(&cs, eps, &opts, &f),
                    |g, n, s| g.put(n, h_sample(&s)),
                );
            }
        });
    }
    // Freehand curves: a jittered drawn circle, closed and open.
    let mut rng = Rng(17);
    let drawn: Vec<f64> = (0..80)
        .flat_map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 80.0;
            let r = 1.0 + 0.03 * (rng.f64() - 0.5);
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    for (closed, passes, n) in [(true, 2, 50), (false, 0, 30), (true, 5, 64)] {
        g.res(
            &format!("curve/freehand/{closed}-{passes}-{n}"),
            Curve::freehand(&drawn, closed, passes, n),
            |g, name, c| g.put(name, fields!(H::new(), c; points, closed)),
        );
    }
    let r = Reconstruction::from_edges(6, vec![[3, 1], [1, 0], [0, 3], [4, 5], [5, 4], [2, 2]]);
    g.put(
        "reconstruction/from_edges",
        h_recon(&r).f("edge_count", &r.edge_count()).f("has_edge", &[r.has_edge(1, 3), r.has_edge(0, 4)]),
    );
    g.res("curve/new", Curve::new(drawn[..20].to_vec(), false), |g, n, c| {
        g.put(n, fields!(H::new(), c; points, closed))
    });
}

fn refine_options() -> Vec<(&'static str, RefineOptions)> {
    let d = RefineOptions::default;
    vec![
        ("default", d()),
        ("a30", RefineOptions { min_angle: 30.0, ..d() }),
        ("a33", RefineOptions { min_angle: 33.0, ..d() }),
        ("a0-area", RefineOptions { min_angle: 0.0, max_area: 0.02, ..d() }),
        ("a25-area", RefineOptions { min_angle: 25.0, max_area: 0.05, ..d() }),
        ("circumcenters", RefineOptions { min_angle: 30.0, off_centers: false, ..d() }),
        ("circle", RefineOptions { min_angle: 30.0, encroachment: Encroachment::Circle, ..d() }),
        ("worst-first", RefineOptions { min_angle: 30.0, order: Order::WorstFirst, ..d() }),
        (
            "worst-circle-cc",
            RefineOptions {
                min_angle: 28.0,
                order: Order::WorstFirst,
                encroachment: Encroachment::Circle,
                off_centers: false,
                ..d()
            },
        ),
        (
            "size",
            RefineOptions { size: Some(Rc::new(|p: [f64; 2]| 0.002 + 0.05 * (p[0] * p[0] + p[1] * p[1]))), ..d() },
        ),
        ("budget", RefineOptions { min_angle: 33.0, max_steiner: 7, ..d() }),
    ]
}

fn meshing_2d(g: &mut Golden) {
    use crustmesh::check::check_mesh;
    use crustmesh::ruppert::triangulate_polygon;
    for (dname, pslg) in domains() {
        g.res(&format!("pslg/{dname}/validated"), pslg.validated(), |g, n, p| {
            g.put(n, fields!(H::new(), p; vertices, segments, holes, regions).f("vertex_count", &p.vertex_count()))
        });
        g.res(&format!("pslg/{dname}/validated_with_sources"), pslg.validated_with_sources(), |g, n, (p, s)| {
            g.put(n, fields!(H::new(), p; vertices, segments, holes, regions).f("sources", &s))
        });
        g.res(&format!("constrained/{dname}"), constrained(&pslg), |g, n, m| put_mesh(g, n, &m));
        g.res(&format!("conforming/{dname}"), conforming(&pslg, 10_000), |g, n, m| put_mesh(g, n, &m));
        g.res(&format!("conforming/{dname}/budget3"), conforming(&pslg, 3), |g, n, m| put_mesh(g, n, &m));
        for (oname, o) in refine_options() {
            g.res(&format!("refine/{dname}/{oname}"), refine(&pslg, &o), |g, n, m| {
                put_mesh(g, n, &m);
                g.val(&format!("{n}/check_mesh"), &check_mesh(&pslg, &m));
                g.val(&format!("{n}/area"), &m.area());
                g.put(&format!("{n}/quality"), h_quality(&quality(&m, None)));
            });
        }
    }
    // A quality report against a target size.
    let m = refine(&holed(), &RefineOptions { max_area: 0.02, ..Default::default() }).unwrap();
    let target = |_t: usize, p: [f64; 2]| 0.01 + 0.01 * p[0];
    g.put("quality/holed/target", h_quality(&quality(&m, Some(&target))));

    // The refiner step by step: the event list, and the mesh midway.
    for (dname, pslg) in [("holed", holed()), ("wedge-regions", wedge_regions()), ("l-shape", l_shape())] {
        for (oname, o) in [
            ("a30", RefineOptions { min_angle: 30.0, ..Default::default() }),
            (
                "cc-circle",
                RefineOptions {
                    min_angle: 25.0,
                    off_centers: false,
                    encroachment: Encroachment::Circle,
                    ..Default::default()
                },
            ),
        ] {
            g.res(&format!("refiner/{dname}/{oname}"), Refiner::new(&pslg, o), |g, n, mut r| {
                let mut events: Vec<Event> = Vec::new();
                let mut midway = None;
                while !r.is_done() {
                    events.push(r.step());
                    if events.len() == 10 {
                        midway = Some(r.mesh());
                    }
                    assert!(events.len() < 100_000, "{n}: the refiner does not end");
                }
                events.push(r.step());
                g.val(&format!("{n}/events"), &events);
                if let Some(m) = midway {
                    put_mesh(g, &format!("{n}/midway"), &m);
                }
                let s = r.stats().clone();
                g.put(
                    &format!("{n}/refiner-stats"),
                    fields!(H::new(), s; complete, min_angle, max_angle, angle_histogram,
                    steiner_points, unfixed, unfixed_corners, segment_splits, rejected),
                );
                put_mesh(g, &format!("{n}/final"), &r.mesh());
            });
        }
    }
    g.res(
        "refiner/square/run",
        Refiner::new(&square(), RefineOptions { max_area: 0.01, ..Default::default() }),
        |g, n, mut r| {
            r.run();
            put_mesh(g, n, &r.mesh());
        },
    );

    // Polygons with holes, earcut style.
    let outer = [0.0, 0.0, 4.0, 0.0, 4.0, 3.0, 2.0, 4.0, 0.0, 3.0];
    let mut coords = outer.to_vec();
    coords.extend_from_slice(&[1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 1.0]);
    coords.extend_from_slice(&[2.5, 1.0, 3.5, 1.0, 3.0, 2.0]);
    g.res("triangulate_polygon/house-two-holes", triangulate_polygon(&coords, &[5, 9]), |g, n, m| put_mesh(g, n, &m));
    g.res("triangulate_polygon/house", triangulate_polygon(&outer, &[]), |g, n, m| put_mesh(g, n, &m));
    g.res("pslg/polygon/house-two-holes", Pslg::polygon(&coords, &[5, 9]), |g, n, p| {
        g.put(n, fields!(H::new(), p; vertices, segments, holes, regions))
    });
    g.res(
        "mesh2d/from_parts",
        Mesh2D::from_parts(m.vertices.clone(), m.triangles.clone(), m.segments.clone()),
        |g, n, m| put_mesh(g, n, &m),
    );
    let mut measured = m.clone();
    measured.measure();
    put_mesh(g, "mesh2d/measure", &measured);
    g.val("mesh2d/vertex", &(0..5).map(|i| m.vertex(i)).collect::<Vec<_>>());
}

fn smoothing_2d(g: &mut Golden) {
    let base = refine(&holed(), &RefineOptions { max_area: 0.03, ..Default::default() }).unwrap();
    let wedge = refine(&wedge_regions(), &RefineOptions::default()).unwrap();
    let sets = [
        ("default5", SmoothOptions { iterations: 5, ..Default::default() }),
        (
            "slide-uniform",
            SmoothOptions { iterations: 4, boundary: Boundary::Slide, density: Density::Uniform, ..Default::default() },
        ),
        ("free-angles", SmoothOptions { iterations: 3, keep_angle_range: false, tolerance: 0.0, ..Default::default() }),
        ("converge", SmoothOptions { iterations: 60, tolerance: 1e-3, ..Default::default() }),
    ];
    for (mname, mesh) in [("holed", &base), ("wedge-regions", &wedge)] {
        for (oname, o) in &sets {
            g.res(&format!("lloyd/{mname}/{oname}"), lloyd(mesh, o), |g, n, (m, h)| {
                put_mesh(g, n, &m);
                g.put(&format!("{n}/history"), h_history(&h));
            });
            g.res(&format!("odt/{mname}/{oname}"), odt(mesh, o), |g, n, (m, h)| {
                put_mesh(g, n, &m);
                g.put(&format!("{n}/history"), h_history(&h));
            });
        }
        for density in [Density::Uniform, Density::MeshSize] {
            g.res(&format!("cvt_cells/{mname}/{density:?}"), cvt_cells(mesh, density), |g, n, cells| {
                let h = cells.iter().fold(H::new(), |h, c| fields!(h, c; pieces, area, mass, centroid, energy));
                g.put(n, h);
            });
            g.res(&format!("cvt_energy/{mname}/{density:?}"), cvt_energy(mesh, density), |g, n, e| g.val(n, &e));
        }
        g.val(&format!("odt_energy/{mname}"), &odt_energy(mesh));
    }
    // Smoothing a mesh given as arrays only (no segment sources).
    let bare = Mesh2D::from_parts(base.vertices.clone(), base.triangles.clone(), base.segments.clone()).unwrap();
    g.res(
        "lloyd/bare-arrays",
        lloyd(&bare, &SmoothOptions { iterations: 3, boundary: Boundary::Slide, ..Default::default() }),
        |g, n, (m, h)| {
            put_mesh(g, n, &m);
            g.put(&format!("{n}/history"), h_history(&h));
        },
    );

    for (name, pslg, o) in [
        (
            "l-shape/lloyd",
            l_shape(),
            OptimizeOptions {
                rounds: 2,
                steps: 3,
                refine: RefineOptions { max_area: 0.05, ..Default::default() },
                ..Default::default()
            },
        ),
        (
            "holed/odt",
            holed(),
            OptimizeOptions {
                smoothing: Smoothing::Odt,
                rounds: 2,
                steps: 4,
                refine: RefineOptions { min_angle: 28.0, ..Default::default() },
                ..Default::default()
            },
        ),
        (
            "square/default",
            square(),
            OptimizeOptions { refine: RefineOptions { max_area: 0.02, ..Default::default() }, ..Default::default() },
        ),
    ] {
        g.res(&format!("optimize/{name}"), optimize(&pslg, &o), |g, n, (m, phases)| {
            put_mesh(g, n, &m);
            let h = phases.iter().fold(
                H::new(),
                |h, p| fields!(h, p; phase, round, min_angle, max_angle, vertices, triangles, angle_histogram),
            );
            g.put(&format!("{n}/phases"), h);
        });
    }
}

fn structured(g: &mut Golden) {
    let disk = {
        let n = 24u32;
        let v: Vec<f64> = (0..n)
            .flat_map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                [t.cos(), t.sin()]
            })
            .collect();
        let s: Vec<u32> = (0..n).flat_map(|k| [k, (k + 1) % n]).collect();
        Pslg::new(v, s)
    };
    let tri = Pslg::new(vec![0.0, 0.0, 2.0, 0.0, 0.7, 1.5], vec![0, 1, 1, 2, 2, 0]);
    let shapes = [
        ("square", square(), 0.15),
        ("l-shape", l_shape(), 0.2),
        ("holed", holed(), 0.25),
        ("disk", disk, 0.2),
        ("triangle", tri, 0.2),
    ];
    let kinds =
        [StructuredKind::Grid, StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree];
    for (sname, shape, h) in &shapes {
        for kind in kinds {
            if kind == StructuredKind::DeformedGrid && (*sname == "l-shape" || *sname == "holed") {
                continue; // errors, below
            }
            let o = StructuredOptions { size: *h, ..Default::default() };
            g.res(&format!("structured_mesh/{sname}/{kind:?}"), structured_mesh(shape, kind, &o), |g, n, m| {
                put_mesh(g, n, &m)
            });
        }
        g.res(
            &format!("structured_mesh/{sname}/Grid/auto"),
            structured_mesh(shape, StructuredKind::Grid, &StructuredOptions::default()),
            |g, n, m| put_mesh(g, n, &m),
        );
        let o = StructuredOptions { size: *h, ..Default::default() };
        g.res(&format!("advancing_front_steps/{sname}"), advancing_front_steps(shape, &o), |g, n, (m, steps)| {
            put_mesh(g, n, &m);
            let hs = steps.iter().fold(H::new(), |h, s| fields!(h, s; triangle, apex));
            g.put(&format!("{n}/steps"), hs);
            let fronts: Vec<Vec<u32>> = [0, 1, 5, steps.len() / 2, steps.len(), steps.len() + 3]
                .iter()
                .map(|&k| front_after(&m, &steps, k))
                .collect();
            g.val(&format!("{n}/front_after"), &fronts);
        });
        g.res(&format!("quadtree_cells/{sname}"), quadtree_cells(shape, &o), |g, n, c| g.val(n, &c));
    }
}

fn fem(g: &mut Golden) {
    use std::f64::consts::PI;
    let exact = |x: f64, y: f64| (PI * x).sin() * (PI * y).sin() + x * y;
    let rhs = |x: f64, y: f64| 2.0 * PI * PI * (PI * x).sin() * (PI * y).sin();
    let grad = |x: f64, y: f64| [PI * (PI * x).cos() * (PI * y).sin() + y, PI * (PI * x).sin() * (PI * y).cos() + x];
    let square_mesh = refine(&square(), &RefineOptions { max_area: 0.01, ..Default::default() }).unwrap();
    let holed_mesh = refine(&holed(), &RefineOptions { max_area: 0.05, ..Default::default() }).unwrap();
    for (mname, mesh) in [("square", &square_mesh), ("holed", &holed_mesh)] {
        let problem = Poisson::new(&rhs, &exact).with_exact(&exact).with_exact_gradient(&grad);
        for (oname, o) in [
            ("default", SolveOptions::default()),
            ("jacobi", SolveOptions { preconditioner: Preconditioner::Jacobi, ..Default::default() }),
            ("none", SolveOptions { preconditioner: Preconditioner::None, lanczos_steps: 30, ..Default::default() }),
            ("ic0-relax0", SolveOptions { relaxation: 0.0, lanczos_steps: 0, tolerance: 1e-6, ..Default::default() }),
            ("capped", SolveOptions { max_iterations: 3, ..Default::default() }),
        ] {
            g.res(&format!("solve_poisson/{mname}/{oname}"), solve_poisson(mesh, &problem, &o), |g, n, s| {
                g.put(n, h_solution(&s))
            });
        }
        let no_exact = Poisson::new(&rhs, &exact);
        g.res(
            &format!("solve_poisson/{mname}/no-exact"),
            solve_poisson(mesh, &no_exact, &SolveOptions::default()),
            |g, n, s| g.put(n, h_solution(&s)),
        );
        let nv = mesh.vertices.len() / 2;
        let f: Vec<f64> = (0..nv).map(|i| rhs(mesh.vertices[2 * i], mesh.vertices[2 * i + 1])).collect();
        let gv: Vec<f64> = (0..nv).map(|i| exact(mesh.vertices[2 * i], mesh.vertices[2 * i + 1])).collect();
        let pts = error_points(mesh);
        g.val(&format!("error_points/{mname}"), &pts);
        let mut ex = gv.clone();
        ex.extend(pts.chunks_exact(2).map(|p| exact(p[0], p[1])));
        let tab = Poisson::tabulated(&f, &gv).with_exact_values(&ex);
        g.res(
            &format!("solve_poisson/{mname}/tabulated"),
            solve_poisson(mesh, &tab, &SolveOptions::default()),
            |g, n, s| g.put(n, h_solution(&s)),
        );
        g.res(&format!("assemble_poisson/{mname}"), assemble_poisson(mesh, &problem), |g, n, sys| {
            g.put(
                n,
                fields!(H::new().f("row_starts", &sys.matrix.row_starts).f("columns", &sys.matrix.columns).f("values", &sys.matrix.values),
                    sys; rhs, unknown_of_vertex, vertex_of_unknown, boundary_values, on_boundary, used)
                .f("rows", &sys.matrix.rows())
                .f("nonzeros", &sys.matrix.nonzeros())
                .f("diagonal", &sys.matrix.diagonal()),
            );
            let ones = vec![1.0; sys.matrix.rows()];
            let mut y = vec![0.0; sys.matrix.rows()];
            sys.matrix.mul(&ones, &mut y);
            g.val(&format!("{n}/mul"), &y);
            for (oname, o) in [
                ("ic", SolveOptions::default()),
                ("jacobi", SolveOptions { preconditioner: Preconditioner::Jacobi, ..Default::default() }),
                ("none", SolveOptions { preconditioner: Preconditioner::None, ..Default::default() }),
            ] {
                let mut x = vec![0.0; sys.matrix.rows()];
                let rep = conjugate_gradient(&sys.matrix, &sys.rhs, &mut x, &o);
                g.put(
                    &format!("conjugate_gradient/{mname}/{oname}"),
                    fields!(H::new(), rep; iterations, converged, residual, preconditioner, alphas, betas).f("x", &x).f("expand", &sys.expand(&x)),
                );
                if oname == "none" {
                    let (d, e) = lanczos_from_cg(&rep.alphas, &rep.betas);
                    g.val(&format!("lanczos_from_cg/{mname}"), &(&d, &e, tridiagonal_extremes(&d, &e)));
                }
            }
            let (d, e) = lanczos(&sys.matrix, 40, 1e-6);
            g.val(&format!("lanczos/{mname}"), &(&d, &e, tridiagonal_extremes(&d, &e)));
            let (d, e) = lanczos(&sys.matrix, 15, 0.0);
            g.val(&format!("lanczos/{mname}/15-steps"), &(&d, &e));
        });
    }
    g.val("tridiagonal_extremes/fixed", &tridiagonal_extremes(&[2.0, 2.0, 2.0, 2.0], &[-1.0, -1.0, -1.0]));
}

fn point_sets_3d() -> Vec<(&'static str, Vec<f64>)> {
    let mut rng = Rng(0x1234_5678);
    let random = rng.points(120, 3, -1.0, 1.0);
    let grid: Vec<f64> = (0..64).flat_map(|i| [(i % 4) as f64, ((i / 4) % 4) as f64, (i / 16) as f64]).collect();
    let mut dupes = rng.points(20, 3, 0.0, 1.0);
    dupes.extend_from_within(0..15);
    let coplanar: Vec<f64> = (0..10).flat_map(|i| [i as f64 * 0.3, (i * i) as f64 * 0.1, 0.0]).collect();
    vec![
        ("random120", random),
        ("grid4", grid),
        ("duplicates", dupes),
        ("coplanar", coplanar),
        ("sphere", poisson_disk(&SurfaceShape::Sphere { radius: 1.0 }, 150, 1).unwrap()),
        ("empty", vec![]),
    ]
}

fn space_3d(g: &mut Golden) {
    use crustmesh::delaunay3d::{check, Location};
    let shapes = [
        ("sphere", SurfaceShape::Sphere { radius: 1.5 }),
        ("ellipsoid", SurfaceShape::Ellipsoid { a: 2.0, b: 1.0, c: 0.7 }),
        ("torus", SurfaceShape::Torus { major: 2.0, minor: 0.7 }),
    ];
    for (sname, s) in &shapes {
        g.val(
            &format!("sampling3d/{sname}/measures"),
            &(s.genus(), s.area(), s.volume(), s.distance([0.3, 0.2, 0.1]), s.distance([3.0, 0.0, 0.0])),
        );
    }
    for (name, coords) in point_sets_3d() {
        g.res(&format!("delaunay3d/{name}"), delaunay3d(&coords), |g, n, m| {
            g.put(n, h_tetmesh(&m));
            g.val(&format!("{n}/check"), &check(&coords, &m));
            g.res(&format!("poles_from_mesh/{name}"), poles_from_mesh(&m), |g, n, p| {
                g.put(n, h_poles(&p).f("pole_set", &p.pole_set(&coords)).f("len", &p.len()))
            });
        });
        g.res(&format!("poles/{name}"), poles(&coords), |g, n, p| g.put(n, h_poles(&p)));
    }
    // The incremental tetrahedralization.
    let mut rng = Rng(99);
    let start = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    g.res("delaunay3d_incremental/random", Delaunay3d::new(&start), |g, n, mut dt| {
        let mut ids = Vec::new();
        for i in 0..80 {
            let p = if i % 10 == 9 {
                [(i % 3) as f64 * 0.5, 0.5, 0.25] // some exactly coplanar / repeated
            } else {
                [rng.range(-0.5, 1.5), rng.range(-0.5, 1.5), rng.range(-0.5, 1.5)]
            };
            ids.push(dt.insert(p).map_err(|e| e.to_string()));
        }
        ids.push(dt.insert([1.0, 0.0, 0.0]).map_err(|e| e.to_string()));
        g.val(&format!("{n}/ids"), &ids);
        let mesh = dt.to_mesh();
        g.put(&format!("{n}/to_mesh"), h_tetmesh(&mesh));
        let mut tets: Vec<[u32; 4]> = dt.tetrahedra().collect();
        tets.sort_unstable();
        g.val(&format!("{n}/tetrahedra"), &tets);
        let probes: Vec<[f64; 3]> =
            vec![[0.2, 0.2, 0.2], [5.0, 5.0, 5.0], [1.0, 0.0, 0.0], [0.5, 0.5, 0.25], [0.9, 0.1, 0.4]];
        let locs: Vec<Location> = probes.iter().map(|&p| dt.locate(p)).collect();
        let locs_near: Vec<Location> = probes.iter().map(|&p| dt.locate_near(p, 3)).collect();
        let conflicts: Vec<Vec<[u32; 4]>> = probes.iter().map(|&p| dt.conflicts(p)).collect();
        let conflicts_near: Vec<Vec<[u32; 4]>> = probes.iter().map(|&p| dt.conflicts_near(p, 5)).collect();
        g.val(&format!("{n}/locate"), &(locs, locs_near));
        g.val(&format!("{n}/conflicts"), &(conflicts, conflicts_near));
        let around = dt.tetrahedra_around(4);
        let t0 = tets[0];
        g.val(
            &format!("{n}/queries"),
            &(
                dt.len(),
                dt.is_empty(),
                dt.vertex(3),
                dt.vertex(10_000),
                around,
                dt.has_edge(0, 1),
                dt.has_edge(0, 80),
                dt.has_face(t0[0], t0[1], t0[2]),
                dt.has_tetrahedron(t0),
            ),
        );
        g.val(&format!("{n}/check"), &check(&mesh.vertices, &mesh));
    });
    g.res(
        "delaunay3d_incremental/from-flat",
        Delaunay3d::new(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]),
        |g, n, mut dt| {
            let before = dt.locate([0.1, 0.1, 0.0]);
            let ids: Vec<u32> =
                [[0.3, 0.3, 0.0], [0.2, 0.1, 0.5], [0.6, 0.6, -0.4]].iter().map(|&p| dt.insert(p).unwrap()).collect();
            g.put(n, h_tetmesh(&dt.to_mesh()).f("before", &before).f("ids", &ids));
        },
    );

    // Surface reconstruction from samples.
    let sample_sets = [
        ("sphere", poisson_disk(&SurfaceShape::Sphere { radius: 1.5 }, 200, 3).unwrap()),
        ("ellipsoid", poisson_disk(&SurfaceShape::Ellipsoid { a: 2.0, b: 1.0, c: 0.7 }, 250, 4).unwrap()),
        ("torus", poisson_disk(&SurfaceShape::Torus { major: 2.0, minor: 0.7 }, 400, 5).unwrap()),
    ];
    for (sname, coords) in &sample_sets {
        g.val(&format!("poisson_disk/{sname}"), coords);
        for (oname, o) in [
            ("default", Crust3dOptions::default()),
            ("stages", Crust3dOptions { stages: true, ..Default::default() }),
            ("loose", Crust3dOptions { normal_angle: 1.6, close_holes: 0, sharp_angle: 6.0, stages: true }),
        ] {
            g.res(&format!("crust3d/{sname}/{oname}"), crust3d(coords, &o), |g, n, r| put_recon3d(g, n, &r));
        }
        for (oname, o) in [
            ("default", CoconeOptions::default()),
            ("stages", CoconeOptions { stages: true, ..Default::default() }),
            ("wide", CoconeOptions { theta: 0.6, close_holes: 8, stages: true, ..Default::default() }),
        ] {
            g.res(&format!("cocone/{sname}/{oname}"), cocone(coords, &o), |g, n, r| put_recon3d(g, n, &r));
        }
    }
    g.res("poisson_disk/sphere/seed2", poisson_disk(&SurfaceShape::Sphere { radius: 1.0 }, 60, 2), |g, n, c| {
        g.val(n, &c)
    });

    // Manifold extraction on the crust's candidates, hole closing and pinch removal.
    let coords = &sample_sets[0].1;
    let r = crust3d(coords, &Crust3dOptions { stages: true, ..Default::default() }).unwrap();
    let st = r.stages.as_ref().unwrap();
    for sharp in [manifold::SHARP_ANGLE, 5.0, 6.2] {
        let e = manifold::extract(coords, &st.filtered, sharp);
        g.put(&format!("manifold/extract/sphere/{sharp}"), fields!(H::new(), e; triangles, pruned));
    }
    let e = manifold::extract(coords, &st.candidates, manifold::SHARP_ANGLE);
    g.put("manifold/extract/sphere/candidates", fields!(H::new(), e; triangles, pruned));
    let ico = polyhedron::icosphere(1.0, 2);
    let mut holey = ico.triangles.clone();
    holey.drain(0..3);
    holey.drain(30..36);
    let mut closed = holey.clone();
    let closed_count = manifold::close_holes(&ico.vertices, &mut closed, 6);
    g.val("manifold/close_holes/icosphere", &(closed_count, &closed));
    let mut closed3 = holey.clone();
    let c3 = manifold::close_holes(&ico.vertices, &mut closed3, 3);
    g.val("manifold/close_holes/icosphere/max3", &(c3, &closed3));
    g.put("manifold/check/icosphere-holes", h_manifold(&manifold::check(ico.vertices.len() / 3, &holey)));
    g.val(
        "manifold/signed_volume",
        &(manifold::signed_volume(&ico.vertices, &ico.triangles), manifold::signed_volume(&ico.vertices, &holey)),
    );
    // Two tetrahedra surfaces sharing one vertex (a pinch), and a bow tie of triangles.
    let mut pinched = vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6];
    let removed = manifold::remove_pinches(7, &mut pinched);
    g.val("manifold/remove_pinches/two-tetrahedra", &(removed, &pinched));
    let mut bowtie = vec![0, 1, 2, 0, 3, 4];
    let removed = manifold::remove_pinches(5, &mut bowtie);
    g.val("manifold/remove_pinches/bowtie", &(removed, &bowtie));
    g.put(
        "manifold/check/pinched",
        h_manifold(&manifold::check(7, &[0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6])),
    );
}

fn polyhedra() -> Vec<(&'static str, Polyhedron)> {
    vec![
        ("cube1", polyhedron::cube(1.0)),
        ("cube3.5", polyhedron::cube(3.5)),
        ("octahedron", polyhedron::octahedron(1.0)),
        ("icosphere1-1", polyhedron::icosphere(1.0, 1)),
        ("icosphere2-2", polyhedron::icosphere(2.0, 2)),
        ("torus", polyhedron::torus(2.0, 0.7, 8, 5)),
        ("wedge30", polyhedron::wedge(30.0)),
        ("wedge120", polyhedron::wedge(120.0)),
    ]
}

fn no_slivers() -> SliverOptions {
    SliverOptions { odt_iterations: 0, perturbation_rounds: 0, exudation_rounds: 0, ..Default::default() }
}

fn meshing_3d(g: &mut Golden) {
    use crustmesh::mesh3d::exudation::check_regular;
    use crustmesh::mesh3d::quality::{corners, dihedral_angles, min_dihedrals, radius_edge, tet_quality, volume};
    for (name, p) in polyhedra() {
        g.put(&format!("polyhedron/{name}"), h_polyhedron(&p));
        g.res(&format!("polyhedron/{name}/validated"), Polyhedron::validated(&p.vertices, &p.triangles), |g, n, v| {
            g.put(n, fields!(H::new(), v; vertices, triangles))
        });
    }
    for (name, p) in [
        ("cube", polyhedron::cube(1.0)),
        ("torus", polyhedron::torus(2.0, 0.7, 8, 5)),
        ("wedge30", polyhedron::wedge(30.0)),
    ] {
        g.res(
            &format!("mesh3d_conforming/{name}/default"),
            mesh3d::conforming(&p, &ConformOptions::default()),
            |g, n, m| put_conforming(g, n, &m),
        );
        let o = ConformOptions {
            split_encroached_subfaces: false,
            merge_coplanar: false,
            protect_below_degrees: 0.0,
            ..Default::default()
        };
        g.res(&format!("mesh3d_conforming/{name}/missing-only"), mesh3d::conforming(&p, &o), |g, n, m| {
            put_conforming(g, n, &m)
        });
    }
    g.res(
        "mesh3d_conforming/torus/budget3",
        mesh3d::conforming(
            &polyhedron::torus(2.0, 0.7, 8, 5),
            &ConformOptions { max_steiner: 3, ..Default::default() },
        ),
        |g, n, m| put_conforming(g, n, &m),
    );

    let d = Mesh3dOptions::default;
    let runs: Vec<(&str, Polyhedron, Mesh3dOptions)> = vec![
        ("cube/default", polyhedron::cube(1.0), d()),
        ("cube/vol0.02", polyhedron::cube(1.0), Mesh3dOptions { max_volume: 0.02, ..d() }),
        (
            "cube/vol0.02-no-slivers",
            polyhedron::cube(1.0),
            Mesh3dOptions { max_volume: 0.02, slivers: no_slivers(), ..d() },
        ),
        ("icosphere1-1/default", polyhedron::icosphere(1.0, 1), d()),
        ("octahedron/re1.5", polyhedron::octahedron(1.0), Mesh3dOptions { radius_edge: 1.5, ..d() }),
        ("wedge60/default", polyhedron::wedge(60.0), d()),
        (
            "torus/odt-only",
            polyhedron::torus(2.0, 0.7, 8, 5),
            Mesh3dOptions {
                slivers: SliverOptions { perturbation_rounds: 0, exudation_rounds: 0, ..Default::default() },
                ..d()
            },
        ),
        (
            "cube/no-quality",
            polyhedron::cube(2.0),
            Mesh3dOptions { radius_edge: f64::INFINITY, boundary_sliver_angle: 0.0, ..d() },
        ),
        ("cube/budget", polyhedron::cube(1.0), Mesh3dOptions { max_steiner: 20, max_volume: 0.01, ..d() }),
        ("cube/vol0.002", polyhedron::cube(1.0), Mesh3dOptions { max_volume: 0.002, ..d() }),
        ("icosphere1-2/vol0.01", polyhedron::icosphere(1.0, 2), Mesh3dOptions { max_volume: 0.01, ..d() }),
        ("icosphere1-2/re1.4", polyhedron::icosphere(1.0, 2), Mesh3dOptions { radius_edge: 1.4, ..d() }),
        ("torus12-6/vol0.004", polyhedron::torus(1.0, 0.4, 12, 6), Mesh3dOptions { max_volume: 0.004, ..d() }),
        ("wedge30/vol0.002", polyhedron::wedge(30.0), Mesh3dOptions { max_volume: 0.002, ..d() }),
        (
            "cube/vol0.005-perturb5",
            polyhedron::cube(1.0),
            Mesh3dOptions {
                max_volume: 0.005,
                slivers: SliverOptions { perturbation_rounds: 5, ..no_slivers() },
                ..d()
            },
        ),
        (
            "icosphere1-2/vol0.01-exude",
            polyhedron::icosphere(1.0, 2),
            Mesh3dOptions { max_volume: 0.01, slivers: SliverOptions { exudation_rounds: 10, ..no_slivers() }, ..d() },
        ),
    ];
    let mut times = Vec::new();
    for (name, p, o) in &runs {
        let t0 = Instant::now();
        let mut progress = Vec::new();
        let r = mesh3d::mesh3d_with_progress(p, o, &mut |e| progress.push((e.stage, e.done, e.total)));
        times.push((name.to_string(), t0.elapsed().as_secs_f64()));
        g.res(&format!("mesh3d/{name}"), r, |g, n, m| {
            put_mesh3d(g, n, &m);
            g.val(&format!("{n}/progress"), &progress);
            g.val(&format!("{n}/check_regular"), &check_regular(&m.vertices, &m.tetrahedra, &m.weights));
            g.put(&format!("{n}/tet_quality10"), h_tet_quality(&tet_quality(&m.vertices, &m.tetrahedra, 10.0)));
            g.val(&format!("{n}/min_dihedrals"), &min_dihedrals(&m.vertices, &m.tetrahedra));
            let per: Vec<([f64; 6], f64, f64)> = (0..m.tetrahedra.len() / 4)
                .take(40)
                .map(|t| {
                    let c = corners(&m.vertices, &m.tetrahedra, t);
                    (dihedral_angles(c), volume(c), radius_edge(c))
                })
                .collect();
            g.val(&format!("{n}/per-tetrahedron"), &per);
            g.res(&format!("{n}/tetrahedron_neighbors"), mesh3d::tetrahedron_neighbors(&m.tetrahedra), |g, n, v| {
                g.val(n, &v)
            });
        });
    }
    if std::env::var_os("CRUSTMESH_GOLDEN_TIMES").is_some() {
        for (n, t) in times {
            eprintln!("  mesh3d {n}: {t:.2} s");
        }
    }
    let plain = mesh3d::mesh3d(&polyhedron::cube(1.0), &Mesh3dOptions::default()).unwrap();
    put_mesh3d(g, "mesh3d/cube/default/plain-call", &plain);
    // check_regular on a mesh with wrong weights: a message.
    let heavy = vec![0.3; plain.vertices.len() / 3];
    g.val("mesh3d/cube/default/check_regular-heavy", &check_regular(&plain.vertices, &plain.tetrahedra, &heavy));
    let flat = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 1e-9]];
    g.val("mesh3d/quality/flat", &(dihedral_angles(flat), volume(flat), radius_edge(flat)));
}

fn formats(g: &mut Golden) {
    let m = refine(&wedge_regions(), &RefineOptions::default()).unwrap();
    let nodes = triangle::NodeFile { coords: m.vertices.clone(), first_index: 1, ..Default::default() };
    let node_text = triangle::write_node(&nodes);
    g.val("formats/triangle/write_node", &node_text);
    g.res("formats/triangle/read_node", triangle::read_node(&node_text), |g, n, f| g.put(n, h_node(&f)));
    let with_markers = "4 2 1 1\n1 0 0 5.5 1\n2 1 0 6.5 1\n3 1 1 7.5 0\n4 0 1 8.5 2 # comment\n";
    g.res("formats/triangle/read_node/attributes-markers", triangle::read_node(with_markers), |g, n, f| {
        g.val(&format!("{n}/rewritten"), &triangle::write_node(&f));
        g.put(n, h_node(&f));
    });
    let ele_text = triangle::write_ele(&m.triangles, 1);
    g.val("formats/triangle/write_ele", &ele_text);
    g.res("formats/triangle/read_ele", triangle::read_ele(&ele_text, 1, m.vertices.len() / 2), |g, n, e| {
        g.put(n, fields!(H::new(), e; triangles, attributes_per_triangle, attributes, first_index))
    });
    let ele_attr = triangle::write_ele_with_attributes(&m.triangles, &m.triangle_attributes, 1, 0);
    g.val("formats/triangle/write_ele_with_attributes", &ele_attr);
    g.res("formats/triangle/read_ele/attributes", triangle::read_ele(&ele_attr, 0, m.vertices.len() / 2), |g, n, e| {
        g.put(n, fields!(H::new(), e; triangles, attributes_per_triangle, attributes, first_index))
    });
    let pslg = holed();
    let poly = triangle::PolyFile {
        nodes: triangle::NodeFile { coords: pslg.vertices.clone(), ..Default::default() },
        segments: pslg.segments.clone(),
        segment_markers: Some((0..pslg.segments.len() as i64 / 2).collect()),
        holes: pslg.holes.clone(),
        regions: vec![0.1, 0.1, 3.0, 0.5],
        nodes_elsewhere: false,
    };
    let poly_text = triangle::write_poly(&poly);
    g.val("formats/triangle/write_poly", &poly_text);
    g.res("formats/triangle/read_poly", triangle::read_poly(&poly_text, None), |g, n, p| {
        g.put(
            n,
            fields!(H::new().g("nodes", h_node(&p.nodes)), p; segments, segment_markers, holes, regions, nodes_elsewhere)
                .f("pslg", &p.pslg().vertices),
        )
    });
    let elsewhere = "0 2 0 0\n3 0\n1 0 1\n2 1 2\n3 2 0\n0\n";
    g.res(
        "formats/triangle/read_poly/nodes-elsewhere",
        triangle::read_poly(elsewhere, Some(triangle::read_node("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n").unwrap())),
        |g, n, p| g.put(n, fields!(H::new().g("nodes", h_node(&p.nodes)), p; segments, segment_markers, holes, regions, nodes_elsewhere)),
    );
    g.res("formats/triangle/read_xy", triangle::read_xy("0 0\n1, 2\n# c\n3.5 -4e-3\n"), |g, n, v| g.val(n, &v));

    let mesh3 = mesh3d::mesh3d(&polyhedron::cube(1.0), &Mesh3dOptions::default()).unwrap();
    let medit = tetmesh::write_medit(&mesh3.vertices, &mesh3.tetrahedra, &mesh3.boundary);
    g.val("formats/tetmesh/write_medit", &medit);
    g.res("formats/tetmesh/read_medit", tetmesh::read_medit(&medit), |g, n, v| g.val(n, &v));
    let tnode = tetmesh::write_tetgen_node(&mesh3.vertices);
    let tele = tetmesh::write_tetgen_ele(&mesh3.tetrahedra);
    g.val("formats/tetmesh/write_tetgen_node", &tnode);
    g.val("formats/tetmesh/write_tetgen_ele", &tele);
    g.res("formats/tetmesh/read_tetgen_node", tetmesh::read_tetgen_node(&tnode), |g, n, (v, first)| {
        g.val(n, &(&v, first));
        g.res("formats/tetmesh/read_tetgen_ele", tetmesh::read_tetgen_ele(&tele, first, v.len() / 3), |g, n, t| {
            g.val(n, &t)
        });
    });

    let ico = polyhedron::icosphere(1.0, 1);
    for (fname, text) in [
        ("off", points3d::write_off(&ico.vertices, &ico.triangles)),
        ("ply", points3d::write_ply(&ico.vertices, &ico.triangles)),
        ("obj", points3d::write_obj(&ico.vertices, &ico.triangles)),
    ] {
        g.val(&format!("formats/points3d/write_{fname}"), &text);
        let fmt = points3d::Format::from_path(&format!("surface.{}", fname.to_uppercase())).unwrap();
        g.res(&format!("formats/points3d/read/{fname}"), points3d::read(text.as_bytes(), fmt), |g, n, s| {
            g.put(n, fields!(H::new(), s; vertices, triangles).f("len", &s.len()))
        });
    }
    g.res(
        "formats/points3d/read_off",
        points3d::read_off("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 1\n"),
        |g, n, s| g.put(n, fields!(H::new(), s; vertices, triangles)),
    );
    g.res(
        "formats/points3d/read_obj",
        points3d::read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1/1 3/1 4/1\nf -4 -1 -3\n"),
        |g, n, s| g.put(n, fields!(H::new(), s; vertices, triangles)),
    );
    g.res(
        "formats/points3d/read_xyz",
        points3d::read_xyz("0 0 0\n1 2 3 # c\n\n-1.5e2 4 5 0.1 0.2 0.3\n"),
        |g, n, v| g.val(n, &v),
    );
    // A binary little-endian PLY with a float vertex list and a uchar/int face list.
    let mut ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
    for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.5, 0.25] {
        ply.extend_from_slice(&v.to_le_bytes());
    }
    ply.push(3);
    for i in [0i32, 1, 2] {
        ply.extend_from_slice(&i.to_le_bytes());
    }
    g.res("formats/points3d/read_ply/binary", points3d::read_ply(&ply), |g, n, s| {
        g.put(n, fields!(H::new(), s; vertices, triangles))
    });
    let paths = ["a.xyz", "b.TXT", "c.pts", "d.ply", "e.off", "f.obj", "g.stl", "noext"];
    g.val("formats/points3d/Format::from_path", &paths.map(points3d::Format::from_path));
}

fn errors(g: &mut Golden) {
    let nan = vec![0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0];
    g.err("triangulate/nan", triangulate(&nan));
    g.err("triangulate/infinity", triangulate(&[0.0, 0.0, 1.0, 0.0, 0.0, f64::INFINITY]));
    g.err("triangulate/odd-length", triangulate(&[0.0, 0.0, 1.0]));
    g.err("triangulate/1e300", triangulate(&[0.0, 0.0, 1.0, 0.0, 0.0, 1e300]));
    g.err("triangulate/1e-300", triangulate(&[0.0, 0.0, 1e-300, 0.0, 0.0, 1.0]));
    g.err("crust/nan", crust(&nan));
    g.err("nn_crust/nan", nn_crust(&nan));
    g.err("crust_stages/nan", crust_stages(&nan));
    let t = triangulate(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]).unwrap();
    g.err("voronoi/inverted-bounds", voronoi(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], &t, [1.0, 1.0, 0.0, 0.0]));
    g.err("voronoi/nan-bounds", voronoi(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], &t, [0.0, f64::NAN, 1.0, 1.0]));
    g.err(
        "triangulation/from_triangles/out-of-range",
        Triangulation::from_triangles(3, vec![0, 1, 5], Orientation::CounterClockwise),
    );
    g.err("curve/new/one-point", Curve::new(vec![1.0, 2.0], false));
    g.err("curve/new/nan", Curve::new(vec![0.0, 0.0, f64::NAN, 1.0, 2.0, 2.0], true));
    g.err("curve/freehand/too-few", Curve::freehand(&[0.0, 0.0, 1.0, 1.0], true, 2, 10));
    let ellipse = vec![Curve::parametric(CurveShape::Ellipse { a: 2.0, b: 1.0 }, 60)];
    g.err("epsilon_sample/epsilon0", epsilon_sample(&ellipse, 0.0, &SampleOptions::default()));
    g.err(
        "epsilon_sample/safety2",
        epsilon_sample(&ellipse, 0.3, &SampleOptions { safety: 2.0, ..Default::default() }),
    );
    g.err(
        "epsilon_sample/negative-spacing",
        epsilon_sample(&ellipse, 0.3, &SampleOptions { min_spacing: -1.0, ..Default::default() }),
    );
    g.err("feature_size/two-points", FeatureSize::new(&[Curve::new(vec![0.0, 0.0, 1.0, 0.0], false).unwrap()]));
    g.err(
        "medial_axis/crossing-curves",
        medial_axis(&[
            Curve::new(vec![0.0, 0.0, 10.0, 0.0], false).unwrap(),
            Curve::new(vec![5.0, -1.0, 5.0, 1.0], false).unwrap(),
        ]),
    );
    g.err(
        "medial_axis/repeated-vertex",
        medial_axis(&[Curve::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0], true).unwrap()]),
    );
    g.err("medial_axis/collinear", medial_axis(&[Curve::new(vec![0.0, 0.0, 1.0, 1.0, 2.0, 2.0], false).unwrap()]));
    g.err(
        "medial_axis/crossing",
        medial_axis(&[Curve::new(vec![0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0], true).unwrap()]),
    );
    g.err("sampling_epsilon/odd", sampling_epsilon(&[0.0, 1.0, 2.0], &ellipse));

    let sq = square();
    g.err("refine/min_angle60", refine(&sq, &RefineOptions { min_angle: 60.0, ..Default::default() }));
    g.err("refine/min_angle-nan", refine(&sq, &RefineOptions { min_angle: f64::NAN, ..Default::default() }));
    g.err("refine/max_area-nan", refine(&sq, &RefineOptions { max_area: f64::NAN, ..Default::default() }));
    g.err(
        "refine/nan-vertex",
        refine(&Pslg::new(vec![0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0], vec![0, 1, 1, 2, 2, 0]), &RefineOptions::default()),
    );
    g.err(
        "refine/segment-out-of-range",
        refine(&Pslg::new(sq.vertices.clone(), vec![0, 1, 1, 9]), &RefineOptions::default()),
    );
    g.err(
        "refine/crossing-segments",
        constrained(&Pslg::new(sq.vertices.clone(), vec![0, 1, 1, 2, 2, 3, 3, 0, 0, 2, 1, 3])),
    );
    g.err("refine/collinear", constrained(&Pslg::new(vec![0.0, 0.0, 1.0, 1.0, 2.0, 2.0], vec![0, 1, 1, 2, 2, 0])));
    g.err("refine/hole-outside", refine(&square().with_holes(vec![5.0, 5.0]), &RefineOptions::default()));
    g.err("refine/odd-segments", constrained(&Pslg::new(sq.vertices.clone(), vec![0, 1, 2])));
    g.err("refine/odd-regions", constrained(&square().with_regions(vec![0.5, 0.5, 1.0])));
    g.err(
        "refiner/new/min_angle-negative",
        Refiner::new(&sq, RefineOptions { min_angle: -5.0, ..Default::default() }).map(|_| ()),
    );
    g.err(
        "triangulate_polygon/nan",
        crustmesh::ruppert::triangulate_polygon(&[0.0, 0.0, 1.0, f64::NAN, 0.0, 1.0], &[]),
    );
    g.err("pslg/polygon/hole-start", Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], &[7]));
    g.err("mesh2d/from_parts/bad-id", Mesh2D::from_parts(vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0], vec![0, 1, 3], vec![]));

    let mesh = refine(&sq, &RefineOptions { max_area: 0.1, ..Default::default() }).unwrap();
    g.err("lloyd/tolerance-negative", lloyd(&mesh, &SmoothOptions { tolerance: -1.0, ..Default::default() }));
    g.err("odt/collinear-tolerance", odt(&mesh, &SmoothOptions { collinear_tolerance: 2.0, ..Default::default() }));
    g.err("lloyd/time-limit-nan", lloyd(&mesh, &SmoothOptions { time_limit_ms: f64::NAN, ..Default::default() }));
    g.err(
        "optimize/bad-refine",
        optimize(
            &sq,
            &OptimizeOptions { refine: RefineOptions { min_angle: 70.0, ..Default::default() }, ..Default::default() },
        ),
    );
    let f = |_: f64, _: f64| 1.0;
    let nanf = |x: f64, _: f64| if x > 0.5 { f64::NAN } else { 0.0 };
    g.err("solve_poisson/nan-rhs", solve_poisson(&mesh, &Poisson::new(&nanf, &f), &SolveOptions::default()));
    g.err(
        "solve_poisson/tolerance-negative",
        solve_poisson(&mesh, &Poisson::new(&f, &f), &SolveOptions { tolerance: -1.0, ..Default::default() }),
    );
    g.err(
        "solve_poisson/relaxation2",
        solve_poisson(&mesh, &Poisson::new(&f, &f), &SolveOptions { relaxation: 2.0, ..Default::default() }),
    );
    g.err(
        "solve_poisson/tabulated-short",
        solve_poisson(&mesh, &Poisson::tabulated(&[1.0], &[1.0]), &SolveOptions::default()),
    );
    g.err(
        "structured_mesh/size-nan",
        structured_mesh(&sq, StructuredKind::Grid, &StructuredOptions { size: f64::NAN, ..Default::default() }),
    );
    g.err(
        "structured_mesh/size-tiny",
        structured_mesh(&sq, StructuredKind::Quadtree, &StructuredOptions { size: 1e-6, ..Default::default() }),
    );
    g.err(
        "structured_mesh/max-triangles0",
        structured_mesh(&sq, StructuredKind::AdvancingFront, &StructuredOptions { size: 0.1, max_triangles: 0 }),
    );
    g.err(
        "structured_mesh/deformed-l-shape",
        structured_mesh(
            &l_shape(),
            StructuredKind::DeformedGrid,
            &StructuredOptions { size: 0.1, ..Default::default() },
        ),
    );
    g.err(
        "structured_mesh/deformed-holed",
        structured_mesh(&holed(), StructuredKind::DeformedGrid, &StructuredOptions { size: 0.1, ..Default::default() }),
    );
    g.err(
        "structured_mesh/open",
        structured_mesh(
            &Pslg::new(sq.vertices.clone(), vec![0, 1, 1, 2]),
            StructuredKind::Grid,
            &StructuredOptions::default(),
        ),
    );

    g.err("delaunay3d/nan", delaunay3d(&[0.0, 0.0, 0.0, 1.0, f64::NAN, 0.0]));
    g.err("delaunay3d/odd-length", delaunay3d(&[0.0, 0.0, 0.0, 1.0]));
    g.err("poles/infinity", poles(&[0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0]));
    g.err(
        "poles_from_mesh/bad-id",
        poles_from_mesh(&TetMesh { vertices: vec![0.0; 12], tetrahedra: vec![0, 1, 2, 9], neighbors: vec![-1; 4] }),
    );
    g.err("delaunay3d_incremental/insert-nan", Delaunay3d::new(&[]).and_then(|mut d| d.insert([f64::NAN, 0.0, 0.0])));
    let cube_pts = polyhedron::cube(1.0).vertices;
    g.err("cocone/theta0", cocone(&cube_pts, &CoconeOptions { theta: 0.0, ..Default::default() }));
    g.err("cocone/sharp-pi", cocone(&cube_pts, &CoconeOptions { sharp_angle: 3.0, ..Default::default() }));
    g.err("crust3d/normal0", crust3d(&cube_pts, &Crust3dOptions { normal_angle: 0.0, ..Default::default() }));
    g.err("crust3d/nan", crust3d(&[0.0, f64::NAN, 0.0], &Crust3dOptions::default()));
    g.err("poisson_disk/torus-minor", poisson_disk(&SurfaceShape::Torus { major: 1.0, minor: 2.0 }, 100, 1));
    g.err("poisson_disk/radius0", poisson_disk(&SurfaceShape::Sphere { radius: 0.0 }, 100, 1));

    let c = polyhedron::cube(1.0);
    let inward: Vec<u32> = c.triangles.chunks_exact(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
    g.err("polyhedron/validated/inward", Polyhedron::validated(&c.vertices, &inward));
    g.err("polyhedron/validated/open", Polyhedron::validated(&c.vertices, &c.triangles[3..]));
    g.err(
        "mesh3d/radius_edge0.5",
        mesh3d::mesh3d(&c, &Mesh3dOptions { radius_edge: 0.5, ..Default::default() }).map(|_| ()),
    );
    g.err(
        "mesh3d/max_volume-negative",
        mesh3d::mesh3d(&c, &Mesh3dOptions { max_volume: -1.0, ..Default::default() }).map(|_| ()),
    );
    g.err(
        "mesh3d/sliver_angle-nan",
        mesh3d::mesh3d(&c, &Mesh3dOptions { sliver_angle: f64::NAN, ..Default::default() }).map(|_| ()),
    );
    g.err(
        "mesh3d/boundary_sliver_angle40",
        mesh3d::mesh3d(&c, &Mesh3dOptions { boundary_sliver_angle: 40.0, ..Default::default() }).map(|_| ()),
    );
    g.err(
        "mesh3d/encroachment_margin",
        mesh3d::mesh3d(
            &c,
            &Mesh3dOptions {
                conform: ConformOptions { encroachment_margin: 0.7, ..Default::default() },
                ..Default::default()
            },
        )
        .map(|_| ()),
    );
    g.err(
        "mesh3d/slivers-step0",
        mesh3d::mesh3d(
            &c,
            &Mesh3dOptions { slivers: SliverOptions { step: 0.0, ..Default::default() }, ..Default::default() },
        )
        .map(|_| ()),
    );
    g.err(
        "mesh3d/slivers-exudation-ratio",
        mesh3d::mesh3d(
            &c,
            &Mesh3dOptions {
                slivers: SliverOptions { exudation_weight_ratio: 0.7, ..Default::default() },
                ..Default::default()
            },
        )
        .map(|_| ()),
    );
    g.err(
        "mesh3d_conforming/protect200",
        mesh3d::conforming(&c, &ConformOptions { protect_below_degrees: 200.0, ..Default::default() }).map(|_| ()),
    );
    g.err(
        "mesh3d/tetrahedron_neighbors/three-on-a-face",
        mesh3d::tetrahedron_neighbors(&[0, 1, 2, 3, 0, 1, 2, 4, 0, 1, 2, 5]),
    );

    // The check helpers' messages on broken results.
    let four = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    let t = triangulate(&four).unwrap();
    let moved = [0.0, 0.0, 1.0, 0.0, 0.9, 0.9, 0.0, 1.0, 0.4, 0.6];
    g.err_string("check/check_triangulation/wrong-points", crustmesh::check::check_triangulation(&moved, &t));
    let flipped = Triangulation::from_triangles(4, vec![0, 2, 1, 0, 3, 2], Orientation::CounterClockwise).unwrap();
    g.err_string("check/check_triangulation/flipped", crustmesh::check::check_triangulation(&four, &flipped));
    let m = constrained(&square()).unwrap();
    g.err_string("check/check_mesh/other-domain", crustmesh::check::check_mesh(&l_shape(), &m));
    let tet = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let mut bad = delaunay3d(&tet).unwrap();
    bad.tetrahedra.swap(0, 1);
    g.err_string("check/delaunay3d/negative", crustmesh::delaunay3d::check(&tet, &bad));
    let mut cube_mesh = mesh3d::mesh3d(&polyhedron::cube(1.0), &Mesh3dOptions::default()).unwrap();
    cube_mesh.weights[12] = 0.4;
    g.err_string(
        "check/exudation/check_regular/heavy-vertex",
        crustmesh::mesh3d::exudation::check_regular(&cube_mesh.vertices, &cube_mesh.tetrahedra, &cube_mesh.weights),
    );

    g.err("formats/triangle/read_node/empty", triangle::read_node(""));
    g.err("formats/triangle/read_node/dim3", triangle::read_node("1 3 0 0\n1 0 0 0\n"));
    g.err("formats/triangle/read_node/truncated", triangle::read_node("3 2 0 0\n1 0 0\n"));
    g.err("formats/triangle/read_node/not-a-number", triangle::read_node("1 2 0 0\n1 x 0\n"));
    g.err("formats/triangle/read_ele/out-of-range", triangle::read_ele("1 3 0\n1 1 2 9\n", 1, 3));
    g.err("formats/triangle/read_poly/no-nodes", triangle::read_poly("0 2 0 0\n0 0\n0\n", None));
    g.err("formats/triangle/read_xy/nan", triangle::read_xy("0 0\nnan 1\n"));
    g.err("formats/tetmesh/read_medit/empty", tetmesh::read_medit(""));
    g.err("formats/tetmesh/read_tetgen_node/bad", tetmesh::read_tetgen_node("2 3 0 0\n0 0 0 0\n"));
    g.err("formats/tetmesh/read_tetgen_ele/out-of-range", tetmesh::read_tetgen_ele("1 4 0\n0 0 1 2 7\n", 0, 4));
    g.err("formats/points3d/read_off/bad-header", points3d::read_off("FOO\n"));
    g.err("formats/points3d/read_ply/truncated", points3d::read_ply(b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n"));
    g.err("formats/points3d/read_obj/bad-index", points3d::read_obj("v 0 0 0\nf 1 2 3\n"));
    g.err("formats/points3d/read_xyz/two-fields", points3d::read_xyz("1 2\n"));
    g.err("formats/points3d/read/not-utf8", points3d::read(&[0xff, 0xfe, 0x00], points3d::Format::Xyz));
}

fn constants(g: &mut Golden) {
    use crustmesh::structured as st;
    g.val(
        "constants",
        &(
            crustmesh::delaunay::EMPTY,
            crustmesh::delaunay::MAX_POINTS,
            crustmesh::predicates::MAX_COORDINATE,
            crustmesh::predicates::MIN_COORDINATE,
            crustmesh::ruppert::SMALL_INPUT_ANGLE,
            crustmesh::off_center::OFF_CENTER_FACTOR,
            crustmesh::fem::PIVOT_FLOOR,
            crustmesh::fem::NOT_UNKNOWN,
        ),
    );
    g.val(
        "constants/more",
        &(
            crustmesh::manifold::SHARP_ANGLE,
            crustmesh::crust3d::CLOSE_HOLES,
            crustmesh::delaunay3d::FACES,
            crustmesh::mesh3d::quality::EDGES,
            crustmesh::check::SEGMENT_TOLERANCE,
            crustmesh::check::SEGMENT_ROUNDING_ULPS,
        ),
    );
    g.val(
        "constants/structured",
        &(
            st::DEFAULT_MAX_TRIANGLES,
            st::AUTO_SIZE_DIVISIONS,
            st::QUADTREE_CLEARANCE,
            st::QUADTREE_MAX_CELL_FACTOR,
            st::MAX_SMOOTHING_SWEEPS,
            [st::EDGE_CLEARANCE, st::FALLBACK_MIN_ANGLE, st::LOWER_APEX, st::MAX_GROWTH, st::MIN_GROWTH],
            [
                st::NEAR_VERTEX_FACTOR,
                st::NEW_EDGE_CLEARANCE,
                st::SEARCH_FACTOR,
                st::VERTEX_CLEARANCE,
                st::MAX_STEPS_FACTOR,
            ],
            st::MAX_PASSES,
        ),
    );
    // The option defaults (field by field: the option structs may be reorganised).
    let r = RefineOptions::default();
    let s = SmoothOptions::default();
    let so = SolveOptions::default();
    let m = Mesh3dOptions::default();
    let o = OptimizeOptions::default();
    let h = fields!(H::new(), r; min_angle, max_area, off_centers, max_steiner, encroachment, order)
        .f("size", &r.size.is_some());
    let h =
        fields!(h, s; iterations, tolerance, boundary, keep_angle_range, collinear_tolerance, density, time_limit_ms);
    let h = fields!(h, so; tolerance, max_iterations, preconditioner, relaxation, lanczos_steps, lanczos_tolerance);
    let h = fields!(h, o; smoothing, steps, rounds);
    let h = fields!(h, m; radius_edge, max_volume, max_steiner, max_passes, sliver_angle, boundary_sliver_angle);
    let h = fields!(h, m.conform; max_steiner, split_encroached_subfaces, encroachment_margin, protect_below_degrees, merge_coplanar);
    let h = fields!(h, m.slivers; odt_iterations, perturbation_rounds, target_angle, odt_tolerance, step, guard_margin,
        exudation_rounds, exudation_weight_ratio);
    let c3 = Crust3dOptions::default();
    let co = CoconeOptions::default();
    let sa = SampleOptions::default();
    let h = fields!(h, c3; normal_angle, sharp_angle, close_holes, stages);
    let h = fields!(h, co; theta, sharp_angle, close_holes, stages);
    let h = fields!(h, sa; min_spacing, safety);
    let h = fields!(h, StructuredOptions::default(); size, max_triangles);
    g.put("defaults", h);
}

// ---------------------------------------------------------------------------------------------

fn golden_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/outputs.txt")
}

#[test]
fn every_public_result_matches_its_golden_hash() {
    let started = Instant::now();
    let mut g = Golden::new();
    g.section("constants");
    constants(&mut g);
    g.section("predicates");
    predicates_2d(&mut g);
    predicates_3d(&mut g);
    g.section("geometry");
    geometry(&mut g);
    g.section("delaunay");
    delaunay_2d(&mut g);
    g.section("reconstruction");
    reconstruction_2d(&mut g);
    g.section("meshing");
    meshing_2d(&mut g);
    g.section("smoothing");
    smoothing_2d(&mut g);
    g.section("structured");
    structured(&mut g);
    g.section("fem");
    fem(&mut g);
    g.section("space");
    space_3d(&mut g);
    g.section("mesh3d");
    meshing_3d(&mut g);
    g.section("formats");
    formats(&mut g);
    g.section("errors");
    errors(&mut g);
    g.section("");
    if std::env::var_os("CRUSTMESH_GOLDEN_TIMES").is_some() {
        for (name, t) in &g.times {
            eprintln!("golden section {name}: {t:.2} s");
        }
        eprintln!("golden: {} cases in {:.2} s", g.lines.len(), started.elapsed().as_secs_f64());
    }

    let text: String = g.lines.iter().map(|(name, hash)| format!("{name} {hash:016x}\n")).collect();
    let path = golden_path();
    if std::env::var("CRUSTMESH_BLESS").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &text).unwrap();
        eprintln!("golden: wrote {} cases to {}", g.lines.len(), path.display());
        return;
    }
    let stored = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (CRUSTMESH_BLESS=1 writes it)", path.display()));
    let mut expected = BTreeMap::new();
    for (i, line) in stored.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let (name, hash) =
            line.rsplit_once(' ').unwrap_or_else(|| panic!("{}:{}: not `name hash`", path.display(), i + 1));
        let hash = u64::from_str_radix(hash, 16).unwrap_or_else(|_| panic!("{}:{}: bad hash", path.display(), i + 1));
        expected.insert(name.to_string(), hash);
    }
    let mut report = Vec::new();
    for (name, hash) in &g.lines {
        match expected.get(name) {
            Some(h) if h == hash => {}
            Some(h) => report.push(format!("  differs: {name} (golden {h:016x}, now {hash:016x})")),
            None => report.push(format!("  new:     {name} {hash:016x}")),
        }
    }
    for name in expected.keys().filter(|n| !g.lines.contains_key(*n)) {
        report.push(format!("  missing: {name}"));
    }
    let differing = report.iter().filter(|l| l.starts_with("  differs")).count();
    assert!(
        report.is_empty(),
        "{} of {} golden cases changed ({differing} differ, the rest new or missing):\n{}\n\
         (CRUSTMESH_BLESS=1 rewrites {} when a change is intended)",
        report.len(),
        expected.len(),
        report.join("\n"),
        path.display()
    );
}
