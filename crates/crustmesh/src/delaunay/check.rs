//! Invariant checkers, one per structure, used by unit tests, property tests and fuzz targets.
//!
//! Each returns `Ok(())` or a message naming the first violated invariant and where. All geometric
//! decisions use the exact predicates, so a passing check is a proof, not an approximation.

use crate::delaunay::{next_halfedge, Orientation, Triangulation, EMPTY};
use crate::kernel::predicates::{incircle, orient2d};

fn point(coords: &[f64], i: u32) -> [f64; 2] {
    [coords[2 * i as usize], coords[2 * i as usize + 1]]
}

/// Checks a [`Triangulation`] of `coords`:
/// - array shapes, ids in range, no repeated vertex in a triangle;
/// - halfedge symmetry: `halfedges[halfedges[e]] == e`, joining the same two points reversed;
/// - every triangle non-degenerate and in the triangulation's [`Orientation`] (exact orient2d);
/// - the hull: consecutive hull vertices are joined by hull halfedges, every hull halfedge is used
///   once, and the hull turns consistently (convex, exact orient2d);
/// - the Delaunay property on every interior edge (exact incircle: no opposite vertex strictly
///   inside a circumcircle);
/// - every distinct input point is a vertex; Euler's formula `triangles = 2n - 2 - hull`.
pub fn check_triangulation(coords: &[f64], t: &Triangulation) -> Result<(), String> {
    let n = coords.len() / 2;
    let tris = &t.triangles;
    let half = &t.halfedges;
    if tris.len() % 3 != 0 || half.len() != tris.len() {
        return Err(format!("shape: {} triangle entries and {} halfedges", tris.len(), half.len()));
    }
    if let Some(e) = tris.iter().position(|&v| v as usize >= n) {
        return Err(format!("triangles[{e}] = {} is not a point id (n = {n})", tris[e]));
    }
    let sign = match t.orientation() {
        Orientation::CounterClockwise => 1.0,
        Orientation::Clockwise => -1.0,
    };
    for tri in 0..t.len() {
        let [a, b, c] = [tris[3 * tri], tris[3 * tri + 1], tris[3 * tri + 2]];
        if a == b || b == c || a == c {
            return Err(format!("triangle {tri} repeats a vertex: {a} {b} {c}"));
        }
        let o = orient2d(point(coords, a), point(coords, b), point(coords, c)) * sign;
        if o <= 0.0 {
            return Err(format!(
                "triangle {tri} ({a} {b} {c}) is {}",
                if o == 0.0 { "degenerate" } else { "in the wrong orientation" }
            ));
        }
    }
    let mut hull_edges = 0usize;
    for e in 0..half.len() {
        let o = half[e];
        if o == EMPTY {
            hull_edges += 1;
            continue;
        }
        if o < 0 || o as usize >= half.len() {
            return Err(format!("halfedges[{e}] = {o} is out of range"));
        }
        let o = o as usize;
        if half[o] != e as i32 {
            return Err(format!("halfedges not symmetric: halfedges[{e}] = {o}, halfedges[{o}] = {}", half[o]));
        }
        if tris[e] != tris[next_halfedge(o)] || tris[next_halfedge(e)] != tris[o] {
            return Err(format!("halfedges {e} and {o} do not join the same points"));
        }
        // Delaunay: the vertex opposite the twin is not inside this triangle's circumcircle.
        if e < o {
            let tri = e / 3;
            let [a, b, c] = [tris[3 * tri], tris[3 * tri + 1], tris[3 * tri + 2]];
            let far = tris[next_halfedge(next_halfedge(o))];
            let inside = incircle(point(coords, a), point(coords, b), point(coords, c), point(coords, far)) * sign;
            if inside > 0.0 {
                return Err(format!(
                    "edge {}-{} is not Delaunay: point {far} is inside the circumcircle of triangle {tri}",
                    tris[e],
                    tris[next_halfedge(e)]
                ));
            }
        }
    }
    check_hull(coords, t, hull_edges, sign)?;
    check_vertices(coords, t)
}

/// How far (relative to its length) a split point may lie off its input segment: split points are
/// rounded constructions.
pub const SEGMENT_TOLERANCE: f64 = 1e-9;

/// How far, in units of the segment's coordinates' rounding (`f64::EPSILON` times the largest
/// coordinate magnitude of its two ends), a split point may lie off its input segment whatever the
/// segment's length: a point constructed on a segment a few ulps long is still rounded to the
/// coordinates' grid, an ulp off the line, which is a large fraction of such a segment's length.
pub const SEGMENT_ROUNDING_ULPS: f64 = 4.0;

