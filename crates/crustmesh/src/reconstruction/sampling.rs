//! epsilon-samples: a finite set S on a curve such that every curve point x has a sample within
//! epsilon * lfs(x). Smaller epsilon: denser where the curve bends or comes close to itself.
//!
//! ```
//! use crustmesh::curve::{Curve, Shape};
//! use crustmesh::sampling::{epsilon_sample, sampling_epsilon, SampleOptions};
//! let curve = Curve::parametric(Shape::Ellipse { a: 2.0, b: 1.0 }, 4000);
//! let s = epsilon_sample(&[curve.clone()], 0.3, &SampleOptions::default())?;
//! let achieved = sampling_epsilon(&s.points, &[curve])?;
//! assert!(achieved <= 0.3 && achieved >= 0.8 * 0.3, "{achieved}");
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # The sampler
//! Along each curve, from a first sample, the next sample is the farthest curve vertex such that
//! every vertex in between is within `epsilon * lfs` of one of the two (a greedy walk), so each gap
//! is as long as the definition allows and the sample is not denser than it must be: the epsilon it
//! achieves is close to the one asked for (the tests require [0.8 eps, eps] against an lfs computed
//! at ten times the density). Every decision is checked at the polyline's vertices; a `safety`
//! factor (0.97 by default) keeps the points between vertices within the bound too. A
//! `min_spacing` stops the refinement where lfs vanishes (the ends of an open curve, a corner), so
//! the walk always terminates; where it binds, the bound may be missed, and `complete` says so.
//!
//! # The inverse
//! [`sampling_epsilon`] measures the smallest epsilon a point set satisfies for given curves: the
//! largest, over the curves' vertices x, of the distance to the nearest sample over lfs(x).

use crate::delaunay::triangulate;
use crate::error::{Error, Result};
use crate::kernel::predicates::check_coords;
use crate::reconstruction::curve::Curve;
use crate::reconstruction::lfs::FeatureSize;

/// Options of [`epsilon_sample`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct SampleOptions {
    /// Samples are never closer than this along the curve (0: no limit beyond the polyline's own
    /// vertices). Where it binds the bound is not met, and the result says `complete: false`.
    pub min_spacing: f64,
    /// The walk aims at `safety * epsilon` at the polyline's vertices, so that points between
    /// vertices stay within `epsilon` too.
    pub safety: f64,
}

impl SampleOptions {
    /// Checks the values: `minSpacing` finite and at least 0, `safety` in (0, 1].
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if !(self.min_spacing >= 0.0 && self.min_spacing.is_finite()) {
            return Err(Error::InvalidArgument {
                argument: "minSpacing",
                message: format!("{} is not a non-negative number", self.min_spacing),
            });
        }
        if !(self.safety > 0.0 && self.safety <= 1.0) {
            return Err(Error::InvalidArgument {
                argument: "safety",
                message: format!("{} is not in (0, 1]", self.safety),
            });
        }
        Ok(())
    }
}

impl Default for SampleOptions {
    fn default() -> Self {
        SampleOptions { min_spacing: 0.0, safety: 0.97 }
    }
}

/// An epsilon-sample of curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// x, y per sample, curve after curve, in order along each curve.
    pub points: Vec<f64>,
    /// Per sample: the curve it lies on.
    pub curve: Vec<u32>,
    /// Per sample: the polyline vertex it is.
    pub vertex: Vec<u32>,
    /// False when `min_spacing` kept some curve point farther than epsilon lfs from every sample.
    pub complete: bool,
}

/// Samples the curves so that every point of them has a sample within `epsilon * lfs`.
///
/// # Errors
/// [`Error::InvalidArgument`] for epsilon not in (0, 10], a negative `min_spacing`, a `safety`
/// outside (0, 1]; those of [`FeatureSize::new`].
pub fn epsilon_sample(curves: &[Curve], epsilon: f64, options: &SampleOptions) -> Result<Sample> {
    epsilon_sample_with(curves, epsilon, options, &FeatureSize::new(curves)?)
}

