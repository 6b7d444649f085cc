//! A static 2D k-d tree for nearest-point queries, where a Delaunay walk would be slowed down by
//! degenerate point sets (the medial-axis points of a symmetric curve are thousands of exactly
//! collinear and nearly coincident points, which make exact in-circle tests take their slow path).
//!
//! ```
//! use crustmesh::kdtree::KdTree;
//! let tree = KdTree::new(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 5.0, 5.0]);
//! assert_eq!(tree.nearest([0.9, 0.2]).map(|(i, _)| i), Some(1));
//! assert_eq!(KdTree::new(&[]).nearest([0.0, 0.0]), None);
//! ```

/// Points (x, y pairs) arranged for nearest-neighbour queries in O(log n) expected time.
#[derive(Debug, Clone, Default)]
pub struct KdTree {
    /// The points in tree order: the median of each range is its node.
    points: Vec<[f64; 2]>,
    /// The input index of each point in tree order.
    ids: Vec<u32>,
}

impl KdTree {
    /// Builds the tree (O(n log n)). Non-finite points are left out.
    pub fn new(coords: &[f64]) -> KdTree {
        let mut items: Vec<([f64; 2], u32)> = coords
            .chunks_exact(2)
            .enumerate()
            .filter(|(_, p)| p[0].is_finite() && p[1].is_finite())
            .map(|(i, p)| ([p[0], p[1]], i as u32))
            .collect();
        build(&mut items, 0);
        KdTree { points: items.iter().map(|e| e.0).collect(), ids: items.iter().map(|e| e.1).collect() }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The input index of the point nearest to `q`, and its distance (ties: the first found).
    pub fn nearest(&self, q: [f64; 2]) -> Option<(usize, f64)> {
        if self.points.is_empty() || !q[0].is_finite() || !q[1].is_finite() {
            return None;
        }
        let mut best = (usize::MAX, f64::INFINITY);
        self.search(0, self.points.len(), 0, q, [0.0, 0.0], &mut best);
        Some((self.ids[best.0] as usize, best.1.sqrt()))
    }

    /// Visits the range `lo..hi` (split on `axis`) near side first. `offset` holds, per axis, the
    /// distance from `q` to the range's box on that axis (Arya and Mount's incremental distance), so a
    /// range is skipped when its box is no closer than the best point found: it could not hold a
    /// strictly closer one. The visiting order, and so the choice among equally near points, is that
    /// of the plain search that prunes by the splitting line alone.
    fn search(&self, lo: usize, hi: usize, axis: usize, q: [f64; 2], offset: [f64; 2], best: &mut (usize, f64)) {
        if lo >= hi {
            return;
        }
        let mid = (lo + hi) / 2;
        let p = self.points[mid];
        let d = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        if d < best.1 {
            *best = (mid, d);
        }
        let delta = q[axis] - p[axis];
        let (near, far) = if delta < 0.0 { ((lo, mid), (mid + 1, hi)) } else { ((mid + 1, hi), (lo, mid)) };
        self.search(near.0, near.1, 1 - axis, q, offset, best);
        let mut far_offset = offset;
        far_offset[axis] = delta.abs();
        if far_offset[0] * far_offset[0] + far_offset[1] * far_offset[1] < best.1 {
            self.search(far.0, far.1, 1 - axis, q, far_offset, best);
        }
    }
}

/// Arranges `items` so that each range's median (by the axis of its depth) is at its middle, with
/// smaller coordinates before it.
fn build(items: &mut [([f64; 2], u32)], axis: usize) {
    if items.len() <= 1 {
        return;
    }
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| a.0[axis].total_cmp(&b.0[axis]));
    let (left, right) = items.split_at_mut(mid);
    build(left, 1 - axis);
    build(&mut right[1..], 1 - axis);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_matches_brute_force_on_degenerate_sets() {
        let mut coords = Vec::new();
        for i in 0..500 {
            coords.extend_from_slice(&[i as f64 * 0.01, 0.0]); // collinear
            coords.extend_from_slice(&[i as f64 * 0.01, 1e-12]); // nearly coincident with them
        }
        for k in 0..100 {
            coords.extend_from_slice(&[(k as f64 * 0.37) % 5.0, (k as f64 * 0.71) % 2.0 - 1.0]);
        }
        let tree = KdTree::new(&coords);
        for k in 0..300 {
            let q = [(k as f64 * 0.113) % 5.5 - 0.2, (k as f64 * 0.29) % 2.4 - 1.2];
            let dist = |p: &[f64]| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
            let brute = coords.chunks_exact(2).map(dist).fold(f64::INFINITY, f64::min);
            let (i, d) = tree.nearest(q).unwrap();
            assert_eq!(d, brute);
            assert_eq!(dist(&coords[2 * i..2 * i + 2]), brute);
        }
    }

    /// The search pruned by the splitting line alone (the reference order of visits).
    fn plain(tree: &KdTree, lo: usize, hi: usize, axis: usize, q: [f64; 2], best: &mut (usize, f64)) {
        if lo >= hi {
            return;
        }
        let mid = (lo + hi) / 2;
        let p = tree.points[mid];
        let d = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        if d < best.1 {
            *best = (mid, d);
        }
        let delta = q[axis] - p[axis];
        let (near, far) = if delta < 0.0 { ((lo, mid), (mid + 1, hi)) } else { ((mid + 1, hi), (lo, mid)) };
        plain(tree, near.0, near.1, 1 - axis, q, best);
        if delta * delta < best.1 {
            plain(tree, far.0, far.1, 1 - axis, q, best);
        }
    }

    #[test]
    fn pruning_by_the_box_keeps_the_choice_among_ties() {
        // A lattice (every query at a lattice point's centre has four equally near points) and a
        // circle of points (queries at its centre: all equally near).
        let mut coords = Vec::new();
        for i in 0..40 {
            for j in 0..40 {
                coords.extend_from_slice(&[i as f64, j as f64]);
            }
        }
        for k in 0..64 {
            let t = k as f64 * std::f64::consts::TAU / 64.0;
            coords.extend_from_slice(&[100.0 + 3.0 * t.cos(), 3.0 * t.sin()]);
        }
        let tree = KdTree::new(&coords);
        let mut queries = vec![[100.0, 0.0]];
        for k in 0..2000 {
            queries.push([(k % 45) as f64 * 0.5 - 2.0, (k / 45) as f64 * 0.5 - 2.0]);
        }
        for q in queries {
            let mut best = (usize::MAX, f64::INFINITY);
            plain(&tree, 0, tree.points.len(), 0, q, &mut best);
            let (i, d) = tree.nearest(q).unwrap();
            assert_eq!((i, d), (tree.ids[best.0] as usize, best.1.sqrt()), "{q:?}");
        }
    }
}
