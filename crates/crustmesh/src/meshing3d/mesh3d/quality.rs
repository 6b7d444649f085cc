//! Tetrahedral mesh quality: dihedral angles, radius-edge ratio, volume, and a dihedral histogram.
//!
//! A tetrahedron's six **dihedral angles** are the angles between its faces along its edges; a
//! *sliver* has four well-spread vertices close to one circle, so its radius-edge ratio is small
//! but some dihedral angles are close to 0 (and others close to 180) degrees. The **radius-edge
//! ratio** is the circumradius over the shortest edge (`sqrt(6)/4 = 0.612` for the regular
//! tetrahedron); Delaunay refinement bounds it, not the dihedral angles, which is why slivers
//! survive refinement and need [`super::slivers`].
//!
//! All measures are computed in floating point with `+ - * / sqrt` only (angles through
//! [`crate::kernel::geometry::atan2_portable`]), so they have the same bits natively and in wasm: the
//! refinement and sliver decisions taken on them do not depend on the platform.
//!
//! ```
//! use crustmesh::mesh3d::quality::{dihedral_angles, tet_quality};
//! let t = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
//! let angles = dihedral_angles(t);
//! assert!(angles.iter().all(|a| (a - 70.528_779).abs() < 1e-5)); // acos(1/3)
//! let q = tet_quality(&t.concat(), &[0, 1, 2, 3], 10.0);
//! assert!((q.max_radius_edge - 6f64.sqrt() / 4.0).abs() < 1e-12);
//! assert_eq!(q.slivers, 0);
//! ```

use crate::kernel::geometry::circumcenter_3d as circumcenter;
use crate::kernel::geometry::norm3 as norm;
use crate::kernel::geometry::{cross3, dot3, sub3};

/// The six edges of a tetrahedron `0 1 2 3`, as vertex positions.
pub const EDGES: [[usize; 2]; 6] = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];

/// The dihedral angles (degrees) of the tetrahedron `t` along its edges in [`EDGES`] order: 0 or
/// 180 for a flat one, 0 along an edge of a face without area.
pub fn dihedral_angles(t: [[f64; 3]; 4]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (k, &[i, j]) in EDGES.iter().enumerate() {
        // The other two vertices.
        let mut rest = (0..4).filter(|&m| m != i && m != j);
        let (p, q) = (rest.next().unwrap_or(0), rest.next().unwrap_or(0));
        let e = sub3(t[j], t[i]);
        let n1 = cross3(e, sub3(t[p], t[i]));
        let n2 = cross3(e, sub3(t[q], t[i]));
        let (l1, l2) = (norm(n1), norm(n2));
        if l1 > 0.0 && l2 > 0.0 && (l1 * l2).is_finite() {
            // The angle between the two half-planes: atan2 of |n1 x n2| (scaled by |e|) and n1.n2.
            let s = norm(cross3(n1, n2));
            let c = dot3(n1, n2);
            out[k] = crate::kernel::geometry::degrees(crate::kernel::geometry::atan2_portable(s, c));
        }
    }
    out
}

/// The signed volume of the tetrahedron `t` (positive when positively oriented).
pub fn volume(t: [[f64; 3]; 4]) -> f64 {
    dot3(sub3(t[1], t[0]), cross3(sub3(t[2], t[0]), sub3(t[3], t[0]))) / 6.0
}

/// The radius-edge ratio of `t` (circumradius over shortest edge; infinite for a flat one).
pub fn radius_edge(t: [[f64; 3]; 4]) -> f64 {
    let c = circumcenter(t[0], t[1], t[2], t[3]);
    let r = norm(sub3(c, t[0]));
    let shortest = EDGES.iter().map(|&[i, j]| norm(sub3(t[i], t[j]))).fold(f64::INFINITY, f64::min);
    let q = r / shortest;
    if q.is_finite() {
        q
    } else {
        f64::INFINITY
    }
}

