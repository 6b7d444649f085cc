//! The cocone (Amenta, Choi, Dey and Leekha 2000): a surface through the samples from one
//! Delaunay tetrahedralization, the first reconstruction with a homeomorphism guarantee.
//!
//! The **cocone** of a sample `p` is the part of its Voronoi cell whose points `y` make an angle
//! of at least `pi / 2 - theta` with the pole line through `p` (the line spanned by `p+ - p`,
//! either direction): the cell minus a double cone around the estimated normal, a thick slab
//! around the estimated tangent plane. A Delaunay triangle is kept when its dual Voronoi edge (the
//! segment between the circumcentres of its two tetrahedra, or a ray out of the hull) meets the
//! cocones of all three of its vertices. The [`crate::reconstruction3d::manifold`] extraction then prunes sharp
//! edges and walks the outer surface, and the holes of at most [`CoconeOptions::close_holes`]
//! edges are closed.
//!
//! # The intersection test
//!
//! On the positive side of the plane normal to the pole vector `v` at `p`, the complement of the
//! cocone, `{y : (y - p) . v > |y - p| sin theta}`, is a convex cone; so is its mirror. A segment
//! misses the cocone exactly when both of its ends lie in the same one of these two cones (by
//! convexity), and a ray when its origin and its direction do. So two evaluations per vertex
//! decide it; the sign tests are floating-point thresholds on constructed circumcentres.
//!
//! # Guarantees and limitations
//!
//! - As for [`crate::reconstruction3d::crust3d`]: the triangles index the samples and form an oriented 2-manifold,
//!   possibly with boundary (no non-manifold edge or vertex), outward on closed components.
//! - For a small enough epsilon-sample of a smooth closed surface the candidates contain a
//!   manifold homeomorphic to the surface (Amenta, Choi, Dey, Leekha); the extraction finds it on
//!   the tests' sphere, ellipsoid and torus samples.
//! - One tetrahedralization instead of two: faster than the crust.
//! - A face whose tetrahedron has a circumcentre that is not finite (numerically flat) is left
//!   out.
//!
//! # References
//!
//! - N. Amenta, S. Choi, T. K. Dey and N. Leekha, *A simple algorithm for homeomorphic surface
//!   reconstruction*, SoCG 2000 and IJCGA 12, 2002.
//! - T. K. Dey, *Curve and Surface Reconstruction: Algorithms with Mathematical Analysis*,
//!   Cambridge University Press, 2006 (chapter 4).
//!
//! ```
//! use crustmesh::cocone::{cocone, CoconeOptions};
//! let n = 400;
//! let mut coords = Vec::new();
//! for i in 0..n {
//!     let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
//!     let r = (1.0 - z * z).sqrt();
//!     let phi = i as f64 * std::f64::consts::PI * (3.0 - 5f64.sqrt());
//!     coords.extend([2.0 * r * phi.cos(), r * phi.sin(), z]); // an ellipsoid
//! }
//! let out = cocone(&coords, &CoconeOptions::default())?;
//! assert!(out.report.is_closed_manifold());
//! assert_eq!(out.report.genus(), Some(0));
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::delaunay3d::delaunay3d;
use crate::error::{Error, Result};
use crate::kernel::geometry::{cross3, sub3};
use crate::reconstruction3d::crust3d::{
    check_sharp_angle, face_vertices, faces, finish, Reconstruction3d, CLOSE_HOLES,
};
use crate::reconstruction3d::manifold::SHARP_ANGLE;
use crate::reconstruction3d::poles::poles_from_mesh;

/// Options of [`cocone`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct CoconeOptions {
    /// The cocone's half-angle around the tangent plane (radians, in `(0, pi / 2)`), `pi / 8` by
    /// default.
    pub theta: f64,
    /// Gap around an edge above which it is sharp in the manifold extraction (radians, in
    /// `(pi, 2 pi]`). Default [`SHARP_ANGLE`], `3 pi / 2`.
    pub sharp_angle: f64,
    /// Close the holes whose boundary has at most this many edges (as
    /// [`crate::reconstruction3d::crust3d::Crust3dOptions::close_holes`]). Default [`CLOSE_HOLES`].
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::finite_count"))]
    pub close_holes: usize,
    /// Keep the intermediate stages in [`Reconstruction3d::stages`].
    pub stages: bool,
}

