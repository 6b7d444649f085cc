//! Ruppert's Delaunay refinement of a PSLG into triangles with no angle below a bound, with
//! concentric shells at small input angles, Ungor's off-centres, size control and a budget.
//!
//! ```
//! use crustmesh::pslg::Pslg;
//! use crustmesh::ruppert::{refine, RefineOptions};
//! let square = Pslg::new(vec![0.0, 0.0, 3.0, 0.0, 3.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
//! let mesh = refine(&square, &RefineOptions { min_angle: 30.0, ..Default::default() })?;
//! assert!(mesh.stats.complete && mesh.stats.min_angle >= 30.0);
//! assert!((mesh.area() - 3.0).abs() < 1e-12);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # The algorithm
//! The constrained Delaunay triangulation of the PSLG (spade's) is carved: triangles reachable from
//! the outside or from a hole seed without crossing a segment are left out; region seeds label the
//! triangles they reach. Then, one operation at a time ([`Refiner::step`]):
//! 1. a segment **encroached** (a vertex strictly inside its diametral lens, Triangle's default, or
//!    its diametral circle, decided exactly; [`Encroachment`]) is
//!    split: at its midpoint, or, next to an input vertex where segments meet at 90 degrees or
//!    less ([`SHELL_ANGLE`]), at the power-of-two distance from that vertex nearest to the middle
//!    (Ruppert's and Shewchuk's **concentric shells**), so that splits around a small angle meet
//!    on circles and do not cascade;
//! 2. else the next **bad triangle** (skinny or too large; shortest edge first as in Triangle, or
//!    worst angle first, [`Order`]) gets a Steiner point: Ungor's **off-centre** (by default) or the
//!    circumcentre ([`crate::meshing::off_center`]). A candidate that would encroach a segment, or that lies
//!    beyond one, is **rejected** and the segment is split instead.
//!
//! A skinny triangle is left as it is and reported only by Triangle's rule (its `testtriangle`;
//! Miller, Pav and Walkington): both ends of its shortest edge are split points on two different
//! input segments that share an endpoint, at squared distances from it within 0.1% of each other
//! (on one shell). Refining it would only start a cascade of splits around that corner;
//! [`MeshStats::unfixed_corners`] names the endpoint and the segments. Every other skinny triangle
//! is refined.
//!
//! # Guarantees and aims
//! - Terminates on every input (the Steiner budget `max_steiner` bounds the work; `complete` says
//!   whether it ran out).
//! - Every triangle meets the angle bound except the reported ones. The proof in the course gives
//!   termination for alpha up to 20.7 degrees with input angles of at least 90; like Triangle, the
//!   implementation aims at termination up to 28.6 degrees for inputs without angles under 60, and
//!   meets 30 to 33.8 degrees on the test suites (tested, not guaranteed).
//! - The mesh is constrained Delaunay, every input segment is a chain of mesh edges, the triangles
//!   cover the domain exactly.
//!
//! # Limitations
//! Split points are computed in floating point, on the input segment's line from its two ends, so
//! a split vertex lies on its segment only up to one rounding (a few ulps of its coordinates:
//! [`crate::delaunay::check::SEGMENT_ROUNDING_ULPS`]). A split whose rounded point would land on a vertex
//! or on another segment, or pass a vertex that lies within rounding distance of the subsegment
//! (found in degenerate inputs, segments an ulp apart or a few ulps long), is taken back: that
//! subsegment stays unsplit, a Steiner point that encroaches only such subsegments is not
//! inserted, and the triangles left are reported in `stats.unfixed`. Crossing input segments are
//! rejected, not split ([`crate::meshing::pslg::Pslg::validated`]).

use crate::delaunay::cdt::{self, Cdt, OUTSIDE};
use crate::error::{Error, Result};
use crate::kernel::predicates::{dot_sign, incircle, orient2d};
use crate::meshing::mesh::{sin2_min_angle, Corner, Mesh2D, MeshStats, Unfixed};
use crate::meshing::off_center::steiner_point;
use crate::meshing::pslg::Pslg;
use spade::handles::{FixedFaceHandle, FixedVertexHandle, InnerTag};
use spade::{Point2, PositionInTriangulation, Triangulation as _};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap, HashSet, VecDeque};
use std::rc::Rc;

/// Input angles below this (degrees) are "small": refinement cannot meet an angle bound next to
/// them in general, and the skinny triangles the shells leave there are reported.
pub const SMALL_INPUT_ANGLE: f64 = 60.0;

/// Segments meeting at an input vertex at this angle or less (degrees) are split on concentric
/// shells around it (powers of two of the distance), at the vertex of the smaller angle when both
/// ends qualify; other subsegments are split at their midpoints. Right angles are included, as
/// Triangle's splitting does wherever one triangle spans the corner of two segments.
pub const SHELL_ANGLE: f64 = 90.0 + 1e-9;

/// Options of [`refine`] and [`Refiner`] (checked by [`RefineOptions::check`]).
#[derive(Clone)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct RefineOptions {
    /// The angle bound alpha, degrees (0: no angle refinement). Above 34 refinement may not end
    /// before the budget.
    pub min_angle: f64,
    /// Largest triangle area (0 or less: none).
    pub max_area: f64,
    /// Steiner points: Ungor's off-centres (true) or circumcentres.
    pub off_centers: bool,
    /// At most this many Steiner points (segment splits included).
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub max_steiner: usize,
    /// An optional size function: the largest area wanted at a point (set by the caller, not read
    /// from an options object).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub size: Option<Rc<dyn Fn([f64; 2]) -> f64>>,
    /// Which points encroach a segment: inside its diametral circle, or only inside its smaller
    /// diametral lens (Triangle's default).
    pub encroachment: Encroachment,
    /// The order in which bad triangles are split.
    pub order: Order,
}

/// The order of the bad-triangle queue (`"worstFirst"`, `"shortestEdge"` in options objects).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Order {
    /// Smallest angle first (skinny before too large, largest area ratio first among those).
    WorstFirst,
    /// Shortest edge first, skinny and too large alike (Triangle's order): small features are
    /// resolved before the large triangles around them, which grades the mesh with fewer points.
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "shortestEdge"))]
    ShortestEdgeFirst,
}

/// The region around a segment in which a vertex encroaches it (`"circle"`, `"lens"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Encroachment {
    /// The diametral circle: p encroaches ab when the angle apb exceeds 90 degrees (decided
    /// exactly). Every subsegment ends up Delaunay (the mesh is conforming).
    Circle,
    /// The diametral lens (Shewchuk; Triangle's default): p encroaches ab when the angle apb
    /// exceeds 180 - 2 alpha degrees (for alpha at most 45; the lens of 30 degrees when there is no
    /// angle bound). Fewer segment splits, the same angle guarantees; the mesh stays constrained
    /// Delaunay but a subsegment need not be a Delaunay edge.
    #[default]
    Lens,
}

impl Default for RefineOptions {
    fn default() -> Self {
        RefineOptions {
            min_angle: 20.0,
            max_area: 0.0,
            off_centers: true,
            max_steiner: 1_000_000,
            size: None,
            encroachment: Encroachment::Lens,
            order: Order::ShortestEdgeFirst,
        }
    }
}

impl RefineOptions {
    /// Checks the values: `minAngle` in [0, 60) degrees, `maxArea` finite.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if !(self.min_angle >= 0.0 && self.min_angle < 60.0) {
            return Err(Error::InvalidArgument {
                argument: "minAngle",
                message: format!("{} degrees: expected a number in [0, 60)", self.min_angle),
            });
        }
        if self.max_area.is_nan() || self.max_area.is_infinite() {
            return Err(crate::options::invalid("maxArea", self.max_area, "a finite number (0 or less: none)"));
        }
        Ok(())
    }
}

