//! Byte decoders and checks shared by the fuzz targets (fuzz/README.md).
//!
//! Inputs are decoded by hand from the fuzzer's bytes so that degenerate geometry is common:
//! coordinates come mostly from a small integer grid (duplicates, collinear and cocircular points
//! everywhere), times a per-input scale (1, 0.1, tiny, huge, near the exact predicates' limits),
//! sometimes nudged by a few ulps, sometimes raw f64 bits (NaN, infinities, subnormals).

use crustmesh::predicates::orient2d;
use crustmesh::{Mesh2D, Pslg};

/// A cursor over the fuzzer's bytes; reads past the end give zeros.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
    /// The grid's scale for this input.
    pub scale: f64,
}

/// The scales a grid coordinate is multiplied by (chosen by the input's first byte).
pub const SCALES: [f64; 12] = [1.0, 1.0, 1.0, 0.1, 1e-3, 3.0, 1e9, 1e-9, 1e30, 1e-30, 1e59, 1e-40];

impl<'a> Bytes<'a> {
    /// A reader whose first byte picks the scale.
    pub fn new(data: &'a [u8]) -> Bytes<'a> {
        let mut b = Bytes { data, pos: 0, scale: 1.0 };
        b.scale = SCALES[b.u8() as usize % SCALES.len()];
        b
    }

    /// A reader without a scale byte (scale 1).
    pub fn raw(data: &'a [u8]) -> Bytes<'a> {
        Bytes { data, pos: 0, scale: 1.0 }
    }

    /// Bytes left.
    pub fn left(&self) -> usize {
        self.data.len().saturating_sub(self.pos)
    }

    /// The rest of the bytes.
    pub fn rest(&mut self) -> &'a [u8] {
        let r = &self.data[self.pos.min(self.data.len())..];
        self.pos = self.data.len();
        r
    }

    /// One byte (0 past the end).
    pub fn u8(&mut self) -> u8 {
        let v = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        v
    }

    /// A bool.
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    /// Eight bytes as f64 bits.
    pub fn f64_bits(&mut self) -> f64 {
        let mut b = [0u8; 8];
        for x in b.iter_mut() {
            *x = self.u8();
        }
        f64::from_le_bytes(b)
    }

    /// An integer in `0..=max` (one byte, or two when `max > 255`).
    pub fn below(&mut self, max: usize) -> usize {
        let v = if max > 255 { (self.u8() as usize) << 8 | self.u8() as usize } else { self.u8() as usize };
        v % (max + 1)
    }

    /// A fraction in [0, 1] (one byte).
    pub fn unit(&mut self) -> f64 {
        self.u8() as f64 / 255.0
    }

    /// A grid value (-8..=23) times the scale.
    pub fn grid(&mut self) -> f64 {
        ((self.u8() % 32) as f64 - 8.0) * self.scale
    }

    /// A coordinate: mostly a grid value, sometimes nudged by a few ulps, sometimes raw bits.
    pub fn coord(&mut self) -> f64 {
        let tag = self.u8();
        if tag < 224 {
            ((tag % 32) as f64 - 8.0) * self.scale
        } else if tag < 244 {
            let v = self.grid();
            let k = (self.u8() % 7) as i64 - 3;
            nudge(v, k)
        } else {
            self.f64_bits()
        }
    }

    /// A coordinate that is always a finite grid value (possibly nudged): for the meshing targets,
    /// where raw bits would almost always be rejected by the validation.
    pub fn tame(&mut self) -> f64 {
        let tag = self.u8();
        let v = ((tag % 32) as f64 - 8.0) * self.scale;
        if tag >= 240 {
            nudge(v, (self.u8() % 7) as i64 - 3)
        } else {
            v
        }
    }

    /// Up to `max` points (x, y flat), `coord` each.
    pub fn points(&mut self, max: usize) -> Vec<f64> {
        let mut c = Vec::new();
        while self.left() >= 2 && c.len() < 2 * max {
            c.push(self.coord());
            c.push(self.coord());
        }
        c
    }

    /// Up to `max` points (x, y, z flat), `coord` each.
    pub fn points3d(&mut self, max: usize) -> Vec<f64> {
        let mut c = Vec::new();
        while self.left() >= 3 && c.len() < 3 * max {
            c.push(self.coord());
            c.push(self.coord());
            c.push(self.coord());
        }
        c
    }
}

/// `v` moved by `k` ulps (through its bits; zero moves to the smallest subnormals).
pub fn nudge(v: f64, k: i64) -> f64 {
    if !v.is_finite() || k == 0 {
        return v;
    }
    let mut x = v;
    for _ in 0..k.unsigned_abs() {
        x = if k > 0 { next_up(x) } else { -next_up(-x) };
    }
    x
}

fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let b = x.to_bits();
    f64::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}