/// Checks a [`Mesh2D`](crate::Mesh2D) of a validated [`Pslg`](crate::Pslg):
/// - every triangle counter-clockwise and non-degenerate (exact orient2d), ids in range;
/// - every edge in at most two triangles, with opposite directions (an oriented manifold);
/// - every input segment is a chain of mesh segment edges joining its two ends, every chain vertex
///   within [`SEGMENT_TOLERANCE`] of the segment's length, or [`SEGMENT_ROUNDING_ULPS`] of its
///   coordinates' rounding, of the segment;
/// - constrained Delaunay: across every interior edge that is not a mesh segment, the opposite
///   vertex is not inside the circumcircle (exact incircle).
pub fn check_mesh(pslg: &crate::Pslg, mesh: &crate::Mesh2D) -> Result<(), String> {
    use std::collections::HashMap;
    let n = mesh.vertices.len() / 2;
    let p = |i: u32| mesh.vertex(i);
    if mesh.triangles.len() % 3 != 0 {
        return Err("triangles: length is not a multiple of 3".into());
    }
    if let Some(k) = mesh.triangles.iter().chain(mesh.segments.iter()).position(|&v| v as usize >= n) {
        return Err(format!("vertex id out of range at {k}"));
    }
    let mut edges: HashMap<(u32, u32), (usize, usize)> = HashMap::new(); // directed edge -> (triangle, corner)
    for (t, tri) in mesh.triangles.chunks_exact(3).enumerate() {
        if orient2d(p(tri[0]), p(tri[1]), p(tri[2])) <= 0.0 {
            return Err(format!("triangle {t} ({:?}) is not counter-clockwise", tri));
        }
        for k in 0..3 {
            if edges.insert((tri[k], tri[(k + 1) % 3]), (t, k)).is_some() {
                return Err(format!("edge {}-{} is used twice in the same direction", tri[k], tri[(k + 1) % 3]));
            }
        }
    }
    let mut is_segment: HashMap<(u32, u32), bool> = HashMap::new();
    let mut adjacency: HashMap<u32, Vec<u32>> = HashMap::new();
    for s in mesh.segments.chunks_exact(2) {
        is_segment.insert((s[0].min(s[1]), s[0].max(s[1])), true);
        adjacency.entry(s[0]).or_default().push(s[1]);
        adjacency.entry(s[1]).or_default().push(s[0]);
    }
    // Constrained Delaunay across non-segment interior edges.
    for (&(a, b), &(t, k)) in &edges {
        // The domain's boundary is made of segments (else a triangle is missing or extra).
        if !edges.contains_key(&(b, a)) && !is_segment.contains_key(&(a.min(b), a.max(b))) {
            return Err(format!("boundary edge {a}-{b} (triangle {t}) is not a segment"));
        }
        if a > b || is_segment.contains_key(&(a, b)) {
            continue;
        }
        if let Some(&(u, kk)) = edges.get(&(b, a)) {
            let tri = &mesh.triangles[3 * t..3 * t + 3];
            let far = mesh.triangles[3 * u + (kk + 2) % 3];
            if incircle(p(tri[0]), p(tri[1]), p(tri[2]), p(far)) > 0.0 {
                return Err(format!(
                    "edge {a}-{b} (triangle {t}, corner {k}) is not constrained Delaunay: {far} is inside"
                ));
            }
        }
    }
    // Every input segment is a chain of mesh segments.
    let v = &pslg.vertices;
    for (k, s) in pslg.segments.chunks_exact(2).enumerate() {
        let (a, b) = (s[0], s[1]);
        let (pa, pb) = ([v[2 * a as usize], v[2 * a as usize + 1]], [v[2 * b as usize], v[2 * b as usize + 1]]);
        let len = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        let scale = pa.iter().chain(&pb).fold(0.0f64, |m, x| m.max(x.abs()));
        let tolerance = (SEGMENT_TOLERANCE * len).max(SEGMENT_ROUNDING_ULPS * f64::EPSILON * scale);
        let on_segment = |q: [f64; 2]| {
            let t = ((q[0] - pa[0]) * (pb[0] - pa[0]) + (q[1] - pa[1]) * (pb[1] - pa[1])) / (len * len);
            let d = (q[0] - pa[0] - t * (pb[0] - pa[0])).hypot(q[1] - pa[1] - t * (pb[1] - pa[1]));
            (-tolerance / len..=1.0 + tolerance / len).contains(&t) && d <= tolerance
        };
        // Search from a along segment edges whose vertices lie on the segment for b: depth first,
        // nearest to b first. (A greedy walk is not enough: an input vertex within the tolerance of
        // the segment, on another segment through a, can tie with the chain's next vertex, the
        // distances to b rounding equal, and lead the walk astray; fuzzing found one.)
        let mut visited = std::collections::HashSet::from([a]);
        let mut stack = vec![a];
        let mut found = false;
        let mut stuck = a;
        while let Some(cur) = stack.pop() {
            if cur == b {
                found = true;
                break;
            }
            stuck = cur;
            let mut next: Vec<u32> = adjacency
                .get(&cur)
                .map(|list| list.iter().copied().filter(|&w| !visited.contains(&w) && on_segment(p(w))).collect())
                .unwrap_or_default();
            let d = |w: u32| (p(w)[0] - pb[0]).hypot(p(w)[1] - pb[1]);
            // Farthest first onto the stack, so the nearest is explored first.
            next.sort_by(|&x, &y| d(y).total_cmp(&d(x)));
            for w in next {
                visited.insert(w);
                stack.push(w);
            }
        }
        if !found {
            return Err(format!("input segment {k} ({a}-{b}) is not a chain of mesh segments (stuck at {stuck})"));
        }
    }
    Ok(())
}

