//! Test support: the fixtures, reproducible point sets, and an exact-arithmetic oracle.
//!
//! Every double is an exact binary fraction m * 2^e with e >= -1074, so scaling every coordinate by
//! 2^1074 makes it an integer; a small signed big integer then decides orientations, in-circle
//! tests and area sums without rounding, independently of the `robust` predicates the crate uses.

#![allow(dead_code)]

pub mod domains;

use std::cmp::Ordering;
use std::path::PathBuf;

/// A signed big integer: sign and little-endian base-2^32 magnitude (no leading zero limbs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Big {
    negative: bool,
    limbs: Vec<u32>,
}

impl Big {
    pub fn zero() -> Big {
        Big { negative: false, limbs: Vec::new() }
    }

    /// x * 2^1074, exactly.
    pub fn exact(x: f64) -> Big {
        assert!(x.is_finite());
        let bits = x.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as u32;
        let mut mantissa = bits & ((1u64 << 52) - 1);
        let shift = if exponent == 0 {
            0
        } else {
            mantissa |= 1 << 52;
            exponent - 1
        };
        let mut limbs = vec![mantissa as u32, (mantissa >> 32) as u32];
        shl(&mut limbs, shift);
        trim(&mut limbs);
        Big { negative: x < 0.0 && !limbs.is_empty(), limbs }
    }

    pub fn signum(&self) -> i32 {
        if self.limbs.is_empty() {
            0
        } else if self.negative {
            -1
        } else {
            1
        }
    }

    pub fn neg(&self) -> Big {
        Big { negative: !self.negative && !self.limbs.is_empty(), limbs: self.limbs.clone() }
    }

    pub fn add(&self, other: &Big) -> Big {
        if self.negative == other.negative {
            let mut limbs = add_mag(&self.limbs, &other.limbs);
            trim(&mut limbs);
            return Big { negative: self.negative && !limbs.is_empty(), limbs };
        }
        match cmp_mag(&self.limbs, &other.limbs) {
            Ordering::Equal => Big::zero(),
            Ordering::Greater => Big { negative: self.negative, limbs: sub_mag(&self.limbs, &other.limbs) },
            Ordering::Less => Big { negative: other.negative, limbs: sub_mag(&other.limbs, &self.limbs) },
        }
    }

    pub fn sub(&self, other: &Big) -> Big {
        self.add(&other.neg())
    }

    pub fn mul(&self, other: &Big) -> Big {
        if self.limbs.is_empty() || other.limbs.is_empty() {
            return Big::zero();
        }
        let mut out = vec![0u32; self.limbs.len() + other.limbs.len()];
        for (i, &a) in self.limbs.iter().enumerate() {
            let mut carry = 0u64;
            for (j, &b) in other.limbs.iter().enumerate() {
                let t = out[i + j] as u64 + a as u64 * b as u64 + carry;
                out[i + j] = t as u32;
                carry = t >> 32;
            }
            out[i + other.limbs.len()] = carry as u32;
        }
        trim(&mut out);
        Big { negative: self.negative != other.negative, limbs: out }
    }
}

fn shl(limbs: &mut Vec<u32>, shift: u32) {
    let (words, bits) = ((shift / 32) as usize, shift % 32);
    if bits > 0 {
        let mut carry = 0u32;
        for l in limbs.iter_mut() {
            let v = (*l as u64) << bits | carry as u64;
            *l = v as u32;
            carry = (v >> 32) as u32;
        }
        limbs.push(carry);
    }
    limbs.splice(0..0, std::iter::repeat(0).take(words));
}

fn trim(limbs: &mut Vec<u32>) {
    while limbs.last() == Some(&0) {
        limbs.pop();
    }
}

