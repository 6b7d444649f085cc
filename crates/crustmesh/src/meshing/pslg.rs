//! Planar straight-line graphs: the input of meshing (points and segments, with holes and regions),
//! as Triangle's `.poly` files describe them (`Pslg`, README.md).
//!
//! ```
//! use crustmesh::pslg::Pslg;
//! // A square with a square hole.
//! let square = Pslg::new(
//!     vec![0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0, 1.0, 1.0, 3.0, 1.0, 3.0, 3.0, 1.0, 3.0],
//!     vec![0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4],
//! )
//! .with_holes(vec![2.0, 2.0]);
//! let checked = square.validated()?;
//! assert_eq!(checked.segments.len(), 16);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Validation ([`Pslg::validated`])
//! - coordinates finite and in the exact predicates' range; segment ids name existing vertices;
//! - zero-length segments (both ends the same vertex, or at the same position) are errors naming them;
//! - duplicate vertices (same position) are merged into the first, and segments renumbered
//!   (documented: the result's vertex list keeps every input vertex, the copies simply unused);
//! - repeated segments are kept once (the first), the others keep their input order;
//! - two segments that cross, or a vertex lying inside a segment it is not an end of, are errors naming
//!   both (crustmesh does not silently split input segments);
//! - holes and regions are checked against the domain by the meshing functions (a hole seed outside
//!   the domain is an error there).

use crate::error::{Error, Result};
use crate::kernel::predicates::{check_coords, orient2d};

/// A planar straight-line graph.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Pslg {
    /// x, y per vertex.
    pub vertices: Vec<f64>,
    /// Pairs of vertex ids.
    pub segments: Vec<u32>,
    /// x, y per hole seed: the region containing it (bounded by segments) is left out.
    pub holes: Vec<f64>,
    /// x, y, attribute, max area per region seed (max area <= 0: none).
    pub regions: Vec<f64>,
}

impl Pslg {
    /// Vertices and segments, no holes, no regions.
    pub fn new(vertices: Vec<f64>, segments: Vec<u32>) -> Pslg {
        Pslg { vertices, segments, holes: Vec::new(), regions: Vec::new() }
    }

    /// With hole seeds (x, y each).
    pub fn with_holes(mut self, holes: Vec<f64>) -> Pslg {
        self.holes = holes;
        self
    }

    /// With region seeds (x, y, attribute, max area each).
    pub fn with_regions(mut self, regions: Vec<f64>) -> Pslg {
        self.regions = regions;
        self
    }

    /// A polygon with holes in earcut's style: `coords` holds the outer ring then each hole's ring
    /// (x, y per vertex), `hole_starts` the vertex index where each hole ring starts. Holes are found
    /// by parity (inside an odd number of rings), so no seed points are needed.
    pub fn polygon(coords: &[f64], hole_starts: &[u32]) -> Result<Pslg> {
        check_coords("coords", coords, 2)?;
        let n = (coords.len() / 2) as u32;
        if n == 0 && hole_starts.is_empty() {
            return Ok(Pslg::new(Vec::new(), Vec::new()));
        }
        let mut starts = vec![0u32];
        for (k, &h) in hole_starts.iter().enumerate() {
            if h <= *starts.last().unwrap_or(&0) || h >= n {
                return Err(Error::InvalidArgument {
                    argument: "holeIndices",
                    message: format!("holeIndices[{k}] = {h}: expected increasing vertex indices below {n}"),
                });
            }
            starts.push(h);
        }
        starts.push(n);
        let mut segments = Vec::new();
        for (k, w) in starts.windows(2).enumerate() {
            let (a, b) = (w[0], w[1]);
            if b - a < 3 {
                return Err(Error::InvalidArgument {
                    argument: "coords",
                    message: format!("ring {k} has {} vertices: a ring needs at least 3", b - a),
                });
            }
            for i in a..b {
                segments.extend_from_slice(&[i, if i + 1 < b { i + 1 } else { a }]);
            }
        }
        Ok(Pslg::new(coords.to_vec(), segments))
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.vertices.len() / 2
    }

    /// Checks and normalizes the graph (see the [module docs](self)): returns a PSLG whose segments
    /// name distinct, existing, non-duplicate vertices and do not cross.
    pub fn validated(&self) -> Result<Pslg> {
        Ok(self.validated_with_sources()?.0)
    }

