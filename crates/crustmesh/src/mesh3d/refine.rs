//! Quality refinement in 3D: the interior stage of Delaunay refinement.
//!
//! After boundary recovery ([`super::conforming`]), every inside tetrahedron whose radius-edge
//! ratio exceeds the bound, or whose volume exceeds the size bound, is *split*: its circumcentre
//! `c` is inserted, unless `c` encroaches a subsegment (then those are split) or a subface (then
//! those are split, by their circumcentres, which may in turn yield to subsegments), Shewchuk's
//! rule. Encroachment by `c` is found from the cavity of `c` (the tetrahedra whose circumspheres
//! contain it, [`crate::delaunay3d::Delaunay3d::conflicts`]): when no subsegment or subface is
//! encroached by a vertex, the diametral sphere of every subsegment and the equatorial sphere of
//! every subface are covered by the circumspheres of the tetrahedra around it, so a point that
//! encroaches one lies in the cavity of one of those tetrahedra. A circumcentre that falls in a
//! tetrahedron outside the domain (possible near protected edges, where encroachment is not
//! enforced) is not inserted and its tetrahedron is counted as left.
//!
//! Each pass classifies the inside (flood fill), treats the bad tetrahedra worst first, then the
//! boundary is recovered again (a split on the boundary can encroach other subfaces).

use std::collections::{HashMap, HashSet};

use super::conforming::{Feature, State};
use super::quality::{corners, radius_edge, volume};
use crate::delaunay3d::{circumcenter, Location, FACES};
use crate::error::Result;

/// What the interior stage did (part of [`super::Mesh3dReport`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RefineReport {
    /// Whether every inside tetrahedron meets the bounds at the end.
    pub complete: bool,
    /// Passes made.
    pub passes: usize,
    /// Circumcentres inserted inside the domain.
    pub interior_points: usize,
    /// Circumcentres rejected because they encroached the boundary (which was split instead).
    pub yielded: usize,
    /// At the end: inside tetrahedra over the bounds.
    pub bad_left: usize,
}

fn sorted4(mut t: [u32; 4]) -> [u32; 4] {
    t.sort_unstable();
    t
}

fn sorted3(mut t: [u32; 3]) -> [u32; 3] {
    t.sort_unstable();
    t
}