fn cmp_mag(a: &[u32], b: &[u32]) -> Ordering {
    a.len().cmp(&b.len()).then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

fn add_mag(a: &[u32], b: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(a.len().max(b.len()) + 1);
    let mut carry = 0u64;
    for i in 0..a.len().max(b.len()) {
        let t = *a.get(i).unwrap_or(&0) as u64 + *b.get(i).unwrap_or(&0) as u64 + carry;
        out.push(t as u32);
        carry = t >> 32;
    }
    out.push(carry as u32);
    out
}

/// a - b for |a| > |b|.
fn sub_mag(a: &[u32], b: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(a.len());
    let mut borrow = 0i64;
    for (i, &limb) in a.iter().enumerate() {
        let mut t = limb as i64 - *b.get(i).unwrap_or(&0) as i64 - borrow;
        borrow = 0;
        if t < 0 {
            t += 1 << 32;
            borrow = 1;
        }
        out.push(t as u32);
    }
    trim(&mut out);
    out
}

fn p(coords: &[f64], i: u32) -> (Big, Big) {
    (Big::exact(coords[2 * i as usize]), Big::exact(coords[2 * i as usize + 1]))
}

/// Twice the signed area of a, b, c (y up: positive counter-clockwise), exactly.
pub fn orient_exact(coords: &[f64], a: u32, b: u32, c: u32) -> Big {
    let ((ax, ay), (bx, by), (cx, cy)) = (p(coords, a), p(coords, b), p(coords, c));
    bx.sub(&ax).mul(&cy.sub(&ay)).sub(&by.sub(&ay).mul(&cx.sub(&ax)))
}

/// Sign of the in-circle determinant: +1 when d is inside the circle of the counter-clockwise a, b, c.
pub fn incircle_exact(coords: &[f64], a: u32, b: u32, c: u32, d: u32) -> i32 {
    let (dx, dy) = p(coords, d);
    let lift = |i: u32| {
        let (x, y) = p(coords, i);
        let (x, y) = (x.sub(&dx), y.sub(&dy));
        let l = x.mul(&x).add(&y.mul(&y));
        (x, y, l)
    };
    let ((ax, ay, al), (bx, by, bl), (cx, cy, cl)) = (lift(a), lift(b), lift(c));
    let t1 = al.mul(&bx.mul(&cy).sub(&by.mul(&cx)));
    let t2 = bl.mul(&ax.mul(&cy).sub(&ay.mul(&cx)));
    let t3 = cl.mul(&ax.mul(&by).sub(&ay.mul(&bx)));
    t1.sub(&t2).add(&t3).signum()
}

/// Twice the hull's area (shoelace), exactly.
pub fn hull_area_exact(coords: &[f64], hull: &[u32]) -> Big {
    let mut sum = Big::zero();
    for i in 0..hull.len() {
        let ((px, py), (qx, qy)) = (p(coords, hull[i]), p(coords, hull[(i + 1) % hull.len()]));
        sum = sum.add(&px.mul(&qy).sub(&qx.mul(&py)));
    }
    sum
}

/// Delaunator's fixtures (copied into tests/fixtures), as (name, flat coordinates).
pub fn fixtures() -> Vec<(String, Vec<f64>)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/delaunator");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/fixtures/delaunator")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    names.sort();
    let mut out: Vec<(String, Vec<f64>)> = names
        .iter()
        .map(|path| {
            let text = std::fs::read_to_string(path).unwrap();
            // [[x, y], ...]: every number in order.
            let coords = text
                .split(|c: char| c == '[' || c == ']' || c == ',' || c.is_whitespace())
                .filter(|s| !s.is_empty())
                .map(|s| s.parse::<f64>().unwrap())
                .collect();
            (path.file_stem().unwrap().to_string_lossy().into_owned(), coords)
        })
        .collect();
    let r1 = out.iter().find(|(n, _)| n == "robustness1").unwrap().1.clone();
    for scale in [1e-9, 1e-2, 1e2, 1e9] {
        out.push((format!("robustness1 x {scale:e}"), r1.iter().map(|v| v * scale).collect()));
    }
    out
}

/// A reproducible generator (xorshift64*).
pub struct Rng(pub u64);

impl Rng {
    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next_f64() * n as f64) as usize % n.max(1)
    }
}

/// A smooth simple closed test curve, known in closed form so that it can be drawn as a polyline at
/// any density (a resampled polyline has corners, where its own lfs vanishes: references are
/// always drawn from the formula).
#[derive(Debug, Clone)]
pub enum TestShape {
    /// r(t) = 1 + sum_k (a_k cos kt + b_k sin kt) (kept above 0.2: star-shaped, so simple), scaled
    /// and moved.
    Fourier { coeffs: Vec<(f64, f64)>, centre: [f64; 2], scale: f64 },
    /// The course's narrow neck, scaled by 1.2 and moved right by `dx`.
    Neck { neck: f64, dx: f64 },
}

impl TestShape {
    /// The curve as `n` vertices evenly spaced by arc length.
    pub fn polyline(&self, n: usize) -> crustmesh::Curve {
        match self {
            TestShape::Fourier { coeffs, centre, scale } => {
                let fine = 16 * n;
                let points: Vec<f64> = (0..fine)
                    .flat_map(|i| {
                        let t = std::f64::consts::TAU * i as f64 / fine as f64;
                        let mut r = 1.0;
                        for (k, (a, b)) in coeffs.iter().enumerate() {
                            let kt = (k + 1) as f64 * t;
                            r += a * kt.cos() + b * kt.sin();
                        }
                        let r = r.max(0.2);
                        [centre[0] + scale * r * t.cos(), centre[1] + scale * r * t.sin()]
                    })
                    .collect();
                crustmesh::Curve { points, closed: true }.resampled(n)
            }
            TestShape::Neck { neck, dx } => {
                let c = crustmesh::Curve::parametric(crustmesh::curve::Shape::Neck { neck: *neck }, n);
                let points = c.points.chunks_exact(2).flat_map(|p| [p[0] * 1.2 + dx, p[1] * 1.2]).collect();
                crustmesh::Curve { points, closed: true }
            }
        }
    }
}

/// A random Fourier shape with decaying coefficients.
pub fn fourier_shape(rng: &mut Rng, centre: [f64; 2], scale: f64) -> TestShape {
    let harmonics = 2 + rng.below(5);
    let coeffs = (1..=harmonics)
        .map(|k| {
            let amp = 0.35 / (k as f64).powf(1.3);
            ((rng.next_f64() - 0.5) * 2.0 * amp, (rng.next_f64() - 0.5) * 2.0 * amp)
        })
        .collect();
    TestShape::Fourier { coeffs, centre, scale }
}

/// One to three random Fourier shapes side by side (disjoint), and a narrow-necked one if asked.
pub fn random_shapes(rng: &mut Rng, with_neck: bool) -> Vec<TestShape> {
    let count = 1 + rng.below(3);
    let mut shapes = Vec::new();
    for k in 0..count {
        let scale = 1.0 + 0.3 * rng.next_f64();
        shapes.push(fourier_shape(rng, [4.0 * k as f64, 0.3 * k as f64], scale));
    }
    if with_neck {
        let neck = 0.12 + 0.1 * rng.next_f64();
        shapes.push(TestShape::Neck { neck, dx: 4.0 * count as f64 + 1.0 });
    }
    shapes
}
