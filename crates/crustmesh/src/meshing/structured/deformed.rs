//! The deformed grid: an `n x m` grid of the unit square mapped onto a polygon without holes by
//! transfinite (Coons) interpolation of its four sides.
//!
//! The four corners are the ring vertices nearest the bounding box's corners when those are four
//! distinct vertices in ring order, else the vertex nearest the lower-left corner and the vertices
//! nearest a quarter, half and three quarters of the perimeter from it. Opposite sides get the same
//! number of pieces (`round(length / h)` of the longer, at least the number of input edges on either),
//! distributed over the side's input edges in proportion to their lengths, at least one each, so every
//! input vertex is a grid node. Each quad is split along the diagonal giving the larger smallest
//! angle. A folded map (a triangle not counter-clockwise, exact) gets Laplacian smoothing sweeps of
//! the interior nodes, the boundary fixed; still folded, it is an error naming `shape`.

use super::{distance, finish, invalid, over_budget, Shape, StructuredOptions};
use crate::error::Result;
use crate::kernel::predicates::orient2d;
use crate::meshing::mesh::{min_angle, Mesh2D};

/// The most Laplacian smoothing sweeps tried on a folded deformed grid.
pub const MAX_SMOOTHING_SWEEPS: usize = 200;

/// A ring vertex (or a point added on a ring edge of a triangle) with the input segment of the edge
/// that follows it.
#[derive(Clone, Copy)]
struct Corner {
    id: u32,
    p: [f64; 2],
    source: u32,
}

