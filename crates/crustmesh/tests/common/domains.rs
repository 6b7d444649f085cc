//! Random polygonal domains with holes, shared by the meshing tests.

use super::Rng;
use crustmesh::Pslg;
use std::f64::consts::TAU;

/// A closed ring of `n` vertices around `centre` with radius `r` (times 1 +- `noise`).
pub fn ring(rng: &mut Rng, n: usize, centre: [f64; 2], r: f64, noise: f64) -> Vec<[f64; 2]> {
    let phase = rng.next_f64() * TAU;
    (0..n)
        .map(|i| {
            let t = phase + TAU * i as f64 / n as f64;
            let rr = r * (1.0 + noise * (2.0 * rng.next_f64() - 1.0));
            [centre[0] + rr * t.cos(), centre[1] + rr * t.sin()]
        })
        .collect()
}

/// Interior angles of a counter-clockwise ring, degrees.
pub fn ring_angles(pts: &[[f64; 2]]) -> Vec<f64> {
    let n = pts.len();
    (0..n)
        .map(|i| {
            let (a, b, c) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
            let (u, v) = ([a[0] - b[0], a[1] - b[1]], [c[0] - b[0], c[1] - b[1]]);
            let ang = (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]).to_degrees();
            // Interior angle of a CCW ring at b: the angle from v to u, counter-clockwise.
            let interior = 360.0 - if ang < 0.0 { ang + 360.0 } else { ang };
            interior % 360.0
        })
        .collect()
}

pub fn shoelace(pts: &[[f64; 2]]) -> f64 {
    let n = pts.len();
    0.5 * (0..n).map(|i| pts[i][0] * pts[(i + 1) % n][1] - pts[(i + 1) % n][0] * pts[i][1]).sum::<f64>()
}

pub struct Domain {
    pub pslg: Pslg,
    pub outer: Vec<[f64; 2]>,
    pub holes: Vec<Vec<[f64; 2]>>,
}

impl Domain {
    pub fn area(&self) -> f64 {
        shoelace(&self.outer) - self.holes.iter().map(|h| shoelace(h)).sum::<f64>()
    }

    pub fn inside(&self, q: [f64; 2]) -> bool {
        let crosses = |pts: &[[f64; 2]]| {
            let n = pts.len();
            (0..n)
                .filter(|&i| {
                    let (a, b) = (pts[i], pts[(i + 1) % n]);
                    (a[1] > q[1]) != (b[1] > q[1]) && q[0] < a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
                })
                .count()
                % 2
                == 1
        };
        crosses(&self.outer) && !self.holes.iter().any(|h| crosses(h))
    }
}

/// A random polygon (input angles at least 60 degrees) with up to three holes.
pub fn random_domain(rng: &mut Rng) -> Domain {
    loop {
        let n = 5 + rng.below(12);
        let outer = ring(rng, n, [0.0, 0.0], 10.0, 0.25);
        if ring_angles(&outer).iter().any(|&a| a < 60.0) {
            continue;
        }
        let mut holes: Vec<Vec<[f64; 2]>> = Vec::new();
        for _ in 0..rng.below(4) {
            let c = [(rng.next_f64() - 0.5) * 8.0, (rng.next_f64() - 0.5) * 8.0];
            let r = 0.8 + rng.next_f64();
            if holes.iter().any(|h| (h[0][0] - c[0]).hypot(h[0][1] - c[1]) < 2.0 * r + 2.5)
                || c[0].hypot(c[1]) + r > 6.0
            {
                continue;
            }
            let sides = 3 + rng.below(5);
            holes.push(ring(rng, sides, c, r, 0.1));
        }
        let mut vertices = Vec::new();
        let mut segments = Vec::new();
        let mut seeds = Vec::new();
        for r in std::iter::once(&outer).chain(holes.iter()) {
            let base = (vertices.len() / 2) as u32;
            for (i, p) in r.iter().enumerate() {
                vertices.extend_from_slice(p);
                segments.extend_from_slice(&[base + i as u32, base + ((i + 1) % r.len()) as u32]);
            }
        }
        for h in &holes {
            let c = h.iter().fold([0.0, 0.0], |s, p| [s[0] + p[0] / h.len() as f64, s[1] + p[1] / h.len() as f64]);
            seeds.extend_from_slice(&c);
        }
        return Domain { pslg: Pslg::new(vertices, segments).with_holes(seeds), outer, holes };
    }
}