impl CoconeOptions {
    /// Checks the values: `theta` in (0, pi / 2), `sharpAngle` in (pi, 2 pi] radians.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if !(self.theta > 0.0 && self.theta < std::f64::consts::FRAC_PI_2) {
            return Err(Error::InvalidArgument {
                argument: "theta",
                message: format!("{} is not an angle in (0, pi / 2) radians", self.theta),
            });
        }
        check_sharp_angle(self.sharp_angle)
    }
}

impl Default for CoconeOptions {
    fn default() -> Self {
        CoconeOptions {
            theta: std::f64::consts::FRAC_PI_8,
            sharp_angle: SHARP_ANGLE,
            close_holes: CLOSE_HOLES,
            stages: false,
        }
    }
}

type P3 = [f64; 3];

/// `(y - p) . v / |y - p|` for a point `y` (`None`: `y` is `p`).
fn cosine_at(p: P3, v: P3, y: P3) -> Option<f64> {
    direction_cosine(v, sub3(y, p))
}

/// `d . v / |d|` (`None` for `d = 0` or not finite).
fn direction_cosine(v: P3, d: P3) -> Option<f64> {
    let m = d[0].abs().max(d[1].abs()).max(d[2].abs());
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let d = [d[0] / m, d[1] / m, d[2] / m];
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    Some((d[0] * v[0] + d[1] * v[1] + d[2] * v[2]) / len)
}

/// Whether the Voronoi edge with cosines `fa` (its first end) and `fb` (its other end, or its
/// direction for a ray) meets the cocone of half-angle with sine `s`.
fn meets(fa: f64, fb: f64, s: f64) -> bool {
    !((fa > s && fb > s) || (fa < -s && fb < -s))
}

/// The cocone surface of the samples `coords` (x, y, z per sample). Errors as [`delaunay3d`] for
/// the samples, and for options out of range. See the [module documentation](self).
pub fn cocone(coords: &[f64], options: &CoconeOptions) -> Result<Reconstruction3d> {
    options.check()?;
    let mesh = delaunay3d(coords)?;
    let poles = poles_from_mesh(&mesh)?;
    let centres = mesh.circumcenters();
    let centre = |t: usize| [centres[3 * t], centres[3 * t + 1], centres[3 * t + 2]];
    let point = |i: u32| [coords[3 * i as usize], coords[3 * i as usize + 1], coords[3 * i as usize + 2]];
    let s = options.theta.sin();
    let mut candidates = Vec::new();
    for (t, k) in faces(&mesh) {
        let tri = face_vertices(&mesh, t, k);
        let a = centre(t);
        let nb = mesh.neighbors[4 * t + k];
        let (b, ray) = if nb >= 0 {
            (centre(nb as usize), false)
        } else {
            // The ray leaves the hull along the face's outward normal.
            let (p, q, r) = (point(tri[0]), point(tri[1]), point(tri[2]));
            (cross3(sub3(q, p), sub3(r, p)), true)
        };
        let keep = tri.iter().all(|&v| {
            let vi = 3 * v as usize;
            let pole = [poles.normals[vi], poles.normals[vi + 1], poles.normals[vi + 2]];
            if pole == [0.0; 3] {
                return true;
            }
            let p = point(v);
            let fa = cosine_at(p, pole, a);
            let fb = if ray { direction_cosine(pole, b) } else { cosine_at(p, pole, b) };
            match (fa, fb) {
                (Some(fa), Some(fb)) => meets(fa, fb, s),
                _ => false,
            }
        });
        if keep {
            candidates.extend(tri);
        }
    }
    let filtered = candidates.clone();
    Ok(finish(coords, poles, candidates, filtered, options.sharp_angle, options.close_holes, options.stages))
}