/// A PSLG decoded from the bytes, and the polygon (coords, hole starts) it came from when it is
/// one.
pub struct Decoded {
    /// The graph.
    pub pslg: Pslg,
    /// `Some((coords, hole_starts))` when the graph is a polygon with holes (earcut's style).
    pub polygon: Option<(Vec<f64>, Vec<u32>)>,
}

/// A star-shaped ring: grid points sorted by angle around their mean, duplicates of angle dropped.
fn star_ring(b: &mut Bytes, k: usize, shift: [f64; 2], shrink: f64) -> Vec<f64> {
    let mut pts: Vec<[f64; 2]> = (0..k).map(|_| [b.tame(), b.tame()]).collect();
    let cx = pts.iter().map(|p| p[0]).sum::<f64>() / k as f64;
    let cy = pts.iter().map(|p| p[1]).sum::<f64>() / k as f64;
    pts.sort_by(|p, q| {
        let a = (p[1] - cy).atan2(p[0] - cx);
        let c = (q[1] - cy).atan2(q[0] - cx);
        a.total_cmp(&c)
    });
    pts.dedup_by(|p, q| (p[1] - cy).atan2(p[0] - cx) == (q[1] - cy).atan2(q[0] - cx));
    pts.iter().flat_map(|p| [cx + (p[0] - cx) * shrink + shift[0], cy + (p[1] - cy) * shrink + shift[1]]).collect()
}

