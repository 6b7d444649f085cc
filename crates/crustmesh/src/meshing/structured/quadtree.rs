//! The quadtree mesh: an adaptive quadtree over the bounding box (a square of the box's larger side
//! at its lower-left corner), cells meeting the boundary split down to size `h` or less, cells
//! meeting the domain down to [`QUADTREE_MAX_CELL_FACTOR`] `h` or less, then 2:1 balanced (leaves
//! sharing an edge differ in size by at most a factor 2). The leaves' corners strictly inside the
//! domain and at least [`QUADTREE_CLEARANCE`] times the smallest incident cell's size from the
//! boundary, with the rings resampled at about `h`, are triangulated: the constrained Delaunay
//! triangulation with the resampled rings as segments ([`crate::meshing::ruppert::constrained`]), holes
//! removed by the even-odd rule.

use super::StructuredOptions;
use super::{finish, invalid, over_budget, ring_segments, triangulate_loops, SegmentGrid, Shape, Side};
use crate::error::Result;
use crate::kernel::predicates::orient2d;
use crate::meshing::mesh::Mesh2D;
use crate::meshing::pslg::Pslg;
use std::collections::HashMap;

/// Cells inside the domain are at most this times `h`.
pub const QUADTREE_MAX_CELL_FACTOR: f64 = 8.0;
/// A leaf corner is a mesh vertex when at least this times its (smallest) cell's size away from the
/// boundary.
pub const QUADTREE_CLEARANCE: f64 = 0.4;
/// The deepest level (2^48 cells a side: beyond any budget).
const MAX_LEVEL: u32 = 48;

type Key = (u32, u64, u64);

struct Tree {
    origin: [f64; 2],
    side: f64,
    depth: u32,
    /// Leaves and the (domain edge) segments meeting each.
    leaves: HashMap<Key, Vec<u32>>,
}

impl Tree {
    /// Cell `key` as x0, y0, x1, y1 (dyadic fractions of the side: a corner has one value at every
    /// level).
    fn cell(&self, (l, i, j): Key) -> [f64; 4] {
        let c = |k: u64, o: f64| o + self.side * (k as f64 / (1u64 << l) as f64);
        [c(i, self.origin[0]), c(j, self.origin[1]), c(i + 1, self.origin[0]), c(j + 1, self.origin[1])]
    }

    fn size(&self, l: u32) -> f64 {
        self.side / (1u64 << l) as f64
    }
}

/// The closed segment `ab` meets the closed box (exact: the box's and the segment's extents overlap
/// and the box's corners are not all strictly on one side of the segment's line).
fn meets_box(a: [f64; 2], b: [f64; 2], bx: [f64; 4]) -> bool {
    if a[0].max(b[0]) < bx[0] || a[0].min(b[0]) > bx[2] || a[1].max(b[1]) < bx[1] || a[1].min(b[1]) > bx[3] {
        return false;
    }
    let signs = [[bx[0], bx[1]], [bx[2], bx[1]], [bx[2], bx[3]], [bx[0], bx[3]]].map(|q| orient2d(a, b, q));
    !(signs.iter().all(|&o| o > 0.0) || signs.iter().all(|&o| o < 0.0))
}

fn build(shape: &Shape, options: &StructuredOptions) -> Result<Tree> {
    let h = shape.h;
    let [x0, y0, x1, y1] = shape.bbox;
    let side = (x1 - x0).max(y1 - y0);
    if !(side > 0.0 && side.is_finite()) {
        return Err(invalid("shape", "the bounding box has no extent".into()));
    }
    // Boundary cells alone are about twice the perimeter over h.
    let estimate = 2.0 * shape.perimeter() / h;
    if estimate > options.max_triangles as f64 {
        return Err(over_budget(h, estimate, options));
    }
    let mut depth = 0;
    while side / (1u64 << depth) as f64 > h {
        depth += 1;
        if depth > MAX_LEVEL {
            return Err(over_budget(h, (side / h).powi(2), options));
        }
    }
    let mut tree = Tree { origin: [x0, y0], side, depth, leaves: HashMap::new() };
    let max_cell = QUADTREE_MAX_CELL_FACTOR * h;
    let budget = options.max_triangles;
    let all: Vec<u32> = (0..shape.domain.edges.len() as u32).collect();
    let mut stack: Vec<(Key, Vec<u32>)> = vec![((0, 0, 0), all)];
    while let Some((key, segments)) = stack.pop() {
        let l = key.0;
        let size = tree.size(l);
        let meets = !segments.is_empty();
        let split = l < depth && ((meets && size > h) || (size > max_cell && (meets || inside(shape, &tree, key))));
        if !split {
            tree.leaves.insert(key, segments);
            continue;
        }
        if tree.leaves.len() + stack.len() + 4 > budget {
            return Err(over_budget(h, (tree.leaves.len() + stack.len()) as f64 * 2.0, options));
        }
        stack.extend(children(shape, &tree, key, &segments));
    }
    balance(shape, &mut tree, options)?;
    Ok(tree)
}