/// What one step of the refiner did.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// An encroached segment (mesh vertex ids) was split at `point`; `shell` when the split point was
    /// a concentric-shell point rather than the midpoint.
    SplitSegment {
        /// The subsegment's ends.
        segment: [u32; 2],
        /// Where it was split.
        point: [f64; 2],
        /// A concentric-shell split.
        shell: bool,
    },
    /// A bad triangle's circumcentre was inserted.
    InsertCircumcenter {
        /// The triangle's vertices.
        triangle: [u32; 3],
        /// The point inserted.
        point: [f64; 2],
    },
    /// A bad triangle's off-centre was inserted.
    InsertOffCenter {
        /// The triangle's vertices.
        triangle: [u32; 3],
        /// The point inserted.
        point: [f64; 2],
    },
    /// A bad triangle's candidate encroached segments (or lay beyond one): not inserted, the segments
    /// are queued for splitting.
    RejectCandidate {
        /// The triangle's vertices.
        triangle: [u32; 3],
        /// The rejected point.
        candidate: [f64; 2],
        /// The segments it encroaches.
        encroached: Vec<[u32; 2]>,
    },
    /// A bad triangle was left as it is, and why (it is reported in [`MeshStats::unfixed`]).
    SkipTriangle {
        /// The triangle's vertices.
        triangle: [u32; 3],
        /// Why it cannot be fixed.
        reason: Unfixed,
    },
    /// Nothing left to do (or the budget ran out: `complete` false).
    Done {
        /// Whether every bound is met (the skipped small-angle triangles aside).
        complete: bool,
    },
}

impl Event {
    /// The event with its triangle's vertices in `orientation` (the refiner's are
    /// counter-clockwise).
    pub fn in_orientation(self, orientation: crate::Orientation) -> Event {
        let o = |t| orientation.triangle(t);
        match self {
            Event::InsertCircumcenter { triangle, point } => Event::InsertCircumcenter { triangle: o(triangle), point },
            Event::InsertOffCenter { triangle, point } => Event::InsertOffCenter { triangle: o(triangle), point },
            Event::RejectCandidate { triangle, candidate, encroached } => {
                Event::RejectCandidate { triangle: o(triangle), candidate, encroached }
            }
            Event::SkipTriangle { triangle, reason } => Event::SkipTriangle { triangle: o(triangle), reason },
            e @ (Event::SplitSegment { .. } | Event::Done { .. }) => e,
        }
    }
}

/// Per vertex: where it came from.
#[derive(Debug, Clone, Copy)]
struct VertexInfo {
    /// An input vertex (its input id), or a Steiner point (u32::MAX).
    input: u32,
    /// For a point on a segment (a split point, or an input vertex at a segment end: the first
    /// segment found), the input segment; u32::MAX otherwise.
    segment: u32,
}

/// Where a walk towards a point ends.
enum Walk {
    /// In this face.
    Inside(FixedFaceHandle<InnerTag>),
    /// At this segment (the point is beyond it).
    Behind([u32; 2]),
    /// Outside the triangulation (cannot happen from a domain face).
    Lost,
}

/// A bad triangle in the queue: smallest (class, key) first, first in first out among equals.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bad {
    /// Worst first: 0 for skinny, 1 for too large; then sin^2 of the minimum angle (skinny) or
    /// minus the area ratio. Shortest edge first: class 0 and the bucket of the shortest edge
    /// (squared lengths within a factor 2^(1/2) share one).
    class: u8,
    key: f64,
    /// Arrival order.
    seq: u64,
    tri: [u32; 3],
    /// The face it was when queued: still these three vertices means still this triangle.
    face: FixedFaceHandle<InnerTag>,
    /// Below the angle bound (else only too large).
    skinny: bool,
}

impl Eq for Bad {}
impl Ord for Bad {
    fn cmp(&self, other: &Self) -> Ordering {
        // BinaryHeap is a max-heap: reverse, so the smallest (class, key) comes out first.
        (other.class, other.key)
            .partial_cmp(&(self.class, self.key))
            .unwrap_or(Ordering::Equal)
            .then_with(|| other.seq.cmp(&self.seq))
    }
}
impl PartialOrd for Bad {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Buckets of the shortest-edge order: `key` (an integer, 2 log2 of the squared length) offset.
const BUCKET_OFFSET: i64 = 2200;
const BUCKETS: usize = 4400;

/// The bad-triangle queue: a binary heap (worst first), or Triangle's array of first-in-first-out
/// buckets by shortest edge (constant time per operation).
#[derive(Debug)]
enum Queue {
    Heap(BinaryHeap<Bad>),
    Buckets {
        buckets: Vec<VecDeque<Bad>>,
        /// No bucket below this one holds anything.
        first: usize,
    },
}

impl Queue {
    fn new(order: Order) -> Queue {
        match order {
            Order::WorstFirst => Queue::Heap(BinaryHeap::new()),
            Order::ShortestEdgeFirst => Queue::Buckets { buckets: vec![VecDeque::new(); BUCKETS], first: BUCKETS },
        }
    }

    fn push(&mut self, bad: Bad) {
        match self {
            Queue::Heap(h) => h.push(bad),
            Queue::Buckets { buckets, first } => {
                let k = (bad.key as i64 + BUCKET_OFFSET).clamp(0, BUCKETS as i64 - 1) as usize;
                buckets[k].push_back(bad);
                *first = (*first).min(k);
            }
        }
    }

    fn clear(&mut self) {
        match self {
            Queue::Heap(h) => h.clear(),
            Queue::Buckets { buckets, first } => {
                buckets.iter_mut().for_each(VecDeque::clear);
                *first = BUCKETS;
            }
        }
    }

    fn pop(&mut self) -> Option<Bad> {
        match self {
            Queue::Heap(h) => h.pop(),
            Queue::Buckets { buckets, first } => {
                while *first < BUCKETS {
                    if let Some(bad) = buckets[*first].pop_front() {
                        return Some(bad);
                    }
                    *first += 1;
                }
                None
            }
        }
    }
}

/// floor(2 log2 x) for a positive x: twice the binary exponent, plus one when the mantissa exceeds
/// sqrt 2 (Triangle's bucket of a squared length).
fn half_octave(x: f64) -> f64 {
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64;
    if exponent == 0 || exponent == 0x7ff {
        return if x > 0.0 && x.is_finite() { (2.0 * x.log2()).floor() } else { -(BUCKET_OFFSET as f64) };
    }
    let mantissa = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    (2 * (exponent - 1023) + i64::from(mantissa > std::f64::consts::SQRT_2)) as f64
}

/// Delaunay refinement, one operation at a time. See the [module docs](self).
pub struct Refiner {
    cdt: Cdt,
    info: Vec<VertexInfo>,
    /// The input vertices (all of them, duplicates included) and their mesh vertex.
    input_vertices: Vec<f64>,
    input_to_mesh: Vec<u32>,
    /// The number of distinct input vertices: mesh vertices below it are input vertices.
    unique: usize,
    /// Input segments as input vertex pairs (validated: repeats removed).
    input_segments: Vec<[u32; 2]>,
    /// For each of them, its index in the caller's input.
    segment_sources: Vec<u32>,
    /// Input segment by its mesh vertex pair (smaller first).
    segment_of: HashMap<(u32, u32), u32>,
    /// For each mesh vertex: the smallest angle between two input segments meeting there, degrees
    /// (infinite where fewer than two meet).
    corner_angle: Vec<f64>,
    /// Region seeds: attribute and max area per region label - 2.
    regions: Vec<(f64, f64)>,
    /// The hole and region seeds (a PSLG without vertices or segments) and the carving rule, to
    /// label the faces again.
    seeds: Pslg,
    parity: bool,
    options: RefineOptions,
    /// sin^2 of the angle bound.
    sin2_alpha: f64,
    /// cos^2(2 theta) of the diametral lens (None: diametral circles).
    lens_cos2: Option<f64>,
    encroached: VecDeque<[u32; 2]>,
    /// Subsegments a rejected candidate encroached: split without re-checking.
    forced: VecDeque<[u32; 2]>,
    bad: Queue,
    /// Queue arrivals so far.
    seq: u64,
    /// Scratch lists of the cavity walk.
    scratch_seen: Vec<FixedFaceHandle<InnerTag>>,
    scratch_stack: Vec<FixedFaceHandle<InnerTag>>,
    /// Subsegments that cannot be split in floating point (too short, or their split point taken
    /// back).
    unsplittable: HashSet<(u32, u32)>,
    stats: MeshStats,
    done: bool,
    hint: FixedVertexHandle,
}

fn pt(p: Point2<f64>) -> [f64; 2] {
    [p.x, p.y]
}

impl Refiner {
    /// Builds the carved constrained Delaunay triangulation and the initial queues.
    ///
    /// # Errors
    /// Those of [`Pslg::validated`]; a hole or region seed outside the domain; a domain of zero
    /// area; an angle bound outside [0, 60) or a negative area bound.
    pub fn new(pslg: &Pslg, options: RefineOptions) -> Result<Refiner> {
        Refiner::with_carving(pslg, options, false)
    }