fn check_hull(coords: &[f64], t: &Triangulation, hull_edges: usize, sign: f64) -> Result<(), String> {
    let hull = &t.hull;
    let n = coords.len() / 2;
    if let Some(i) = hull.iter().position(|&v| v as usize >= n) {
        return Err(format!("hull[{i}] = {} is not a point id", hull[i]));
    }
    if t.is_empty() {
        return Ok(());
    }
    if hull.len() != hull_edges {
        return Err(format!("hull has {} vertices but there are {hull_edges} hull halfedges", hull.len()));
    }
    // Each hull edge hull[i] -> hull[i+1] must be a halfedge with no twin.
    let mut outgoing = vec![u32::MAX; n];
    for e in 0..t.halfedges.len() {
        if t.halfedges[e] == EMPTY {
            let from = t.triangles[e] as usize;
            if outgoing[from] != u32::MAX {
                return Err(format!("point {from} starts two hull edges"));
            }
            outgoing[from] = t.triangles[next_halfedge(e)];
        }
    }
    for i in 0..hull.len() {
        let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
        if outgoing[a as usize] != b {
            return Err(format!("hull[{i}] -> hull[{}] ({a} -> {b}) is not a hull edge", (i + 1) % hull.len()));
        }
        let c = hull[(i + 2) % hull.len()];
        if orient2d(point(coords, a), point(coords, b), point(coords, c)) * sign < 0.0 {
            return Err(format!("hull is not convex at hull[{}] = {b}", (i + 1) % hull.len()));
        }
    }
    Ok(())
}

fn check_vertices(coords: &[f64], t: &Triangulation) -> Result<(), String> {
    let n = coords.len() / 2;
    let mut used = vec![false; n];
    for &v in t.triangles.iter().chain(t.hull.iter()) {
        used[v as usize] = true;
    }
    // Sort by position: an unused point must share its position with a used one. (`+ 0.0`: -0 and
    // 0 are one position, and total_cmp must not sort them apart.)
    let key = |i: usize| (coords[2 * i] + 0.0, coords[2 * i + 1] + 0.0);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| key(a).0.total_cmp(&key(b).0).then(key(a).1.total_cmp(&key(b).1)));
    let mut distinct = 0usize;
    let mut start = 0;
    while start < n {
        let mut end = start + 1;
        while end < n && key(order[end]) == key(order[start]) {
            end += 1;
        }
        distinct += 1;
        let group = &order[start..end];
        let used_count = group.iter().filter(|&&i| used[i]).count();
        if used_count != 1 {
            return Err(format!(
                "point {} (and {} copies) is used by {used_count} vertices, expected exactly 1",
                group[0],
                group.len() - 1
            ));
        }
        start = end;
    }
    if !t.is_empty() && t.len() != 2 * distinct - 2 - t.hull.len() {
        return Err(format!(
            "Euler's formula fails: {} triangles, {distinct} distinct points, hull of {}",
            t.len(),
            t.hull.len()
        ));
    }
    Ok(())
}