pub(crate) fn deformed_grid(shape: &Shape, options: &StructuredOptions) -> Result<Mesh2D> {
    if shape.rings.len() != 1 || shape.rings[0].hole {
        return Err(invalid(
            "shape",
            format!(
                "the deformed grid maps a square onto one polygon without holes; this shape has {} rings",
                shape.rings.len()
            ),
        ));
    }
    let ring = &shape.rings[0];
    let mut points = shape.vertices.clone();
    let input_count = points.len();
    let mut ring: Vec<Corner> = ring
        .ids
        .iter()
        .zip(&ring.sources)
        .map(|(&id, &source)| Corner { id, p: points[id as usize], source })
        .collect();
    // A triangle gets a fourth corner: the midpoint of its longest edge.
    while ring.len() < 4 {
        let m = ring.len();
        let k = (0..m)
            .max_by(|&a, &b| {
                distance(ring[a].p, ring[(a + 1) % m].p).total_cmp(&distance(ring[b].p, ring[(b + 1) % m].p))
            })
            .unwrap_or(0);
        let p = super::lerp(ring[k].p, ring[(k + 1) % m].p, 0.5);
        points.push(p);
        ring.insert(k + 1, Corner { id: (points.len() - 1) as u32, p, source: ring[k].source });
    }
    let m = ring.len();
    let corners = choose_corners(&ring, shape.bbox);
    // The four sides as runs of ring vertices, corner to corner (inclusive).
    let sides: Vec<Vec<Corner>> = (0..4)
        .map(|s| {
            let (from, to) = (corners[s], corners[(s + 1) % 4]);
            let len = (to + m - from) % m;
            (0..=len).map(|k| ring[(from + k) % m]).collect()
        })
        .collect();
    let length = |side: &[Corner]| side.windows(2).map(|w| distance(w[0].p, w[1].p)).sum::<f64>();
    let h = shape.h;
    let count = |a: &[Corner], b: &[Corner]| {
        let by_size = (length(a).max(length(b)) / h).round().max(1.0);
        by_size.max((a.len() - 1) as f64).max((b.len() - 1) as f64)
    };
    let (n, mm) = (count(&sides[0], &sides[2]), count(&sides[1], &sides[3]));
    let estimate = 2.0 * n * mm;
    if estimate > options.max_triangles as f64 {
        return Err(over_budget(h, estimate, options));
    }
    let (n, mm) = (n as usize, mm as usize);
    // Resampled sides: (point, id or u32::MAX for a new point, source of the following edge).
    let mut resampled: Vec<Vec<([f64; 2], u32, u32)>> =
        sides.iter().enumerate().map(|(s, side)| resample_side(side, if s % 2 == 0 { n } else { mm })).collect();
    // Bottom and right run forward; top and left run backward in (i, j).
    resampled[2].reverse();
    resampled[3].reverse();
    let fractions = |side: &[([f64; 2], u32, u32)]| {
        let mut acc = vec![0.0];
        for w in side.windows(2) {
            acc.push(acc[acc.len() - 1] + distance(w[0].0, w[1].0));
        }
        let total = acc[acc.len() - 1];
        acc.iter().map(|a| if total > 0.0 { a / total } else { 0.0 }).collect::<Vec<f64>>()
    };
    let (fb, ft, fl, fr) =
        (fractions(&resampled[0]), fractions(&resampled[2]), fractions(&resampled[3]), fractions(&resampled[1]));
    let (bottom, right, top, left) = (&resampled[0], &resampled[1], &resampled[2], &resampled[3]);
    let (p00, p10, p11, p01) = (bottom[0].0, bottom[n].0, top[n].0, top[0].0);
    // Node positions and ids, (i, j) at i + j (n + 1).
    let width = n + 1;
    let mut pos = vec![[0.0; 2]; width * (mm + 1)];
    let mut ids = vec![u32::MAX; width * (mm + 1)];
    let mut fixed = vec![false; width * (mm + 1)];
    let mut set = |i: usize, j: usize, q: ([f64; 2], u32, u32), pos: &mut Vec<[f64; 2]>| {
        pos[i + j * width] = q.0;
        ids[i + j * width] = q.1;
        fixed[i + j * width] = true;
    };
    for i in 0..=n {
        set(i, 0, bottom[i], &mut pos);
        set(i, mm, top[i], &mut pos);
    }
    for j in 0..=mm {
        set(0, j, left[j], &mut pos);
        set(n, j, right[j], &mut pos);
    }
    for j in 1..mm {
        for i in 1..n {
            let (u, v) = ((fb[i] + ft[i]) / 2.0, (fl[j] + fr[j]) / 2.0);
            let (b, t, l, r) = (bottom[i].0, top[i].0, left[j].0, right[j].0);
            let coons = |k: usize| {
                (1.0 - v) * b[k] + v * t[k] + (1.0 - u) * l[k] + u * r[k]
                    - ((1.0 - u) * (1.0 - v) * p00[k]
                        + u * (1.0 - v) * p10[k]
                        + (1.0 - u) * v * p01[k]
                        + u * v * p11[k])
            };
            pos[i + j * width] = [coons(0), coons(1)];
        }
    }
    let mut triangles = split_quads(&pos, n, mm);
    let mut sweeps = 0;
    while triangles.is_none() && sweeps < MAX_SMOOTHING_SWEEPS {
        for j in 1..mm {
            for i in 1..n {
                let k = i + j * width;
                let (a, b, c, d) = (pos[k - 1], pos[k + 1], pos[k - width], pos[k + width]);
                pos[k] = [(a[0] + b[0] + c[0] + d[0]) / 4.0, (a[1] + b[1] + c[1] + d[1]) / 4.0];
            }
        }
        sweeps += 1;
        triangles = split_quads(&pos, n, mm);
    }
    let Some(local) = triangles else {
        return Err(invalid(
            "shape",
            format!(
                "the deformed grid folds over: the shape is too far from a quadrilateral \
                 ({MAX_SMOOTHING_SWEEPS} smoothing sweeps did not unfold it)"
            ),
        ));
    };
    // Ids: input vertices keep theirs, new nodes follow.
    for (k, id) in ids.iter_mut().enumerate() {
        if *id == u32::MAX {
            points.push(pos[k]);
            *id = (points.len() - 1) as u32;
        }
    }
    let triangles: Vec<u32> = local.iter().map(|&k| ids[k as usize]).collect();
    // The boundary counter-clockwise: bottom, right, top backwards, left backwards.
    let mut segments = Vec::new();
    let mut sources = Vec::new();
    for (s, side) in resampled.iter().enumerate() {
        let run: Vec<usize> = match s {
            0 => (0..=n).collect(),
            1 => (0..=mm).map(|j| n + j * width).collect(),
            2 => (0..=n).rev().map(|i| i + mm * width).collect(),
            _ => (0..=mm).rev().map(|j| j * width).collect(),
        };
        // Each point carries the source of the edge after it in ring order; the top and left were
        // reversed into (i, j) order above, so they are read backwards here.
        let srcs: Vec<u32> =
            if s < 2 { side.iter().map(|q| q.2).collect() } else { side.iter().rev().map(|q| q.2).collect() };
        for w in 0..run.len() - 1 {
            segments.extend_from_slice(&[ids[run[w]], ids[run[w + 1]]]);
            sources.push(srcs[w]);
        }
    }
    Ok(finish(&points, triangles, segments, sources, input_count))
}