    /// [`Pslg::validated`], and for each segment of the result the index of the input segment it
    /// came from.
    pub fn validated_with_sources(&self) -> Result<(Pslg, Vec<u32>)> {
        check_coords("vertices", &self.vertices, 2)?;
        check_coords("holes", &self.holes, 2)?;
        if self.segments.len() % 2 != 0 {
            return Err(Error::OddLength { argument: "segments", len: self.segments.len(), dim: 2 });
        }
        if self.regions.len() % 4 != 0 {
            return Err(Error::OddLength { argument: "regions", len: self.regions.len(), dim: 4 });
        }
        for (k, v) in self.regions.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::NonFinite { argument: "regions", index: k, value: *v });
            }
        }
        let n = self.vertex_count();
        if let Some(k) = self.segments.iter().position(|&v| v as usize >= n) {
            return Err(Error::InvalidArgument {
                argument: "segments",
                message: format!("segment {} names vertex {}, but there are {n} vertices", k / 2, self.segments[k]),
            });
        }
        // Merge duplicate vertices into the first copy.
        // (+ 0.0 turns -0 into 0, so the two zeros sort and compare as one.)
        let p = |i: usize| [self.vertices[2 * i] + 0.0, self.vertices[2 * i + 1] + 0.0];
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| p(a)[0].total_cmp(&p(b)[0]).then(p(a)[1].total_cmp(&p(b)[1])).then(a.cmp(&b)));
        let mut rep: Vec<u32> = (0..n as u32).collect();
        for w in 1..n {
            if p(order[w]) == p(order[w - 1]) {
                rep[order[w]] = rep[order[w - 1]];
            }
        }
        let mut segments: Vec<[u32; 2]> = Vec::with_capacity(self.segments.len() / 2);
        let mut sources: Vec<u32> = Vec::with_capacity(self.segments.len() / 2);
        let mut seen = std::collections::HashSet::with_capacity(self.segments.len() / 2);
        for (k, s) in self.segments.chunks_exact(2).enumerate() {
            let (a, b) = (rep[s[0] as usize], rep[s[1] as usize]);
            if a == b {
                return Err(Error::InvalidArgument {
                    argument: "segments",
                    message: format!("segment {k} ({} - {}) has length zero", s[0], s[1]),
                });
            }
            if seen.insert((a.min(b), a.max(b))) {
                segments.push([a, b]);
                sources.push(k as u32);
            }
        }
        check_crossings(&self.vertices, &segments, &sources)?;
        let pslg = Pslg {
            vertices: self.vertices.clone(),
            segments: segments.iter().flat_map(|s| [s[0], s[1]]).collect(),
            holes: self.holes.clone(),
            regions: self.regions.clone(),
        };
        Ok((pslg, sources))
    }
}

/// Rejects crossing segments, and vertices lying inside a segment, naming them. A sweep over x with
/// exact orientation tests.
fn check_crossings(vertices: &[f64], segments: &[[u32; 2]], sources: &[u32]) -> Result<()> {
    let p = |i: u32| [vertices[2 * i as usize], vertices[2 * i as usize + 1]];
    let left = |s: &[u32; 2]| p(s[0])[0].min(p(s[1])[0]);
    let right = |s: &[u32; 2]| p(s[0])[0].max(p(s[1])[0]);
    let mut order: Vec<usize> = (0..segments.len()).collect();
    order.sort_by(|&a, &b| left(&segments[a]).total_cmp(&left(&segments[b])));
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        let s = segments[i];
        let x = left(&s);
        active.retain(|&j| right(&segments[j]) >= x);
        for &j in &active {
            let t = segments[j];
            if let Some(message) = conflict(p(s[0]), p(s[1]), p(t[0]), p(t[1]), s, t) {
                let (a, b) = (sources[i].min(sources[j]), sources[i].max(sources[j]));
                return Err(Error::InvalidArgument {
                    argument: "segments",
                    message: format!("segments {a} and {b} {message}"),
                });
            }
        }
        active.push(i);
    }
    Ok(())
}

/// How segments ab and cd (with vertex ids s and t) conflict, if they do: crossing, overlapping, or
/// a vertex of one inside the other. Sharing an endpoint is fine.
fn conflict(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2], s: [u32; 2], t: [u32; 2]) -> Option<&'static str> {
    let shared = s.iter().any(|v| t.contains(v));
    let (o1, o2, o3, o4) = (orient2d(a, b, c), orient2d(a, b, d), orient2d(c, d, a), orient2d(c, d, b));
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return Some("cross");
    }
    let within = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        // r strictly between p and q on their line (r is not an endpoint).
        r != p
            && r != q
            && r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    if (o1 == 0.0 && within(a, b, c))
        || (o2 == 0.0 && within(a, b, d))
        || (o3 == 0.0 && within(c, d, a))
        || (o4 == 0.0 && within(c, d, b))
    {
        return Some(if shared { "overlap" } else { "touch: a vertex of one lies inside the other" });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_the_problem() {
        let square = vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
        let e = Pslg::new(square.clone(), vec![0, 1, 1, 7]).validated().unwrap_err();
        assert!(e.to_string().contains("segment 1 names vertex 7"), "{e}");
        let e = Pslg::new(square.clone(), vec![0, 2, 1, 3]).validated().unwrap_err();
        assert!(e.to_string().contains("segments 0 and 1 cross"), "{e}");
        let e = Pslg::new(square.clone(), vec![0, 0]).validated().unwrap_err();
        assert!(e.to_string().contains("length zero"), "{e}");
        let e = Pslg::new(vec![0.0, 0.0, 2.0, 0.0, 1.0, 0.0], vec![0, 1, 2, 2]).validated();
        assert!(e.is_err());
        let e = Pslg::new(vec![0.0, 0.0, 2.0, 0.0, 1.0, 0.0, 1.0, 1.0], vec![0, 1, 2, 3]).validated().unwrap_err();
        assert!(e.to_string().contains("touch"), "{e}");
        // Duplicates merge; repeated segments are kept once.
        let dup =
            Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0], vec![0, 1, 2, 1, 1, 3, 3, 2]).validated().unwrap();
        assert_eq!(dup.segments, vec![0, 1, 1, 3, 3, 0]);
        // -0 and 0 are one coordinate.
        let zeros = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, -0.0, 5.0, 1.0, 1.0, 0.0, 5.0], vec![0, 1, 1, 3, 3, 2, 4, 0])
            .validated()
            .unwrap();
        assert_eq!(zeros.segments, vec![0, 1, 1, 3, 3, 2, 2, 0]);
    }

    #[test]
    fn polygons_with_holes() {
        let coords = [0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0, 1.0, 1.0, 1.0, 2.0, 2.0, 1.0];
        let p = Pslg::polygon(&coords, &[4]).unwrap();
        assert_eq!(p.segments.len(), 14);
        assert!(Pslg::polygon(&coords, &[5]).is_err(), "a ring of two vertices");
        assert!(Pslg::polygon(&coords, &[0]).is_err());
    }
}
