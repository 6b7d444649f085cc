//! Evenly spread samples of smooth closed surfaces (sphere, ellipsoid, torus), for the 3D
//! reconstruction lessons, tests and benchmarks: Poisson-disk dart throwing on the surface, with
//! the surfaces' distance functions to measure how far a reconstruction strays.
//!
//! [`poisson_disk`] draws uniformly distributed candidates (by area) and keeps each one farther
//! than a radius `r` from every sample kept so far, until the candidates run out: a *maximal*
//! Poisson-disk sample, whose spacing is between `r` and about `2 r` everywhere. `r` is chosen
//! from the area so that the count comes out close to the one asked for (within a few percent);
//! the result is deterministic for a given seed.
//!
//! ```
//! use crustmesh::sampling3d::{poisson_disk, Shape};
//! let shape = Shape::Torus { major: 1.0, minor: 0.4 };
//! let coords = poisson_disk(&shape, 2000, 7)?;
//! let n = coords.len() / 3;
//! assert!(n > 1800 && n < 2200, "{n}");
//! assert!(coords.chunks_exact(3).all(|p| shape.distance([p[0], p[1], p[2]]) < 1e-12));
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::error::{Error, Result};
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

/// A smooth closed surface.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields))]
pub enum Shape {
    /// The sphere of this radius about the origin.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// The ellipsoid `(x/a)^2 + (y/b)^2 + (z/c)^2 = 1`.
    Ellipsoid {
        /// Semi-axis along x.
        a: f64,
        /// Semi-axis along y.
        b: f64,
        /// Semi-axis along z.
        c: f64,
    },
    /// The torus around the z axis: the tube of radius `minor` around the circle of radius
    /// `major` in the xy plane (`minor < major`).
    Torus {
        /// Radius of the centre circle.
        major: f64,
        /// Radius of the tube.
        minor: f64,
    },
}

impl Shape {
    fn check(&self) -> Result<()> {
        let positive = |field: &'static str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(Error::InvalidArgument {
                    argument: field,
                    message: format!("{v}: expected a positive finite size"),
                })
            }
        };
        match *self {
            Shape::Sphere { radius } => positive("shape.radius", radius),
            Shape::Ellipsoid { a, b, c } => {
                positive("shape.a", a)?;
                positive("shape.b", b)?;
                positive("shape.c", c)
            }
            Shape::Torus { major, minor } => {
                positive("shape.major", major)?;
                positive("shape.minor", minor)?;
                if minor < major {
                    Ok(())
                } else {
                    Err(Error::InvalidArgument {
                        argument: "shape.minor",
                        message: format!(
                            "{minor}: must be below shape.major ({major}), or the torus intersects itself"
                        ),
                    })
                }
            }
        }
    }

    /// The genus (0 for the sphere and the ellipsoid, 1 for the torus).
    pub fn genus(&self) -> i64 {
        match self {
            Shape::Torus { .. } => 1,
            _ => 0,
        }
    }

    /// The surface area (the ellipsoid's by Knud Thomsen's formula, within about 1%).
    pub fn area(&self) -> f64 {
        match *self {
            Shape::Sphere { radius } => 4.0 * PI * radius * radius,
            Shape::Ellipsoid { a, b, c } => {
                let p = 1.6075;
                4.0 * PI * (((a * b).powf(p) + (a * c).powf(p) + (b * c).powf(p)) / 3.0).powf(1.0 / p)
            }
            Shape::Torus { major, minor } => 4.0 * PI * PI * major * minor,
        }
    }

    /// The enclosed volume.
    pub fn volume(&self) -> f64 {
        match *self {
            Shape::Sphere { radius } => 4.0 / 3.0 * PI * radius.powi(3),
            Shape::Ellipsoid { a, b, c } => 4.0 / 3.0 * PI * a * b * c,
            Shape::Torus { major, minor } => 2.0 * PI * PI * major * minor * minor,
        }
    }

    /// The distance from `p` to the surface: exact for the sphere and the torus; for the
    /// ellipsoid the first-order estimate `|g| / |grad g|` with `g = |p / axes| - 1`, accurate to
    /// second order near the surface (where reconstructions are measured).
    pub fn distance(&self, p: [f64; 3]) -> f64 {
        match *self {
            Shape::Sphere { radius } => ((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - radius).abs(),
            Shape::Ellipsoid { a, b, c } => {
                let q = [p[0] / a, p[1] / b, p[2] / c];
                let r = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
                if r == 0.0 {
                    return a.min(b).min(c);
                }
                let grad = [q[0] / (a * r), q[1] / (b * r), q[2] / (c * r)];
                (r - 1.0).abs() / (grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]).sqrt()
            }
            Shape::Torus { major, minor } => {
                let rho = (p[0] * p[0] + p[1] * p[1]).sqrt() - major;
                ((rho * rho + p[2] * p[2]).sqrt() - minor).abs()
            }
        }
    }

    /// A point uniformly distributed by area, from a random source, and its acceptance (rejection
    /// sampling for the non-uniform parametrisations).
    fn draw(&self, rng: &mut Rng) -> Option<[f64; 3]> {
        match *self {
            Shape::Sphere { radius } => {
                let u = rng.unit_vector();
                Some([radius * u[0], radius * u[1], radius * u[2]])
            }
            Shape::Ellipsoid { a, b, c } => {
                // Map the unit sphere; the area element scales by |(bc u_x, ac u_y, ab u_z)|.
                let u = rng.unit_vector();
                let s = [b * c * u[0], a * c * u[1], a * b * u[2]];
                let scale = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
                let max = (b * c).max(a * c).max(a * b);
                (rng.next() * max < scale).then_some([a * u[0], b * u[1], c * u[2]])
            }
            Shape::Torus { major, minor } => {
                let (theta, phi) = (TAU * rng.next(), TAU * rng.next());
                let ring = major + minor * theta.cos();
                (rng.next() * (major + minor) < ring).then_some([
                    ring * phi.cos(),
                    ring * phi.sin(),
                    minor * theta.sin(),
                ])
            }
        }
    }
}