/// Indices of the four corners in the ring (counter-clockwise order).
fn choose_corners(ring: &[Corner], bbox: [f64; 4]) -> [usize; 4] {
    let m = ring.len();
    let targets = [[bbox[0], bbox[1]], [bbox[2], bbox[1]], [bbox[2], bbox[3]], [bbox[0], bbox[3]]];
    let nearest =
        |t: [f64; 2]| (0..m).min_by(|&a, &b| distance(ring[a].p, t).total_cmp(&distance(ring[b].p, t))).unwrap_or(0);
    let c = targets.map(nearest);
    let offset = |k: usize| (c[k] + m - c[0]) % m;
    if offset(1) > 0 && offset(1) < offset(2) && offset(2) < offset(3) {
        return c;
    }
    // Fallback: quarters of the perimeter from the lower-left corner, kept distinct and in order.
    let mut acc = vec![0.0];
    for k in 0..m {
        let (a, b) = (ring[(c[0] + k) % m].p, ring[(c[0] + k + 1) % m].p);
        acc.push(acc[k] + distance(a, b));
    }
    let total = acc[m];
    let mut out = [c[0], 0, 0, 0];
    let mut previous = 0usize;
    for (q, slot) in out.iter_mut().enumerate().skip(1) {
        let target = total * q as f64 / 4.0;
        let best = (0..m).min_by(|&a, &b| (acc[a] - target).abs().total_cmp(&(acc[b] - target).abs())).unwrap_or(q);
        let k = best.clamp(previous + 1, m - (4 - q));
        previous = k;
        *slot = (c[0] + k) % m;
    }
    out
}

/// `count` pieces along a side (corner to corner), distributed over its input edges in proportion to
/// their lengths (largest remainder), at least one each. Each point: position, id (`u32::MAX` for a
/// new point), source of the edge that follows it along the side.
fn resample_side(side: &[Corner], count: usize) -> Vec<([f64; 2], u32, u32)> {
    let edges = side.len() - 1;
    let lengths: Vec<f64> = side.windows(2).map(|w| distance(w[0].p, w[1].p)).collect();
    let total: f64 = lengths.iter().sum();
    let spare = count - edges;
    let ideal: Vec<f64> = lengths.iter().map(|l| if total > 0.0 { spare as f64 * l / total } else { 0.0 }).collect();
    let mut pieces: Vec<usize> = ideal.iter().map(|x| 1 + x.floor() as usize).collect();
    let mut order: Vec<usize> = (0..edges).collect();
    order.sort_by(|&a, &b| (ideal[b] - ideal[b].floor()).total_cmp(&(ideal[a] - ideal[a].floor())));
    let mut left = count.saturating_sub(pieces.iter().sum());
    for &k in order.iter().cycle().take(edges * (left + 1)) {
        if left == 0 {
            break;
        }
        pieces[k] += 1;
        left -= 1;
    }
    let mut out = Vec::with_capacity(count + 1);
    for (k, w) in side.windows(2).enumerate() {
        out.push((w[0].p, w[0].id, w[0].source));
        for j in 1..pieces[k] {
            out.push((super::lerp(w[0].p, w[1].p, j as f64 / pieces[k] as f64), u32::MAX, w[0].source));
        }
    }
    let last = side[edges];
    out.push((last.p, last.id, last.source));
    out
}

/// Each quad split along the diagonal that gives the larger smallest angle; `None` if some quad
/// has no split into two counter-clockwise triangles (exact). Triangles as node indices.
fn split_quads(pos: &[[f64; 2]], n: usize, m: usize) -> Option<Vec<u32>> {
    let width = n + 1;
    let mut out = Vec::with_capacity(6 * n * m);
    for j in 0..m {
        for i in 0..n {
            let (a, b, c, d) = (i + j * width, i + 1 + j * width, i + 1 + (j + 1) * width, i + (j + 1) * width);
            let options = [[[a, b, c], [a, c, d]], [[a, b, d], [b, c, d]]];
            let quality = |o: &[[usize; 3]; 2]| {
                if o.iter().all(|t| orient2d(pos[t[0]], pos[t[1]], pos[t[2]]) > 0.0) {
                    Some(o.iter().map(|t| min_angle(pos[t[0]], pos[t[1]], pos[t[2]])).fold(f64::INFINITY, f64::min))
                } else {
                    None
                }
            };
            let best = match (quality(&options[0]), quality(&options[1])) {
                (Some(x), Some(y)) => Some(if y > x { 1 } else { 0 }),
                (Some(_), None) => Some(0),
                (None, Some(_)) => Some(1),
                (None, None) => None,
            }?;
            for t in options[best] {
                out.extend(t.iter().map(|&v| v as u32));
            }
        }
    }
    Some(out)
}