/// A small PSLG: a random graph, a ring in input order, or a star-shaped polygon with an optional
/// shrunk copy as a hole; then extra free vertices, hole seeds and region seeds.
pub fn pslg(b: &mut Bytes, max_vertices: usize) -> Decoded {
    let mode = b.u8() % 4;
    let mut vertices = Vec::new();
    let mut segments = Vec::new();
    let mut polygon = None;
    match mode {
        0 => {
            let n = 2 + b.below(max_vertices.saturating_sub(2));
            for _ in 0..n {
                vertices.push(b.tame());
                vertices.push(b.tame());
            }
            let m = b.below(max_vertices);
            for _ in 0..m {
                segments.push((b.u8() as usize % n) as u32);
                segments.push((b.u8() as usize % n) as u32);
            }
        }
        1 => {
            let n = 3 + b.below(max_vertices.saturating_sub(3));
            for _ in 0..n {
                vertices.push(b.tame());
                vertices.push(b.tame());
            }
            polygon = Some((vertices.clone(), Vec::new()));
            for i in 0..n as u32 {
                segments.extend_from_slice(&[i, (i + 1) % n as u32]);
            }
        }
        _ => {
            let k = 3 + b.below((max_vertices / 2).saturating_sub(3).max(1));
            let outer = star_ring(b, k, [0.0, 0.0], 1.0);
            vertices.extend_from_slice(&outer);
            let mut starts = Vec::new();
            if mode == 3 && b.left() > 0 {
                // A hole: the same ring shrunk about its mean (a fraction of 1/2..7/8), maybe shifted.
                let shrink = (4 + b.u8() % 4) as f64 / 8.0;
                let n_outer = outer.len() / 2;
                let cx = outer.chunks(2).map(|p| p[0]).sum::<f64>() / n_outer as f64;
                let cy = outer.chunks(2).map(|p| p[1]).sum::<f64>() / n_outer as f64;
                let shift = if b.bool() { [b.grid() * 0.125, b.grid() * 0.125] } else { [0.0, 0.0] };
                starts.push(n_outer as u32);
                for p in outer.chunks(2) {
                    vertices.push(cx + (p[0] - cx) * shrink + shift[0]);
                    vertices.push(cy + (p[1] - cy) * shrink + shift[1]);
                }
            }
            let n = vertices.len() / 2;
            let mut ring_starts = vec![0u32];
            ring_starts.extend_from_slice(&starts);
            ring_starts.push(n as u32);
            for w in ring_starts.windows(2) {
                for i in w[0]..w[1] {
                    segments.extend_from_slice(&[i, if i + 1 < w[1] { i + 1 } else { w[0] }]);
                }
            }
            polygon = Some((vertices.clone(), starts));
        }
    }
    let mut pslg = Pslg::new(vertices, segments);
    // Extra vertices inside or around (a polygon stays one only without them).
    let extra = b.below(3) * (b.u8() % 2) as usize;
    for _ in 0..extra {
        pslg.vertices.push(b.tame());
        pslg.vertices.push(b.tame());
        polygon = None;
    }
    if b.u8() % 4 == 0 {
        pslg.holes = vec![b.tame() * 0.5, b.tame() * 0.5];
    }
    if b.u8() % 4 == 0 {
        let area = if b.bool() { (b.u8() % 16) as f64 * 0.25 * b.scale * b.scale } else { 0.0 };
        pslg.regions = vec![b.tame() * 0.5, b.tame() * 0.5, (b.u8() % 3) as f64, area];
    }
    Decoded { pslg, polygon }
}

/// A polygon ring (with an optional hole) that the structured meshes accept more often than not.
pub fn polygon(b: &mut Bytes, max_vertices: usize) -> (Vec<f64>, Vec<u32>) {
    loop {
        let d = pslg(b, max_vertices);
        if let Some(p) = d.polygon {
            return p;
        }
        if b.left() == 0 {
            return (vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0], Vec::new());
        }
    }
}

/// Triangles counter-clockwise (exact) and every directed edge used once.
pub fn check_oriented_manifold(mesh: &Mesh2D) -> Result<(), String> {
    let n = mesh.vertices.len() / 2;
    if mesh.triangles.len() % 3 != 0 {
        return Err("triangles: length not a multiple of 3".into());
    }
    let mut directed = Vec::with_capacity(mesh.triangles.len());
    for (t, c) in mesh.triangles.chunks_exact(3).enumerate() {
        if c.iter().any(|&v| v as usize >= n) {
            return Err(format!("triangle {t} names a missing vertex: {c:?}"));
        }
        if orient2d(mesh.vertex(c[0]), mesh.vertex(c[1]), mesh.vertex(c[2])) <= 0.0 {
            return Err(format!("triangle {t} {c:?} is not counter-clockwise"));
        }
        for k in 0..3 {
            directed.push((c[k], c[(k + 1) % 3]));
        }
    }
    directed.sort_unstable();
    if let Some(w) = directed.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("directed edge {:?} used twice", w[0]));
    }
    Ok(())
}

/// Panics with the message and the mesh when a check fails.
#[track_caller]
pub fn ensure(result: Result<(), String>, what: &str, mesh: &Mesh2D) {
    if let Err(e) = result {
        panic!(
            "{what}: {e}\nvertices: {:?}\ntriangles: {:?}\nsegments: {:?}",
            mesh.vertices, mesh.triangles, mesh.segments
        );
    }
}