impl State {
    /// One quality pass over the inside tetrahedra; returns how many were bad at its start.
    pub(super) fn quality_pass(
        &mut self,
        radius_edge_bound: f64,
        max_volume: f64,
        report: &mut RefineReport,
    ) -> Result<usize> {
        let cls = self.classify()?;
        let mesh = &cls.mesh;
        let mut outside: HashSet<[u32; 4]> = HashSet::new();
        let mut bad: Vec<(f64, [u32; 4])> = Vec::new();
        for t in 0..mesh.len() {
            let v = [0, 1, 2, 3].map(|k| mesh.tetrahedra[4 * t + k]);
            if cls.inside[t] != Some(true) {
                outside.insert(sorted4(v));
                continue;
            }
            let c = corners(&mesh.vertices, &mesh.tetrahedra, t);
            let re = radius_edge(c);
            let vol = volume(c);
            let over = (re / radius_edge_bound).max(vol / max_volume);
            if over > 1.0 {
                bad.push((over, v));
            }
        }
        let count = bad.len();
        if count == 0 || cls.inconsistent > 0 {
            return Ok(count);
        }
        bad.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut sub_of = cls.sub_of;
        let mut face_keys: Vec<Vec<[u32; 3]>> = vec![Vec::new(); self.triangles.len()];
        for (k, &f) in &sub_of {
            face_keys[f as usize].push(*k);
        }
        let mut seg_of: HashMap<[u32; 2], u32> = HashMap::new();
        let mut edge_keys: Vec<Vec<[u32; 2]>> = vec![Vec::new(); self.edges.len()];
        for (e, pts) in self.edge_points.iter().enumerate() {
            for w in pts.windows(2) {
                let k = [w[0].1.min(w[1].1), w[0].1.max(w[1].1)];
                seg_of.insert(k, e as u32);
                edge_keys[e].push(k);
            }
        }
        for (_, t) in bad {
            if self.stuck {
                break;
            }
            if !self.dt.has_tetrahedron(t) {
                continue;
            }
            let p = t.map(|i| self.p(i));
            let c = circumcenter(p[0], p[1], p[2], p[3]);
            if !c.iter().all(|x| x.is_finite()) {
                continue;
            }
            match self.dt.locate(c) {
                Location::Tetrahedron(v) if !outside.contains(&sorted4(v)) => {}
                _ => continue,
            }
            let cavity = self.dt.conflicts(c);
            if cavity.is_empty() {
                continue;
            }
            let mut segs: Vec<(usize, u32, u32)> = Vec::new();
            let mut faces: Vec<(usize, [u32; 3])> = Vec::new();
            let mut seen_e: HashSet<[u32; 2]> = HashSet::new();
            let mut seen_f: HashSet<[u32; 3]> = HashSet::new();
            for tet in &cavity {
                for face in FACES {
                    let k = sorted3(face.map(|j| tet[j]));
                    if seen_f.insert(k) {
                        if let Some(&f) = sub_of.get(&k) {
                            if self.encroaches_subface(k, c) {
                                faces.push((f as usize, k));
                            }
                        }
                    }
                }
                for [i, j] in super::quality::EDGES {
                    let k = [tet[i].min(tet[j]), tet[i].max(tet[j])];
                    if seen_e.insert(k) {
                        if let Some(&e) = seg_of.get(&k) {
                            if self.encroaches_subsegment(k[0], k[1], c) {
                                segs.push((e as usize, k[0], k[1]));
                            }
                        }
                    }
                }
            }
            let first_new = self.features.len();
            if !segs.is_empty() {
                report.yielded += 1;
                for (e, a, b) in segs {
                    // The pair as ordered along the edge.
                    let pts = &self.edge_points[e];
                    let i = pts.iter().position(|x| x.1 == a || x.1 == b);
                    if let Some(i) = i {
                        let (x, y) = (pts[i].1, pts.get(i + 1).map_or(u32::MAX, |q| q.1));
                        if !self.split_if_present(e, x, y)? {
                            break;
                        }
                    }
                }
            } else if !faces.is_empty() {
                report.yielded += 1;
                // Two subfaces of one cocircular group share their circumcentre: split each once.
                let mut added: Vec<[f64; 3]> = Vec::new();
                for (f, s) in faces {
                    if !face_keys[f].contains(&s) || added.iter().any(|&q| self.encroaches_subface(s, q)) {
                        continue;
                    }
                    if let Some(q) = self.split_subface(f, s)? {
                        added.push(q);
                    }
                    if self.stuck {
                        break;
                    }
                }
            } else {
                if self.add(c, Feature::Volume)?.is_some() {
                    report.interior_points += 1;
                }
                continue;
            }
            // Bring the subsegment and subface maps up to date with the boundary points added.
            let mut touched_edges: Vec<usize> = Vec::new();
            let mut touched_faces: Vec<usize> = Vec::new();
            for id in first_new..self.features.len() {
                match self.features[id] {
                    Feature::Edge(e) => {
                        touched_edges.push(e as usize);
                        touched_faces.extend(self.edge_faces[e as usize].iter().map(|&f| f as usize));
                    }
                    Feature::Face(f) => touched_faces.push(f as usize),
                    _ => {}
                }
            }
            touched_edges.sort_unstable();
            touched_edges.dedup();
            touched_faces.sort_unstable();
            touched_faces.dedup();
            for e in touched_edges {
                for k in edge_keys[e].drain(..) {
                    seg_of.remove(&k);
                }
                for w in self.edge_points[e].windows(2) {
                    let k = [w[0].1.min(w[1].1), w[0].1.max(w[1].1)];
                    seg_of.insert(k, e as u32);
                    edge_keys[e].push(k);
                }
            }
            for f in touched_faces {
                for k in face_keys[f].drain(..) {
                    sub_of.remove(&k);
                }
                for s in self.subfaces(f)? {
                    let k = sorted3(s);
                    sub_of.insert(k, f as u32);
                    face_keys[f].push(k);
                }
            }
        }
        report.passes += 1;
        Ok(count)
    }
}