    /// `parity`: the domain is what lies inside an odd number of segment loops (earcut's rule for
    /// polygons with holes; hole seeds are then not needed).
    fn with_carving(pslg: &Pslg, options: RefineOptions, parity: bool) -> Result<Refiner> {
        let order = options.order;
        options.check()?;
        let (pslg, sources) = pslg.validated_with_sources()?;
        let n = pslg.vertex_count();
        // The distinct vertices that segments or the input use, in input order.
        let p = |i: usize| [pslg.vertices[2 * i], pslg.vertices[2 * i + 1]];
        let mut first_at: HashMap<(u64, u64), u32> = HashMap::with_capacity(n);
        let mut input_to_mesh = vec![0u32; n];
        let mut unique: Vec<Point2<f64>> = Vec::with_capacity(n);
        let mut info = Vec::with_capacity(n);
        for (i, slot) in input_to_mesh.iter_mut().enumerate() {
            let key = ((p(i)[0] + 0.0).to_bits(), (p(i)[1] + 0.0).to_bits());
            let id = *first_at.entry(key).or_insert_with(|| {
                unique.push(Point2::new(p(i)[0], p(i)[1]));
                info.push(VertexInfo { input: i as u32, segment: u32::MAX });
                (unique.len() - 1) as u32
            });
            *slot = id;
        }
        // Mesh vertex ids in the order of a Hilbert curve: inserted one by one along it, each walk
        // is short (spade's bulk load slows down badly on points along curves, which PSLGs are).
        let flat: Vec<f64> = unique.iter().flat_map(|p| [p.x, p.y]).collect();
        let hilbert = crate::kernel::order::brio_order(&flat);
        let mut new_id = vec![0u32; unique.len()];
        for (j, &o) in hilbert.iter().enumerate() {
            new_id[o as usize] = j as u32;
        }
        let mut info: Vec<VertexInfo> = hilbert.iter().map(|&o| info[o as usize]).collect();
        for slot in input_to_mesh.iter_mut() {
            *slot = new_id[*slot as usize];
        }
        let input_segments: Vec<[u32; 2]> = pslg.segments.chunks_exact(2).map(|s| [s[0], s[1]]).collect();
        let edges: Vec<[usize; 2]> = input_segments
            .iter()
            .map(|s| [input_to_mesh[s[0] as usize] as usize, input_to_mesh[s[1] as usize] as usize])
            .collect();
        for (k, e) in edges.iter().enumerate() {
            for &v in e {
                if info[v].segment == u32::MAX {
                    info[v].segment = k as u32;
                }
            }
        }
        let built =
            cdt::build(hilbert.iter().map(|&o| [unique[o as usize].x, unique[o as usize].y]), edges.iter().copied())?;
        let Some((cdt, constraints)) = built else {
            return Err(Error::InvalidArgument {
                argument: "vertices",
                message: "the triangulation lost a vertex (coordinates out of range?)".into(),
            });
        };
        if constraints.crossing > 0 {
            return Err(Error::InvalidArgument {
                argument: "segments",
                message: format!("{} segments conflict with others", constraints.crossing),
            });
        }
        // Small input angles: for each mesh vertex, the angles between consecutive incident segments.
        let mut corner_angle = vec![f64::INFINITY; info.len()];
        let mut incident: Vec<Vec<[f64; 2]>> = vec![Vec::new(); info.len()];
        for s in &input_segments {
            let (a, b) = (input_to_mesh[s[0] as usize] as usize, input_to_mesh[s[1] as usize] as usize);
            let (pa, pb) = (
                pslg.vertices[2 * s[0] as usize..2 * s[0] as usize + 2].to_vec(),
                pslg.vertices[2 * s[1] as usize..2 * s[1] as usize + 2].to_vec(),
            );
            incident[a].push([pb[0] - pa[0], pb[1] - pa[1]]);
            incident[b].push([pa[0] - pb[0], pa[1] - pb[1]]);
        }
        for (v, dirs) in incident.iter().enumerate() {
            if dirs.len() < 2 {
                continue;
            }
            let mut angles: Vec<f64> = dirs.iter().map(|d| d[1].atan2(d[0])).collect();
            angles.sort_by(f64::total_cmp);
            let mut gaps: Vec<f64> = angles.windows(2).map(|w| w[1] - w[0]).collect();
            gaps.push(std::f64::consts::TAU - (angles[angles.len() - 1] - angles[0]));
            corner_angle[v] = gaps.iter().fold(f64::INFINITY, |m, g| m.min(g.to_degrees()));
        }
        let mut regions = Vec::new();
        for r in pslg.regions.chunks_exact(4) {
            regions.push((r[2], r[3]));
        }
        let segment_of = input_segments
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let (a, b) = (input_to_mesh[s[0] as usize], input_to_mesh[s[1] as usize]);
                ((a.min(b), a.max(b)), k as u32)
            })
            .collect();
        let mut refiner = Refiner {
            cdt,
            info,
            input_vertices: pslg.vertices.clone(),
            unique: input_to_mesh.iter().copied().max().map_or(0, |m| m as usize + 1),
            input_to_mesh,
            input_segments,
            segment_sources: sources,
            segment_of,
            corner_angle,
            regions,
            seeds: Pslg::new(Vec::new(), Vec::new()),
            parity,
            sin2_alpha: options.min_angle.to_radians().sin().powi(2),
            lens_cos2: match options.encroachment {
                Encroachment::Circle => None,
                Encroachment::Lens => {
                    let theta = if options.min_angle > 0.0 { options.min_angle.min(45.0) } else { 30.0 };
                    Some((2.0 * theta.to_radians()).cos().powi(2))
                }
            },
            options,
            encroached: VecDeque::new(),
            forced: VecDeque::new(),
            bad: Queue::new(order),
            seq: 0,
            scratch_seen: Vec::new(),
            scratch_stack: Vec::new(),
            unsplittable: HashSet::new(),
            stats: MeshStats::default(),
            done: false,
            hint: FixedVertexHandle::from_index(0),
        };
        cdt::carve(&mut refiner.cdt, &pslg, parity, refiner.hint)?;
        refiner.seeds =
            Pslg::new(Vec::new(), Vec::new()).with_holes(pslg.holes.clone()).with_regions(pslg.regions.clone());
        refiner.parity = parity;
        // Initial queues: every segment, every domain triangle.
        let segments: Vec<[u32; 2]> = refiner
            .input_segments
            .iter()
            .map(|s| [refiner.input_to_mesh[s[0] as usize], refiner.input_to_mesh[s[1] as usize]])
            .collect();
        refiner.encroached.extend(segments);
        let faces: Vec<FixedFaceHandle<InnerTag>> = refiner.cdt.fixed_inner_faces().collect();
        for f in faces {
            refiner.consider(f);
        }
        Ok(refiner)
    }

    fn position(&self, v: u32) -> [f64; 2] {
        pt(self.cdt.vertex(FixedVertexHandle::from_index(v as usize)).position())
    }

    fn triangle(&self, f: FixedFaceHandle<InnerTag>) -> [u32; 3] {
        self.cdt.face(f).vertices().map(|v| v.fix().index() as u32)
    }

    /// The area bound at a triangle (infinity: none).
    fn area_bound(&self, f: FixedFaceHandle<InnerTag>, centroid: [f64; 2]) -> f64 {
        let mut bound = if self.options.max_area > 0.0 { self.options.max_area } else { f64::INFINITY };
        let label = *self.cdt.face(f).data();
        if label >= 2 {
            if let Some(&(_, area)) = self.regions.get(label as usize - 2) {
                if area > 0.0 {
                    bound = bound.min(area);
                }
            }
        }
        if let Some(size) = &self.options.size {
            let s = size(centroid);
            if s > 0.0 {
                bound = bound.min(s);
            }
        }
        bound
    }

    /// Whether a face is larger than its area bound.
    fn too_large(&self, f: FixedFaceHandle<InnerTag>) -> bool {
        let [a, b, c] = self.triangle(f).map(|v| self.position(v));
        let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        crate::meshing::mesh::area(a, b, c) > self.area_bound(f, centroid)
    }

    /// Queues a domain face if it is bad.
    fn consider(&mut self, f: FixedFaceHandle<InnerTag>) {
        if *self.cdt.face(f).data() == OUTSIDE {
            return;
        }
        let tri = self.triangle(f);
        let [a, b, c] = tri.map(|v| self.position(v));
        let quality = sin2_min_angle(a, b, c);
        let shortest = || {
            let l2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
            half_octave(l2(a, b).min(l2(b, c)).min(l2(c, a)))
        };
        self.seq += 1;
        let seq = self.seq;
        if quality < self.sin2_alpha {
            let bad = match self.options.order {
                Order::WorstFirst => Bad { class: 0, key: quality, seq, tri, face: f, skinny: true },
                Order::ShortestEdgeFirst => Bad { class: 0, key: shortest(), seq, tri, face: f, skinny: true },
            };
            self.bad.push(bad);
            return;
        }
        let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let bound = self.area_bound(f, centroid);
        let area = crate::meshing::mesh::area(a, b, c);
        if area > bound {
            let bad = match self.options.order {
                Order::WorstFirst => Bad { class: 1, key: -area / bound, seq, tri, face: f, skinny: false },
                Order::ShortestEdgeFirst => Bad { class: 0, key: shortest(), seq, tri, face: f, skinny: false },
            };
            self.bad.push(bad);
        }
    }

    /// Whether a-b is still a subsegment (a constraint edge of the mesh).
    fn is_subsegment(&self, a: u32, b: u32) -> bool {
        let (va, vb) = (FixedVertexHandle::from_index(a as usize), FixedVertexHandle::from_index(b as usize));
        self.cdt.get_edge_from_neighbors(va, vb).is_some_and(|e| e.as_undirected().is_constraint_edge())
    }

    /// Whether subsegment a-b is encroached: the apex of a domain triangle on either side lies
    /// strictly inside its diametral circle.
    fn is_encroached(&self, a: u32, b: u32) -> bool {
        let (va, vb) = (FixedVertexHandle::from_index(a as usize), FixedVertexHandle::from_index(b as usize));
        let Some(e) = self.cdt.get_edge_from_neighbors(va, vb) else { return false };
        if !e.as_undirected().is_constraint_edge() || self.unsplittable.contains(&(a.min(b), a.max(b))) {
            return false;
        }
        let (pa, pb) = (self.position(a), self.position(b));
        for side in [e, e.rev()] {
            if let Some(f) = side.face().as_inner() {
                if *f.data() == OUTSIDE {
                    continue;
                }
                if let Some(apex) = side.opposite_vertex() {
                    if self.encroaches(pa, pb, pt(apex.position())) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Whether the point p encroaches the segment ab (strictly inside its diametral circle or lens).
    fn encroaches(&self, a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> bool {
        if dot_sign(a, b, p) >= 0 {
            return false;
        }
        match self.lens_cos2 {
            None => true,
            // The angle apb above 180 - 2 theta: cos(apb) below -cos(2 theta), so with the dot
            // product negative, dot^2 >= cos^2(2 theta) |a - p|^2 |b - p|^2.
            Some(c2) => {
                let (u, v) = ([a[0] - p[0], a[1] - p[1]], [b[0] - p[0], b[1] - p[1]]);
                let dot = u[0] * v[0] + u[1] * v[1];
                dot * dot >= c2 * (u[0] * u[0] + u[1] * u[1]) * (v[0] * v[0] + v[1] * v[1])
            }
        }
    }

    /// The input segment a subsegment belongs to.
    fn parent(&self, a: u32, b: u32) -> Option<usize> {
        let (ia, ib) = (self.info[a as usize], self.info[b as usize]);
        if ia.input == u32::MAX && ia.segment != u32::MAX {
            return Some(ia.segment as usize);
        }
        if ib.input == u32::MAX && ib.segment != u32::MAX {
            return Some(ib.segment as usize);
        }
        // Both input vertices: the input segment joining them.
        self.segment_of.get(&(a.min(b), a.max(b))).map(|&k| k as usize)
    }

    /// The ends of the input segment a subsegment lies on (mesh ids), or None for a subsegment
    /// that lies on no input segment.
    fn parent_ends(&self, a: u32, b: u32) -> Option<([f64; 2], [f64; 2])> {
        let k = self.parent(a, b)?;
        let s = self.input_segments[k];
        let (p, q) = (self.input_to_mesh[s[0] as usize], self.input_to_mesh[s[1] as usize]);
        Some((self.position(p), self.position(q)))
    }

    /// The split point of subsegment a-b: the midpoint, or a concentric-shell point next to an
    /// input vertex where segments meet.
    ///
    /// Both are constructed on the input segment's line from its two ends (p + t (q - p)), not
    /// from a and b: a split point is then a single rounding away from the input segment, however
    /// many generations of splits lie between them (a midpoint of two rounded points would add
    /// the roundings up).
    fn split_point(&self, a: u32, b: u32) -> ([f64; 2], bool) {
        let (pa, pb) = (self.position(a), self.position(b));
        let on = self.parent_ends(a, b);
        let along = |t: f64| match on {
            Some((p, q)) => [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])],
            None => [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])],
        };
        // The parameter of a point along the input segment (a and b on it: 0 and 1 without one).
        let param = |x: [f64; 2], own: f64| match on {
            Some((p, _)) if x == p => 0.0,
            Some((_, q)) if x == q => 1.0,
            Some((p, q)) => {
                let d = [q[0] - p[0], q[1] - p[1]];
                ((x[0] - p[0]) * d[0] + (x[1] - p[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1])
            }
            None => own,
        };
        let (ta, tb) = (param(pa, 0.0), param(pb, 1.0));
        // The corner angle at an input vertex where the shells apply.
        let corner = |v: u32| {
            let angle = self.corner_angle.get(v as usize).copied().unwrap_or(f64::INFINITY);
            (angle <= SHELL_ANGLE && self.info[v as usize].input != u32::MAX).then_some(angle)
        };
        let mid = along(0.5 * (ta + tb));
        let (apex, t_apex, t_other, other) = match (corner(a), corner(b)) {
            (Some(x), Some(y)) if x < y => (pa, ta, tb, pb),
            (Some(x), Some(y)) if y < x => (pb, tb, ta, pa),
            (Some(_), None) => (pa, ta, tb, pb),
            (None, Some(_)) => (pb, tb, ta, pa),
            _ => return (mid, false),
        };
        let len = (other[0] - apex[0]).hypot(other[1] - apex[1]);
        // The power of two in [len / 3, 2 len / 3] (Triangle's choice): splits next to the corner
        // land on the same circles around it, whatever the segment.
        let mut d = 2f64.powf((len / 3.0).log2().ceil());
        if d > 2.0 * len / 3.0 {
            d *= 0.5;
        }
        if d < len / 3.0 * (1.0 - 1e-12) {
            d *= 2.0;
        }
        let s = d / len;
        (along(t_apex + s * (t_other - t_apex)), d != 0.5 * len)
    }

    fn budget_left(&self) -> bool {
        self.stats.steiner_points < self.options.max_steiner
    }

    /// One operation (see the [module docs](self)). Vertex ids in the event are those of
    /// [`Refiner::mesh`]: input ids, then Steiner points in the order they were added.
    pub fn step(&mut self) -> Event {
        let id = |r: &Refiner, v: u32| r.out_id(v);
        match self.advance() {
            Event::SplitSegment { segment, point, shell } => {
                Event::SplitSegment { segment: segment.map(|v| id(self, v)), point, shell }
            }
            Event::InsertCircumcenter { triangle, point } => {
                Event::InsertCircumcenter { triangle: triangle.map(|v| id(self, v)), point }
            }
            Event::InsertOffCenter { triangle, point } => {
                Event::InsertOffCenter { triangle: triangle.map(|v| id(self, v)), point }
            }
            Event::RejectCandidate { triangle, candidate, encroached } => Event::RejectCandidate {
                triangle: triangle.map(|v| id(self, v)),
                candidate,
                encroached: encroached.into_iter().map(|s| s.map(|v| id(self, v))).collect(),
            },
            Event::SkipTriangle { triangle, reason } => {
                Event::SkipTriangle { triangle: triangle.map(|v| id(self, v)), reason }
            }
            done @ Event::Done { .. } => done,
        }
    }

    /// The number of distinct input vertices (mesh vertices below it are input vertices).
    fn unique_inputs(&self) -> usize {
        self.unique
    }

    /// The id [`Refiner::mesh`] gives a mesh vertex.
    fn out_id(&self, v: u32) -> u32 {
        let unique = self.unique_inputs();
        if (v as usize) < unique {
            self.info[v as usize].input
        } else {
            (self.input_vertices.len() / 2 + v as usize - unique) as u32
        }
    }

    /// Whether the refiner has finished (no more work, or the budget ran out).
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// The statistics so far (Steiner points, splits, rejections; angles once [`Refiner::mesh`]
    /// measures them).
    pub fn stats(&self) -> &MeshStats {
        &self.stats
    }

    fn advance(&mut self) -> Event {
        if self.done {
            return Event::Done { complete: self.stats.complete };
        }
        while let Some([a, b]) = self.forced.pop_front() {
            if !self.is_subsegment(a, b) {
                continue;
            }
            if !self.budget_left() {
                return self.finish(false);
            }
            return self.split(a, b);
        }
        while let Some([a, b]) = self.encroached.pop_front() {
            if !self.is_encroached(a, b) {
                continue;
            }
            if !self.budget_left() {
                return self.finish(false);
            }
            return self.split(a, b);
        }
        while let Some(bad) = self.bad.pop() {
            // Faces are only ever reused (flips, splits), never removed: a triangle that no longer
            // has its slot is gone (a triangle made again elsewhere was queued again).
            if bad.face.index() >= self.cdt.num_all_faces() || self.triangle(bad.face) != bad.tri {
                continue;
            }
            let f = bad.face;
            if *self.cdt.face(f).data() == OUTSIDE {
                continue;
            }
            // The same three vertices: the same triangle, still bad.
            let skinny = bad.skinny;
            let mut skinny = skinny;
            if skinny && self.shell_corner(bad.tri).is_some() {
                // Its angle is left alone, but not a size bound (as Triangle): split it as too
                // large, at its circumcentre.
                if !self.too_large(f) {
                    return Event::SkipTriangle { triangle: bad.tri, reason: Unfixed::SmallInputAngle };
                }
                skinny = false;
            }
            if !self.budget_left() {
                self.bad.push(bad);
                return self.finish(false);
            }
            return self.insert_for(f, bad, skinny);
        }
        self.finish(true)
    }

    fn finish(&mut self, complete: bool) -> Event {
        self.done = true;
        self.stats.complete = complete;
        Event::Done { complete }
    }

    /// Triangle's rule (its `testtriangle`; Miller, Pav and Walkington): a skinny triangle is left
    /// alone only when both ends of its shortest edge are split points (not input vertices) on two
    /// different input segments that share an endpoint, at squared distances from that endpoint
    /// within 0.1% of each other (the concentric shells make them equal). Returns the endpoint and
    /// the two input segments (indices into `input_segments`), mesh ids.
    fn shell_corner(&self, tri: [u32; 3]) -> Option<(u32, [u32; 2])> {
        let p = tri.map(|v| self.position(v));
        let len2 = |i: usize, j: usize| (p[i][0] - p[j][0]).powi(2) + (p[i][1] - p[j][1]).powi(2);
        let (i, j) = [(0, 1), (1, 2), (2, 0)]
            .into_iter()
            .min_by(|x, y| len2(x.0, x.1).total_cmp(&len2(y.0, y.1)))
            .unwrap_or((0, 1));
        let (iu, iv) = (self.info[tri[i] as usize], self.info[tri[j] as usize]);
        let split_point = |x: VertexInfo| x.input == u32::MAX && x.segment != u32::MAX;
        if !split_point(iu) || !split_point(iv) || iu.segment == iv.segment {
            return None;
        }
        let ends = |s: u32| self.input_segments[s as usize].map(|k| self.input_to_mesh[k as usize]);
        let (eu, ev) = (ends(iu.segment), ends(iv.segment));
        let apex = eu.into_iter().find(|x| ev.contains(x))?;
        let q = self.position(apex);
        let d2 = |x: [f64; 2]| (x[0] - q[0]).powi(2) + (x[1] - q[1]).powi(2);
        let (d1, d2) = (d2(p[i]), d2(p[j]));
        (d1 < 1.001 * d2 && d1 > 0.999 * d2).then_some((apex, [iu.segment, iv.segment]))
    }

    /// Splits subsegment a-b.
    fn split(&mut self, a: u32, b: u32) -> Event {
        let (point, shell) = self.split_point(a, b);
        if point == self.position(a) || point == self.position(b) || !representable(point) {
            // Too short to split in floating point, or the split point has a coordinate outside
            // the exact predicates' range (spade would refuse it after the constraint was removed,
            // losing the segment): leave it (and what it encroaches) alone.
            self.unsplittable.insert((a.min(b), a.max(b)));
            return self.advance();
        }
        let parent = self.parent(a, b).map_or(u32::MAX, |s| s as u32);
        let (va, vb) = (FixedVertexHandle::from_index(a as usize), FixedVertexHandle::from_index(b as usize));
        let (pa, pb) = (self.position(a), self.position(b));
        // The labels on either side.
        let e = self.cdt.get_edge_from_neighbors(va, vb).map(|e| e.fix());
        let label_of = |cdt: &Cdt, e: Option<spade::handles::FixedDirectedEdgeHandle>, rev: bool| {
            e.and_then(|e| {
                let d = cdt.directed_edge(e);
                let d = if rev { d.rev() } else { d };
                d.face().as_inner().map(|f| *f.data())
            })
            .unwrap_or(OUTSIDE)
        };
        let (left, right) = (label_of(&self.cdt, e, false), label_of(&self.cdt, e, true));
        if let Some(e) = e {
            let u = self.cdt.directed_edge(e).as_undirected().fix();
            self.cdt.remove_constraint_edge(u);
        }
        // A split point that rounded onto a vertex or onto another segment's edge would join the
        // two: leave the subsegment.
        let landing = self.cdt.locate_with_hint(Point2::new(point[0], point[1]), va);
        let on_constraint = match landing {
            PositionInTriangulation::OnEdge(x) => self.cdt.directed_edge(x).is_constraint_edge(),
            PositionInTriangulation::OnVertex(_) | PositionInTriangulation::NoTriangulation => true,
            _ => false,
        };
        if on_constraint {
            if self.cdt.try_add_constraint(va, vb).len() != 1 {
                return self.finish(false);
            }
            self.relabel();
            self.unsplittable.insert((a.min(b), a.max(b)));
            return self.advance();
        }
        let Ok(m) = self.cdt.insert_with_hint(Point2::new(point[0], point[1]), va) else {
            // Cannot happen for a point between two valid vertices; keep the segment and stop.
            return self.finish(false);
        };
        let mi = m.index() as u32;
        if mi as usize >= self.info.len() {
            self.info.push(VertexInfo { input: u32::MAX, segment: parent });
        }
        // Edges a-m and m-b may be missing (the halves of an encroached subsegment need not be
        // Delaunay): constraining them flips the edges in the way, which must be unconstrained
        // and with no vertex on the way (spade would route the constraint through it).
        let clear = self.clear_path(va, m) && self.clear_path(m, vb);
        let retriangulated =
            self.cdt.get_edge_from_neighbors(va, m).is_none() || self.cdt.get_edge_from_neighbors(m, vb).is_none();
        let added: Vec<_> = if clear {
            [self.cdt.try_add_constraint(va, m), self.cdt.try_add_constraint(m, vb)].concat()
        } else {
            Vec::new()
        };
        if !clear || !self.chain_holds(va, m, vb) {
            // The rounded split point passed a vertex within rounding distance of the subsegment,
            // or an edge of another segment: take it back, restore the subsegment, leave it (and
            // what it encroaches) alone. (The constraints added are the new edges a-m and m-b.)
            for e in added {
                let u = self.cdt.directed_edge(e).as_undirected().fix();
                self.cdt.remove_constraint_edge(u);
            }
            self.cdt.remove(m);
            self.info.truncate(self.cdt.num_vertices());
            if self.cdt.try_add_constraint(va, vb).len() != 1 {
                // Cannot happen: nothing crossed a-b before m came; stop with what is sound.
                return self.finish(false);
            }
            self.relabel();
            self.hint = va;
            self.unsplittable.insert((a.min(b), a.max(b)));
            return self.advance();
        }
        self.hint = m;
        self.stats.steiner_points += 1;
        self.stats.segment_splits += 1;
        // Faces around m: those swept turning counter-clockwise from m -> b to m -> a lie on the left
        // of the chain a -> m -> b (and take the left label), the rest on its right.
        let mut faces = Vec::new();
        let out: Vec<_> = self.cdt.vertex(m).out_edges().map(|e| e.fix()).collect();
        let start = out.iter().position(|&e| self.cdt.directed_edge(e).to().fix() == vb);
        match start {
            Some(k) => {
                let mut side = left;
                let mut e = self.cdt.directed_edge(out[k]);
                for _ in 0..out.len() {
                    if e.to().fix() == va {
                        side = right;
                    }
                    if let Some(f) = e.face().as_inner() {
                        faces.push((f.fix(), side));
                    }
                    e = e.ccw();
                }
            }
            None => {
                for &e in &out {
                    if let Some(f) = self.cdt.directed_edge(e).face().as_inner() {
                        let [x, y, z] = self.triangle(f.fix()).map(|v| self.position(v));
                        let centroid = [(x[0] + y[0] + z[0]) / 3.0, (x[1] + y[1] + z[1]) / 3.0];
                        faces.push((f.fix(), if orient2d(pa, pb, centroid) > 0.0 { left } else { right }));
                    }
                }
            }
        }
        for &(f, label) in &faces {
            *self.cdt.face_data_mut(f) = label;
        }
        if retriangulated {
            // Constraining flipped faces away from m: their labels are stale.
            self.relabel();
        }
        let faces: Vec<FixedFaceHandle<InnerTag>> = faces.into_iter().map(|(f, _)| f).collect();
        self.after_insert(m, &faces);
        Event::SplitSegment { segment: [a, b], point, shell }
    }

    /// Labels every face again from the seeds (they were valid at the start and stay so) and
    /// queues them all: after faces away from a new vertex were retriangulated.
    fn relabel(&mut self) {
        let seeds = self.seeds.clone();
        let parity = self.parity;
        let _ = cdt::carve(&mut self.cdt, &seeds, parity, self.hint);
        let all: Vec<FixedFaceHandle<InnerTag>> = self.cdt.fixed_inner_faces().collect();
        for f in all {
            self.consider(f);
        }
    }

    /// Whether the segment from one vertex to another meets no other vertex and crosses no
    /// constraint edge (exact predicates, spade's line walk).
    fn clear_path(&self, from: FixedVertexHandle, to: FixedVertexHandle) -> bool {
        spade::LineIntersectionIterator::new_from_handles(&self.cdt, from, to).all(|x| match x {
            spade::Intersection::VertexIntersection(v) => v.fix() == from || v.fix() == to,
            spade::Intersection::EdgeIntersection(e) => !e.is_constraint_edge(),
            spade::Intersection::EdgeOverlap(e) => !e.is_constraint_edge(),
        })
    }

    /// Whether the split a -> m -> b of a subsegment is sound: a-m and m-b are constraint edges
    /// of the triangulation, and the closed triangle a, m, b (a sliver: m is a rounding away from
    /// the line a-b) holds no other vertex, so the chain passes every vertex on the side the
    /// subsegment did (exact orient2d). Fuzzing found both failures: an outside vertex 5e-15
    /// from a segment that would have ended up inside the domain, and two input segments 3e-16
    /// apart whose split points landed beyond each other, losing a subsegment.
    ///
    /// Checking the neighbours of m between m -> b and m -> a on the sliver's side is enough: no
    /// edge crosses a-m or m-b, and no edge joining two of them can cross the sliver (it would
    /// cross a-b twice), so a vertex inside would be one of them.
    fn chain_holds(&self, va: FixedVertexHandle, m: FixedVertexHandle, vb: FixedVertexHandle) -> bool {
        let constrained = |x, y| self.cdt.get_edge_from_neighbors(x, y).is_some_and(|e| e.is_constraint_edge());
        if !constrained(va, m)
            || !constrained(m, vb)
            || self.cdt.vertex(m).out_edges().filter(|e| e.is_constraint_edge()).count() != 2
        {
            return false;
        }
        let [pa, pm, pb] = [va, m, vb].map(|v| pt(self.cdt.vertex(v).position()));
        let s = orient2d(pa, pm, pb);
        if s == 0.0 {
            return true; // m on the segment: a -> m -> b is a-b
        }
        let inside =
            |w: [f64; 2]| [orient2d(pa, pm, w), orient2d(pm, pb, w), orient2d(pb, pa, w)].iter().all(|&o| o * s >= 0.0);
        // The sliver's corner at m turns from m -> b to m -> a counter-clockwise when a, m, b is
        // counter-clockwise (s > 0), else clockwise.
        let Some(start) = self.cdt.get_edge_from_neighbors(m, vb) else { return false };
        let mut e = start;
        for _ in 0..self.cdt.vertex(m).out_edges().count() {
            e = if s > 0.0 { e.ccw() } else { e.cw() };
            if e.to().fix() == va {
                return true;
            }
            if inside(pt(e.to().position())) {
                return false;
            }
        }
        false
    }

    /// After a vertex was inserted: queue the subsegments it may encroach and the new faces.
    fn after_insert(&mut self, v: FixedVertexHandle, faces: &[FixedFaceHandle<InnerTag>]) {
        let mut check = Vec::new();
        for e in self.cdt.vertex(v).out_edges() {
            // The edge opposite v in each face, and the edges at v.
            let next = e.next();
            for d in [e, next] {
                if d.as_undirected().is_constraint_edge() {
                    let [x, y] = d.vertices().map(|w| w.fix().index() as u32);
                    check.push([x, y]);
                }
            }
        }
        self.encroached.extend(check);
        for &f in faces {
            self.consider(f);
        }
    }

    /// Inserts the Steiner point of a bad triangle, or rejects it and queues the segments to split.
    fn insert_for(&mut self, f: FixedFaceHandle<InnerTag>, bad: Bad, skinny: bool) -> Event {
        let tri = bad.tri;
        let [a, b, c] = tri.map(|v| self.position(v));
        let alpha = if skinny { self.options.min_angle } else { 60.0 };
        let (candidate, off) = steiner_point(a, b, c, alpha.max(1.0), self.options.off_centers && skinny);
        let point = candidate;
        if !representable(point) {
            // A coordinate outside the exact predicates' range (spade refuses such a vertex): leave
            // the triangle and report it, rather than end the refinement.
            return Event::SkipTriangle { triangle: tri, reason: Unfixed::NoPlace };
        }
        let label = *self.cdt.face(f).data();
        // A candidate beyond a segment splits the segment it is behind.
        let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let (located, behind) = match self.walk(f, centroid, point) {
            Walk::Inside(g) => (Some(g).filter(|&g| *self.cdt.face(g).data() == label), Vec::new()),
            Walk::Behind(s) => (None, vec![s]),
            Walk::Lost => (None, Vec::new()),
        };
        let encroached = match located {
            Some(g) => self.cavity_encroachment(g, point),
            None if !behind.is_empty() => behind.clone(),
            // Beyond the domain without a segment crossed (the line passed exactly through a
            // vertex): the segments of the triangle's own cavity the point encroaches.
            None => self.cavity_encroachment(f, point),
        };
        if located.is_none() && encroached.is_empty() {
            // Beyond the domain with nothing to split (the point passed exactly through a vertex
            // on the boundary): leave the triangle and report it.
            return Event::SkipTriangle { triangle: tri, reason: Unfixed::NoPlace };
        }
        let any = !encroached.is_empty();
        let encroached: Vec<[u32; 2]> =
            encroached.into_iter().filter(|s| !self.unsplittable.contains(&(s[0].min(s[1]), s[0].max(s[1])))).collect();
        if (located.is_none() || any) && encroached.is_empty() {
            // Beyond the domain, or encroaching only subsegments that cannot be split (the point
            // could lie on one, or across it by rounding): leave the triangle and report it.
            return Event::SkipTriangle { triangle: tri, reason: Unfixed::NoPlace };
        }
        if !encroached.is_empty() {
            self.stats.rejected += 1;
            // Only the encroached subsegment nearest the candidate is split (its midpoint nearest);
            // the triangle is tried again after it. Splitting every subsegment the candidate
            // encroaches at once aligns the splits on facing segments: in a thin strip, right
            // triangles that need another halving, where one split at a time leaves them
            // staggered (a 10 x 0.01 strip at 30 degrees: 1,150 splits instead of 2,046).
            let d = |s: &[u32; 2]| {
                let (x, y) = (self.position(s[0]), self.position(s[1]));
                let m = [(x[0] + y[0]) / 2.0 - point[0], (x[1] + y[1]) / 2.0 - point[1]];
                m[0] * m[0] + m[1] * m[1]
            };
            if let Some(nearest) = encroached.iter().copied().min_by(|a, b| d(a).total_cmp(&d(b))) {
                self.forced.push_back(nearest);
            }
            // Back in the queue, behind its equals (it is tried again after the splits).
            self.seq += 1;
            self.bad.push(Bad { seq: self.seq, ..bad });
            return Event::RejectCandidate { triangle: tri, candidate: point, encroached };
        }
        // Start spade's own walk at a corner of the face the point lies in.
        let hint =
            located.map_or(FixedVertexHandle::from_index(tri[0] as usize), |g| self.cdt.face(g).vertices()[0].fix());
        let Ok(v) = self.cdt.insert_with_hint(Point2::new(point[0], point[1]), hint) else {
            return self.finish(false);
        };
        if v.index() >= self.info.len() {
            self.info.push(VertexInfo { input: u32::MAX, segment: u32::MAX });
            self.stats.steiner_points += 1;
        } else {
            // The point coincided with an existing vertex: nothing was added; leave this triangle.
            return Event::SkipTriangle { triangle: tri, reason: Unfixed::NoPlace };
        }
        self.hint = v;
        let faces: Vec<FixedFaceHandle<InnerTag>> =
            self.cdt.vertex(v).out_edges().filter_map(|e| e.face().as_inner()).map(|f| f.fix()).collect();
        for &g in &faces {
            *self.cdt.face_data_mut(g) = label;
        }
        self.after_insert(v, &faces);
        if off && point == candidate {
            Event::InsertOffCenter { triangle: tri, point }
        } else {
            Event::InsertCircumcenter { triangle: tri, point }
        }
    }

    /// Walks from face `f` (which contains `from`) along the straight line to `to`, without crossing
    /// a segment: the face containing `to`, or the first segment in the way. Exact orientation
    /// tests; where the line passes exactly through a vertex, a half-open rule picks one side.
    fn walk(&self, f: FixedFaceHandle<InnerTag>, from: [f64; 2], to: [f64; 2]) -> Walk {
        let mut face = self.cdt.face(f);
        let limit = 4 * self.cdt.num_inner_faces() + 16;
        for _ in 0..limit {
            let mut exit = None;
            for e in face.adjacent_edges() {
                let [x, y] = e.vertices().map(|w| pt(w.position()));
                if orient2d(x, y, to) < 0.0 && orient2d(from, to, x) <= 0.0 && orient2d(from, to, y) > 0.0 {
                    exit = Some(e);
                    break;
                }
            }
            let Some(e) = exit else {
                // No edge has `to` beyond it with the line leaving through it: `to` is in this
                // face, or (rounding aside, never with exact tests) the walk is lost.
                let inside = face.adjacent_edges().into_iter().all(|e| {
                    let [x, y] = e.vertices().map(|w| pt(w.position()));
                    orient2d(x, y, to) >= 0.0
                });
                return if inside { Walk::Inside(face.fix()) } else { Walk::Lost };
            };
            if e.as_undirected().is_constraint_edge() {
                return Walk::Behind(e.vertices().map(|w| w.fix().index() as u32));
            }
            match e.rev().face().as_inner() {
                Some(g) => face = g,
                None => return Walk::Lost,
            }
        }
        Walk::Lost
    }

    /// The subsegments on the boundary of the point's cavity (the faces whose circumcircle contains
    /// it, reached without crossing a segment) that it encroaches.
    fn cavity_encroachment(&mut self, start: FixedFaceHandle<InnerTag>, point: [f64; 2]) -> Vec<[u32; 2]> {
        // Scratch lists kept between calls (this runs once per candidate).
        let mut seen = std::mem::take(&mut self.scratch_seen);
        let mut stack = std::mem::take(&mut self.scratch_stack);
        seen.clear();
        stack.clear();
        seen.push(start);
        stack.push(start);
        let mut out = Vec::new();
        while let Some(f) = stack.pop() {
            for e in self.cdt.face(f).adjacent_edges() {
                let (from, to) = (e.from(), e.to());
                let (x, y) = (pt(from.position()), pt(to.position()));
                if e.as_undirected().is_constraint_edge() {
                    if self.encroaches(x, y, point) {
                        let ids = [from.fix().index() as u32, to.fix().index() as u32];
                        if !out.contains(&ids) {
                            out.push(ids);
                        }
                    }
                    continue;
                }
                let back = e.rev();
                if let (Some(g), Some(w)) = (back.face().as_inner(), back.opposite_vertex()) {
                    if seen.contains(&g.fix()) {
                        continue;
                    }
                    // g is y, x, w counter-clockwise.
                    if incircle(y, x, pt(w.position()), point) > 0.0 {
                        seen.push(g.fix());
                        stack.push(g.fix());
                    }
                }
            }
        }
        self.scratch_seen = seen;
        self.scratch_stack = stack;
        out
    }

    /// Runs until done (or the budget ends).
    pub fn run(&mut self) {
        loop {
            if let Event::Done { .. } = self.advance() {
                return;
            }
        }
    }

    /// The mesh as it is now: the domain's triangles, counter-clockwise, with input vertex ids kept.
    pub fn mesh(&self) -> Mesh2D {
        let n_input = self.input_vertices.len() / 2;
        let unique = self.unique_inputs();
        // Mesh vertex k -> output id: unique input vertices keep the id of their first copy, Steiner
        // points follow the input.
        let mut out_id = vec![0u32; self.info.len()];
        for (k, info) in self.info.iter().enumerate() {
            out_id[k] = if k < unique { info.input } else { (n_input + k - unique) as u32 };
        }
        let mut vertices = self.input_vertices.clone();
        for k in unique..self.info.len() {
            vertices.extend_from_slice(&self.position(k as u32));
        }
        let mut triangles = Vec::new();
        let mut attributes = Vec::new();
        let mut unfixed = Vec::new();
        let mut corners = Vec::new();
        for f in self.cdt.inner_faces() {
            let label = *f.data();
            if label == OUTSIDE {
                continue;
            }
            let tri = f.vertices().map(|v| v.fix().index() as u32);
            let [a, b, c] = tri.map(|v| self.position(v));
            // The refiner's own test (a triangle it calls good is good here too).
            if sin2_min_angle(a, b, c) < self.sin2_alpha {
                let corner = self.shell_corner(tri).map(|(apex, [s, t])| Corner {
                    apex: out_id[apex as usize],
                    segments: [self.segment_sources[s as usize], self.segment_sources[t as usize]],
                });
                let reason = if !self.stats.complete {
                    Unfixed::Budget
                } else if corner.is_some() {
                    Unfixed::SmallInputAngle
                } else {
                    Unfixed::NoPlace
                };
                unfixed.push(((triangles.len() / 3) as u32, reason));
                corners.push(corner.filter(|_| reason == Unfixed::SmallInputAngle));
            }
            for v in tri {
                triangles.push(out_id[v as usize]);
            }
            attributes.push(if label >= 2 { self.regions.get(label as usize - 2).map_or(0.0, |r| r.0) } else { 0.0 });
        }
        let mut segments = Vec::new();
        let mut segment_sources = Vec::new();
        for e in self.cdt.undirected_edges() {
            if e.is_constraint_edge() {
                let [u, v] = e.vertices().map(|v| v.fix().index() as u32);
                let [a, b] = [out_id[u as usize], out_id[v as usize]];
                segments.extend_from_slice(&[a.min(b), a.max(b)]);
                segment_sources.push(self.parent(u, v).map_or(u32::MAX, |k| self.segment_sources[k]));
            }
        }
        let mut mesh = Mesh2D {
            vertices,
            triangles,
            segments,
            segment_sources,
            triangle_attributes: attributes,
            stats: self.stats.clone(),
        };
        mesh.measure();
        mesh.stats.unfixed = unfixed;
        mesh.stats.unfixed_corners = corners;
        mesh
    }
}

/// Whether spade takes the constructed point `p` as a vertex: both coordinates 0 or within the
/// exact predicates' range ([`check_coordinate`](crate::kernel::predicates::check_coordinate)). The
/// midpoint of -3e-30 and 3.0000000000000017e-30 is about 1e-45, below 2^-142: spade refused it,
/// and the split, which had already removed the subsegment's constraint, lost the segment (fuzzing
/// found it at coordinates of 1e-29).
fn representable(p: [f64; 2]) -> bool {
    p.iter().all(|&x| crate::kernel::predicates::check_coordinate("point", 0, x).is_ok())
}

/// Refines a PSLG (see the [module docs](self)) and returns the mesh with its statistics.
pub fn refine(pslg: &Pslg, options: &RefineOptions) -> Result<Mesh2D> {
    let mut r = Refiner::new(pslg, options.clone())?;
    r.run();
    Ok(r.mesh())
}

/// The constrained Delaunay triangulation of a polygon with holes in earcut's input style (see
/// [`Pslg::polygon`]): the domain is what lies inside an odd number of rings, no seeds needed.
pub fn triangulate_polygon(coords: &[f64], hole_starts: &[u32]) -> Result<Mesh2D> {
    carved(&Pslg::polygon(coords, hole_starts)?, true)
}

/// No quality refinement: what `constrained`, `conforming` and `triangulate_polygon` build on
/// (diametral circles, so that `conforming`'s subsegments end up Delaunay edges).
fn segments_only(max_steiner: usize) -> RefineOptions {
    RefineOptions {
        min_angle: 0.0,
        max_area: 0.0,
        off_centers: false,
        max_steiner,
        size: None,
        encroachment: Encroachment::Circle,
        order: Order::WorstFirst,
    }
}

/// The carved constrained Delaunay triangulation, no new points.
fn carved(pslg: &Pslg, parity: bool) -> Result<Mesh2D> {
    let r = Refiner::with_carving(pslg, segments_only(0), parity)?;
    let mut mesh = r.mesh();
    mesh.stats.complete = true;
    mesh.stats.unfixed.clear();
    mesh.stats.unfixed_corners.clear();
    Ok(mesh)
}

/// The constrained Delaunay triangulation of the domain: holes and the outside removed, no new
/// points.
pub fn constrained(pslg: &Pslg) -> Result<Mesh2D> {
    carved(pslg, false)
}

/// A conforming Delaunay triangulation: segments split (midpoints and shells) until none is
/// encroached, so every triangle is Delaunay (Triangle's `-D`), no quality refinement.
pub fn conforming(pslg: &Pslg, max_steiner: usize) -> Result<Mesh2D> {
    let mut r = Refiner::new(pslg, segments_only(max_steiner))?;
    r.bad.clear();
    loop {
        match r.advance() {
            Event::Done { .. } => break,
            _ => r.bad.clear(),
        }
    }
    let mut mesh = r.mesh();
    mesh.stats.unfixed.clear();
    mesh.stats.unfixed_corners.clear();
    Ok(mesh)
}