/// [`epsilon_sample`] with the curves' [`FeatureSize`] built once by the caller (for sampling the
/// same curves at several epsilons, as the lessons' sliders do).
pub fn epsilon_sample_with(curves: &[Curve], epsilon: f64, options: &SampleOptions, f: &FeatureSize) -> Result<Sample> {
    if !(epsilon > 0.0 && epsilon <= 10.0) {
        return Err(Error::InvalidArgument { argument: "epsilon", message: format!("{epsilon} is not in (0, 10]") });
    }
    options.check()?;
    let target = epsilon * options.safety;
    let mut out = Sample { points: Vec::new(), curve: Vec::new(), vertex: Vec::new(), complete: true };
    for (k, c) in curves.iter().enumerate() {
        let lfs = f.along(c);
        let (chosen, complete) = walk(c, &lfs, target, options.min_spacing);
        out.complete &= complete;
        for v in chosen {
            out.points.extend_from_slice(&c.points[2 * v..2 * v + 2]);
            out.curve.push(k as u32);
            out.vertex.push(v as u32);
        }
    }
    Ok(out)
}

/// The greedy walk along one curve; returns the chosen vertices and whether the bound held.
fn walk(c: &Curve, lfs: &[f64], target: f64, min_spacing: f64) -> (Vec<usize>, bool) {
    let m = c.len();
    let d = |i: usize, j: usize| {
        let (a, b) = (c.point(i % m), c.point(j % m));
        (a[0] - b[0]).hypot(a[1] - b[1])
    };
    let mid_dist = |x: usize, s: usize| {
        let (p, q, r) = (c.point(x % m), c.point((x + 1) % m), c.point(s % m));
        (0.5 * (p[0] + q[0]) - r[0]).hypot(0.5 * (p[1] + q[1]) - r[1])
    };
    // Is every vertex strictly between a and b (indices along the walk, b may pass m on a closed
    // curve), and the midpoint of every polyline edge from a to b, within the bound of a or b?
    let covered = |a: usize, b: usize| {
        (a + 1..b).all(|x| d(x, a).min(d(x, b)) <= target * lfs[x % m])
            && (a..b).all(|x| mid_dist(x, a).min(mid_dist(x, b)) <= target * 0.5 * (lfs[x % m] + lfs[(x + 1) % m]))
    };
    let end = if c.closed { m } else { m - 1 };
    let mut chosen = vec![0usize];
    let mut complete = true;
    let mut a = 0usize;
    while a < end {
        // The farthest b with everything between covered.
        let mut b = a + 1;
        while b < end && covered(a, b + 1) {
            b += 1;
        }
        if !covered(a, b) {
            complete = false; // even the next vertex leaves a gap: the polyline is too coarse here
        }
        // Respect the minimum spacing (unless that would run past the end).
        while b < end && d(a, b) < min_spacing {
            b += 1;
            if !covered(a, b) {
                complete = false;
            }
        }
        if b >= end {
            if c.closed {
                // The last gap closes on the first sample.
                if !covered(a, m) {
                    complete = false;
                }
            } else {
                chosen.push(m - 1);
            }
            break;
        }
        chosen.push(b);
        a = b;
    }
    if !c.closed && chosen.last() != Some(&(m - 1)) {
        chosen.push(m - 1);
    }
    (chosen, complete)
}

/// The smallest epsilon for which `points` is an epsilon-sample of the curves: the largest ratio,
/// over the curves' vertices, of the distance to the nearest point over lfs there.
///
/// # Errors
/// Coordinate errors of `points`, an empty `points`, those of [`FeatureSize::new`].
pub fn sampling_epsilon(points: &[f64], curves: &[Curve]) -> Result<f64> {
    sampling_epsilon_with(points, curves, &FeatureSize::new(curves)?)
}

/// [`sampling_epsilon`] with the curves' [`FeatureSize`] built once by the caller (for measuring
/// many samples of the same curves).
pub fn sampling_epsilon_with(points: &[f64], curves: &[Curve], f: &FeatureSize) -> Result<f64> {
    check_coords("points", points, 2)?;
    if points.is_empty() {
        return Err(Error::InvalidArgument { argument: "points", message: "no points".into() });
    }
    let t = triangulate(points)?;
    let inedges = t.inedges(points.len() / 2);
    let mut worst: f64 = 0.0;
    let mut start = 0;
    let mut lfs_start = 0;
    for c in curves {
        for i in 0..c.len() {
            let x = c.point(i);
            let Some(j) = t.find_with(points, &inedges, x[0], x[1], start) else { continue };
            start = j;
            let d = (points[2 * j] - x[0]).hypot(points[2 * j + 1] - x[1]);
            let (k, lfs) = f.nearest(x, lfs_start);
            lfs_start = k;
            let ratio = if lfs > 0.0 {
                d / lfs
            } else if d > 0.0 {
                f64::INFINITY
            } else {
                0.0
            };
            worst = worst.max(ratio);
        }
    }
    Ok(worst)
}