/// SplitMix64, deterministic on every platform.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn unit_vector(&mut self) -> [f64; 3] {
        let z = 2.0 * self.next() - 1.0;
        let phi = TAU * self.next();
        let r = (1.0 - z * z).max(0.0).sqrt();
        [r * phi.cos(), r * phi.sin(), z]
    }
}

/// About `n` evenly spread samples of `shape` (x, y, z each): a maximal Poisson-disk sample (see
/// the [module documentation](self)), deterministic for a given `seed`. Errors on sizes out of
/// range and on `n` above 10 million.
pub fn poisson_disk(shape: &Shape, n: usize, seed: u64) -> Result<Vec<f64>> {
    shape.check()?;
    if n > 10_000_000 {
        return Err(Error::TooManyPoints { count: n, limit: 10_000_000 });
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    // A maximal Poisson-disk sample of radius r covers about 0.62 r^2 of area per sample
    // (measured on the three shapes; the random packing density of dart throwing gives 0.70).
    let r = (0.62 * shape.area() / n as f64).sqrt();
    let r2 = r * r;
    let mut rng = Rng(seed ^ 0x5eed_5eed_5eed_5eed);
    let cell = |p: [f64; 3]| [(p[0] / r).floor() as i64, (p[1] / r).floor() as i64, (p[2] / r).floor() as i64];
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut out: Vec<[f64; 3]> = Vec::with_capacity(n + n / 8);
    let attempts = 40 * n;
    for _ in 0..attempts {
        let Some(p) = shape.draw(&mut rng) else { continue };
        let c = cell(p);
        let mut free = true;
        'search: for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) {
                        for &i in list {
                            let q = out[i as usize];
                            let d = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                            if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < r2 {
                                free = false;
                                break 'search;
                            }
                        }
                    }
                }
            }
        }
        if free {
            grid.entry(c).or_default().push(out.len() as u32);
            out.push(p);
        }
    }
    Ok(out.into_iter().flatten().collect())
}
