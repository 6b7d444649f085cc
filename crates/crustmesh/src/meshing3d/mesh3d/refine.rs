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
use crate::delaunay3d::{Location, FACES};
use crate::error::Result;
use crate::kernel::geometry::circumcenter_3d as circumcenter;
use crate::kernel::geometry::norm3 as norm;

/// What the interior stage did (part of [`super::Mesh3dReport`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct RefineReport {
    /// Whether every inside tetrahedron meets the bounds at the end.
    pub complete: bool,
    /// Passes made.
    pub passes: usize,
    /// Circumcentres inserted inside the domain.
    pub interior_points: usize,
    /// Circumcentres rejected because they encroached the boundary (which was split instead).
    pub yielded: usize,
    /// At the end: inside tetrahedra over the bounds, away from protected edges.
    pub bad_left: usize,
    /// At the end: inside tetrahedra over the bounds left near protected edges (a vertex on one,
    /// or their circumcentre encroaching the boundary there; see
    /// [`super::ConformOptions::protect_below_degrees`]; not in the npm package's report).
    #[cfg_attr(feature = "serde", serde(skip_serializing))]
    pub protected_left: usize,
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
    /// One quality pass over the inside tetrahedra; returns how many were bad at its start (those
    /// left near protected edges at the scan are not counted, see
    /// [`RefineReport::protected_left`]) and how many of them it left for protection.
    pub(super) fn quality_pass(
        &mut self,
        radius_edge_bound: f64,
        max_volume: f64,
        boundary_sliver_angle: f64,
        report: &mut RefineReport,
    ) -> Result<(usize, usize)> {
        let cls = self.classify()?;
        let mesh = &cls.mesh;
        report.protected_left = 0;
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
            // Four vertices on one facet: a flat tetrahedron (cocircular boundary points), whose
            // radius-edge ratio can look fine; always split.
            let flat = if self.on_one_facet(v) { f64::INFINITY } else { 0.0 };
            // A sliver of four boundary vertices: sliver removal cannot move them.
            let sliver =
                if boundary_sliver_angle > 0.0 && v.iter().all(|&i| self.features[i as usize] != Feature::Volume) {
                    let a = super::quality::dihedral_angles(c).into_iter().fold(f64::INFINITY, f64::min);
                    if a < boundary_sliver_angle {
                        1.0 + (boundary_sliver_angle - a) / boundary_sliver_angle
                    } else {
                        0.0
                    }
                } else {
                    0.0
                };
            let over = (re / radius_edge_bound).max(vol / max_volume).max(flat).max(sliver);
            if over > 1.0 {
                // Only its shape is bad and it touches a protected edge: the acute angle there
                // bounds the shape that can be reached, and splitting would cascade along it.
                let shape_only = vol <= max_volume && flat == 0.0 && sliver == 0.0;
                if shape_only && v.iter().any(|&i| self.near_protected(i)) {
                    report.protected_left += 1;
                    continue;
                }
                bad.push((over, v));
            }
        }
        let count = bad.len();
        let at_scan = report.protected_left;
        report.passes += 1;
        if count == 0 || cls.inconsistent > 0 {
            return Ok((count, 0));
        }
        bad.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut sub_of = cls.sub_of;
        let mut face_keys: Vec<Vec<[u32; 3]>> = vec![Vec::new(); self.facets.len()];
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
            let inside = matches!(self.dt.locate_near(c, t[0]),
                Location::Tetrahedron(v) if !outside.contains(&sorted4(v)));
            if !inside || self.on_one_facet(t) {
                // A circumcentre outside the domain encroaches the boundary (Shewchuk's lemma),
                // though maybe only within the margin: a flat tetrahedron of four cocircular
                // boundary points, or one near a protected edge. Split its largest subface.
                let mut best: Option<(f64, usize, [u32; 3])> = None;
                for face in FACES {
                    let k = sorted3(face.map(|j| t[j]));
                    if let Some(&f) = sub_of.get(&k) {
                        let [a, b, c3] = k.map(|i| self.p(i));
                        let area = crate::kernel::geometry::cross3(
                            crate::kernel::geometry::sub3(b, a),
                            crate::kernel::geometry::sub3(c3, a),
                        );
                        let area = crate::kernel::geometry::dot3(area, area);
                        if best.map_or(true, |x| area > x.0) {
                            best = Some((area, f as usize, k));
                        }
                    }
                }
                let Some((_, f, k)) = best else {
                    continue;
                };
                let shortest = super::quality::EDGES
                    .iter()
                    .map(|&[i, j]| norm(crate::kernel::geometry::sub3(p[i], p[j])))
                    .fold(f64::INFINITY, f64::min);
                if self.subface_protected(f, k) && self.circumradius(k) < shortest {
                    report.protected_left += 1;
                    continue;
                }
                if !face_keys[f].contains(&k) {
                    continue;
                }
                report.yielded += 1;
                let first_new = self.features.len();
                self.split_subface(f, k)?;
                self.sync_maps(first_new, &mut seg_of, &mut edge_keys, &mut sub_of, &mut face_keys)?;
                continue;
            }
            let cavity = self.dt.conflicts_near(c, t[0]);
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
            // Near a protected edge, the boundary is split only for tetrahedra no smaller than the
            // piece split (Shewchuk's rule for small angles, as in 2D): a split that would create
            // edges shorter than the bad tetrahedron's shortest one is the start of a cascade.
            let shortest = super::quality::EDGES
                .iter()
                .map(|&[i, j]| norm(crate::kernel::geometry::sub3(p[i], p[j])))
                .fold(f64::INFINITY, f64::min);
            let protected = faces.iter().any(|&(f, k)| self.subface_protected(f, k) && self.circumradius(k) < shortest)
                || segs.iter().any(|&(e, a, b)| {
                    self.sharp_edge[e] && 0.5 * norm(crate::kernel::geometry::sub3(self.p(a), self.p(b))) < shortest
                });
            if protected {
                report.protected_left += 1;
                continue;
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
            self.sync_maps(first_new, &mut seg_of, &mut edge_keys, &mut sub_of, &mut face_keys)?;
        }
        Ok((count, report.protected_left - at_scan))
    }

    /// Whether the four vertices of `t` lie on one facet (so `t` is flat, up to rounding).
    pub(super) fn on_one_facet(&self, t: [u32; 4]) -> bool {
        let facets_of = |v: u32| -> &[u32] {
            match self.features[v as usize] {
                Feature::Corner(c) => &self.corner_faces[c as usize],
                Feature::Edge(e) => &self.edge_faces[e as usize],
                Feature::Face(f) => std::slice::from_ref(&self.face_ids[f as usize]),
                Feature::Volume => &[],
            }
        };
        facets_of(t[0]).iter().any(|f| t[1..].iter().all(|&v| facets_of(v).contains(f)))
    }

    /// The circumradius of the boundary triangle `k` (infinite when degenerate).
    fn circumradius(&self, k: [u32; 3]) -> f64 {
        match super::conforming::circumcenter3(self.p(k[0]), self.p(k[1]), self.p(k[2])) {
            Some(cc) => norm(crate::kernel::geometry::sub3(self.p(k[0]), cc)),
            None => f64::INFINITY,
        }
    }

    /// Whether the equatorial sphere of subface `k` of triangle `f` reaches a protected edge of
    /// `f` or of a triangle sharing a corner with it: splitting it would put points close to an
    /// acute edge, where refinement cascades.
    fn subface_protected(&self, f: usize, k: [u32; 3]) -> bool {
        let Some(cc) = super::conforming::circumcenter3(self.p(k[0]), self.p(k[1]), self.p(k[2])) else {
            return false;
        };
        let r2 = crate::kernel::geometry::dot3(
            crate::kernel::geometry::sub3(self.p(k[0]), cc),
            crate::kernel::geometry::sub3(self.p(k[0]), cc),
        );
        let near = |e: u32| {
            let [a, b] = self.edges[e as usize];
            let (pa, pb) = (self.corners[a as usize], self.corners[b as usize]);
            let d = crate::kernel::geometry::sub3(pb, pa);
            let l2 = crate::kernel::geometry::dot3(d, d);
            let t = if l2 > 0.0 {
                (crate::kernel::geometry::dot3(crate::kernel::geometry::sub3(cc, pa), d) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let q = [0, 1, 2].map(|i| pa[i] + t * d[i]);
            let w = crate::kernel::geometry::sub3(cc, q);
            crate::kernel::geometry::dot3(w, w) < r2
        };
        let sharp = |e: &u32| self.sharp_edge[*e as usize] && near(*e);
        self.face_edges[f].iter().any(sharp)
            || self.facet_corners[f]
                .iter()
                .filter(|&&c| self.sharp_corner[c as usize])
                .any(|&c| self.corner_faces[c as usize].iter().any(|&g| self.face_edges[g as usize].iter().any(sharp)))
    }

    /// Brings the subsegment and subface maps up to date with the boundary points added since
    /// vertex id `first_new`.
    fn sync_maps(
        &self,
        first_new: usize,
        seg_of: &mut HashMap<[u32; 2], u32>,
        edge_keys: &mut [Vec<[u32; 2]>],
        sub_of: &mut HashMap<[u32; 3], u32>,
        face_keys: &mut [Vec<[u32; 3]>],
    ) -> Result<()> {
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
        Ok(())
    }
}