/// The four children of a cell, each with those of the cell's segments that meet it.
fn children(shape: &Shape, tree: &Tree, (l, i, j): Key, segments: &[u32]) -> [(Key, Vec<u32>); 4] {
    [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(di, dj)| {
        let child = (l + 1, 2 * i + di, 2 * j + dj);
        let bx = tree.cell(child);
        let kept = segments
            .iter()
            .copied()
            .filter(|&s| {
                let [a, b] = shape.domain.edges[s as usize];
                meets_box(a, b, bx)
            })
            .collect();
        (child, kept)
    })
}

/// The cell's centre is inside the domain (for cells meeting no segment: all in or all out).
fn inside(shape: &Shape, tree: &Tree, key: Key) -> bool {
    let c = tree.cell(key);
    shape.domain.classify([(c[0] + c[2]) / 2.0, (c[1] + c[3]) / 2.0]) == Side::Inside
}

/// Splits leaves until leaves sharing an edge differ by at most one level.
fn balance(shape: &Shape, tree: &mut Tree, options: &StructuredOptions) -> Result<()> {
    let mut queue: Vec<Key> = tree.leaves.keys().copied().collect();
    queue.sort_unstable();
    while let Some(key) = queue.pop() {
        if !tree.leaves.contains_key(&key) {
            continue;
        }
        let (l, i, j) = key;
        let n = 1u64 << l;
        for (di, dj) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
            let (ni, nj) = (i as i64 + di, j as i64 + dj);
            if ni < 0 || nj < 0 || ni as u64 >= n || nj as u64 >= n {
                continue;
            }
            let (ni, nj) = (ni as u64, nj as u64);
            // The leaf covering the neighbour position, split until it is at most one level coarser.
            for _ in 0..=l {
                let covering =
                    (0..=l).rev().map(|ll| (ll, ni >> (l - ll), nj >> (l - ll))).find(|k| tree.leaves.contains_key(k));
                let Some(leaf) = covering.filter(|k| k.0 + 1 < l) else { break };
                if tree.leaves.len() + 3 > options.max_triangles {
                    return Err(over_budget(shape.h, tree.leaves.len() as f64 * 2.0, options));
                }
                let segments = tree.leaves.remove(&leaf).unwrap_or_default();
                for (child, kept) in children(shape, tree, leaf, &segments) {
                    tree.leaves.insert(child, kept);
                    queue.push(child);
                }
            }
        }
    }
    Ok(())
}

/// The quadtree's leaves as x0, y0, x1, y1, sorted by level then position: all of them, over the
/// square on the bounding box (the lesson's overlay; leaves outside the domain included).
///
/// # Errors
/// As [`super::structured_mesh`].
pub fn quadtree_cells(shape: &Pslg, options: &StructuredOptions) -> Result<Vec<[f64; 4]>> {
    let Some(prepared) = Shape::prepare(shape, options)? else {
        return Ok(Vec::new());
    };
    let tree = build(&prepared, options)?;
    let mut keys: Vec<Key> = tree.leaves.keys().copied().collect();
    keys.sort_unstable();
    Ok(keys.into_iter().map(|k| tree.cell(k)).collect())
}

pub(crate) fn quadtree_mesh(shape: &Shape, options: &StructuredOptions) -> Result<Mesh2D> {
    let tree = build(shape, options)?;
    let mut points = shape.vertices.clone();
    let rings = shape.resample(&mut points, options)?;
    // Leaf corners on the finest level's lattice, with the smallest size of a leaf at each.
    let mut corners: HashMap<(u64, u64), u32> = HashMap::new();
    for &(l, i, j) in tree.leaves.keys() {
        let shift = tree.depth - l;
        for (di, dj) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let key = ((i + di) << shift, (j + dj) << shift);
            let level = corners.entry(key).or_insert(l);
            *level = (*level).max(l);
        }
    }
    let mut keys: Vec<((u64, u64), u32)> = corners.into_iter().collect();
    keys.sort_unstable();
    let edges = shape.domain.edges.clone();
    let grid = SegmentGrid::new(edges, shape.h, [shape.bbox[0], shape.bbox[1]]);
    let mut scratch = Vec::new();
    let mut interior = Vec::new();
    for ((i, j), l) in keys {
        let c = tree.cell((tree.depth, i, j));
        let q = [c[0], c[1]];
        let clearance = QUADTREE_CLEARANCE * tree.size(l);
        if shape.domain.classify(q) == Side::Inside && grid.distance_within(q, clearance, &mut scratch) >= clearance {
            interior.push(points.len() as u32);
            points.push(q);
        }
    }
    let (segments, sources) = ring_segments(&rings);
    let loops: Vec<[u32; 2]> = segments.chunks_exact(2).map(|s| [s[0], s[1]]).collect();
    let triangles = triangulate_loops(&points, &loops, &interior)?;
    Ok(finish(&points, triangles, segments, sources, shape.vertices.len()))
}