/// Quality statistics of a tetrahedral mesh (see [`tet_quality`]).
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct TetQuality {
    /// The number of tetrahedra.
    pub tetrahedra: usize,
    /// The smallest dihedral angle (degrees; 0 for no tetrahedra).
    pub min_dihedral: f64,
    /// The largest dihedral angle (degrees).
    pub max_dihedral: f64,
    /// The mean of each tetrahedron's smallest dihedral angle (degrees).
    pub mean_min_dihedral: f64,
    /// The largest radius-edge ratio.
    pub max_radius_edge: f64,
    /// The smallest and the sum of the tetrahedra's volumes.
    pub min_volume: f64,
    /// The sum of the signed volumes.
    pub total_volume: f64,
    /// Tetrahedra with a dihedral angle below the sliver angle given to [`tet_quality`].
    pub slivers: usize,
    /// Every dihedral angle (six per tetrahedron) counted in 10-degree bins: `histogram[k]` counts
    /// the angles in `[10k, 10k + 10)` (180 in the last bin).
    pub histogram: [usize; 18],
}

/// The vertices of tetrahedron `t` of `tetrahedra` (four ids each) in `vertices` (x, y, z each).
pub fn corners(vertices: &[f64], tetrahedra: &[u32], t: usize) -> [[f64; 3]; 4] {
    [0, 1, 2, 3].map(|k| {
        let i = tetrahedra[4 * t + k] as usize * 3;
        [vertices[i], vertices[i + 1], vertices[i + 2]]
    })
}

/// The smallest dihedral angle of each tetrahedron (degrees).
pub fn min_dihedrals(vertices: &[f64], tetrahedra: &[u32]) -> Vec<f64> {
    (0..tetrahedra.len() / 4)
        .map(|t| dihedral_angles(corners(vertices, tetrahedra, t)).into_iter().fold(f64::INFINITY, f64::min))
        .collect()
}

/// The quality statistics of the tetrahedra `tetrahedra` (four vertex ids each, ids checked by the
/// caller) over `vertices`; `sliver_angle` (degrees) is the threshold of [`TetQuality::slivers`].
pub fn tet_quality(vertices: &[f64], tetrahedra: &[u32], sliver_angle: f64) -> TetQuality {
    let n = tetrahedra.len() / 4;
    let mut q = TetQuality {
        tetrahedra: n,
        min_dihedral: if n == 0 { 0.0 } else { f64::INFINITY },
        min_volume: if n == 0 { 0.0 } else { f64::INFINITY },
        ..TetQuality::default()
    };
    let mut sum_min = 0.0;
    for t in 0..n {
        let c = corners(vertices, tetrahedra, t);
        let angles = dihedral_angles(c);
        let lo = angles.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = angles.iter().copied().fold(0.0, f64::max);
        q.min_dihedral = q.min_dihedral.min(lo);
        q.max_dihedral = q.max_dihedral.max(hi);
        sum_min += lo;
        q.slivers += usize::from(lo < sliver_angle);
        for a in angles {
            q.histogram[((a / 10.0) as usize).min(17)] += 1;
        }
        q.max_radius_edge = q.max_radius_edge.max(radius_edge(c));
        let v = volume(c);
        q.min_volume = q.min_volume.min(v);
        q.total_volume += v;
    }
    if n > 0 {
        q.mean_min_dihedral = sum_min / n as f64;
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_right_corner_has_three_right_angles() {
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let a = dihedral_angles(t);
        // Edges at the corner: 90 degrees; the others: acos(1/sqrt(3)) = 54.7356.
        for k in 0..3 {
            assert!((a[k] - 90.0).abs() < 1e-9, "{a:?}");
        }
        for k in 3..6 {
            assert!((a[k] - 54.735_610_317).abs() < 1e-6, "{a:?}");
        }
        assert!((volume(t) - 1.0 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn a_sliver_has_small_and_large_angles_but_a_fair_radius_edge_ratio() {
        // Four points near the equator of the unit sphere, one lifted by h.
        let h = 0.01;
        let t = [[1.0, 0.0, h], [0.0, 1.0, -h], [-1.0, 0.0, h], [0.0, -1.0, -h]];
        let a = dihedral_angles(t);
        let lo = a.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = a.iter().copied().fold(0.0, f64::max);
        assert!(lo < 3.0 && hi > 177.0, "{a:?}");
        assert!(radius_edge(t) < 0.8);
        let q = tet_quality(&t.concat(), &[0, 1, 2, 3], 10.0);
        assert_eq!(q.slivers, 1);
        assert_eq!(q.histogram.iter().sum::<usize>(), 6);
    }
}
