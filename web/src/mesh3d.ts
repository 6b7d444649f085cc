// 3D meshing: tetrahedra filling a polyhedral domain (a closed, outward-oriented surface), by
// Delaunay refinement in three stages: boundary recovery (Steiner points on the input edges and
// triangles until each is a union of Delaunay edges and faces), quality refinement (circumcentres
// of tetrahedra over the radius-edge or volume bound), sliver removal (ODT smoothing, sliver
// perturbation and sliver exudation). Arrays as in space.ts: flat, not reordered (3D has no y-down
// convention).

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { asFloat64, plain } from './coords.js';
import { asIds } from './mesh-raw.js';
import type { Surface, TetMesh } from './space.js';

/** Where `mesh3d` is, for a progress bar: step `done` of at most `total` of `stage` (a stage can
 * end early: refinement when no tetrahedron is bad, smoothing when nothing moves). */
export interface Mesh3dProgress {
  /** `"boundary recovery"`, `"delaunay refinement"` (a step is a pass, `total` is `maxPasses`),
   * `"odt"` (a sweep), `"perturbation"` or `"exudation"` (a round). */
  stage: string;
  done: number;
  total: number;
}

/** Options of `mesh3d`. Angles in degrees. Integers are non-negative (Infinity: no limit). */
export interface Mesh3dOptions {
  /** Called before each step of each stage (the mesh is the same with or without it). If it
   * throws, `mesh3d` finishes, then throws that. */
  onProgress?: (progress: Mesh3dProgress) => void;
  /** Largest radius-edge ratio (circumradius over shortest edge) of a tetrahedron, at least 1
   * (default 2; below about 1.2 refinement may not finish within the budget; Infinity: no quality
   * bound). The regular tetrahedron has sqrt(6) / 4 = 0.61. */
  radiusEdge?: number;
  /** Largest volume of a tetrahedron, positive (default Infinity: no size bound). */
  maxVolume?: number;
  /** The most Steiner points in all (default 200 000). When it runs out, `report.complete` is
   * false and the mesh is what was reached. */
  maxSteiner?: number;
  /** The most quality passes (default 200). */
  maxPasses?: number;
  /** ODT smoothing iterations of sliver removal (default 10; 0: none). */
  odtIterations?: number;
  /** Sliver perturbation rounds (default 20; 0: none). */
  perturbationRounds?: number;
  /** Sliver exudation rounds (default 10; 0: none): vertices get weights and the mesh becomes
   * their regular (weighted Delaunay) tetrahedralization, without slivers where weights can do
   * it. No vertex moves. */
  exudationRounds?: number;
  /** Exudation keeps each vertex's weight at most (ratio N)^2, N the distance to its nearest
   * neighbour; ratio in (0, 0.5) (default 0.45). */
  exudationWeightRatio?: number;
  /** The smallest dihedral angle sliver perturbation and exudation aim for (default 15). */
  targetAngle?: number;
  /** Below this dihedral angle a tetrahedron counts as a sliver in the report, in [0, 70]
   * (default 15). */
  sliverAngle?: number;
  /** Input edges whose dihedral angle is below this, in [0, 180] (default 90), are protected from
   * the encroachment cascade of two faces at an acute angle; tetrahedra near them may stay over
   * the bounds (`report.refine.badLeft`). */
  protectBelowDegrees?: number;
  /** The relative margin of the (floating-point) encroachment tests, in [0, 0.5) (default 1e-10). */
  encroachmentMargin?: number;
  /** Refine encroached subfaces too, Shewchuk's rule (default true). False refines only the
   * subfaces missing from the tetrahedralization: fewer points, and domains with acute dihedral
   * angles can complete. */
  splitEncroachedSubfaces?: boolean;
  /** Merge exactly coplanar neighbouring input triangles into one facet (default true): the
   * diagonals of a triangulated flat face are then not constraints. */
  mergeCoplanar?: boolean;
  /** Refinement also splits tetrahedra of four boundary vertices whose smallest dihedral angle is
   * below this (degrees, default 10, 0: off): sliver removal moves interior vertices only. */
  boundarySliverAngle?: number;
}

/** Quality measures of tetrahedra (floating point; dihedral angles in degrees). */
export interface TetQuality {
  /** The number of tetrahedra. */
  tetrahedra: number;
  /** The smallest and largest dihedral angle (0 and 0 without tetrahedra). */
  minDihedral: number;
  maxDihedral: number;
  /** The mean over the tetrahedra of each one's smallest dihedral angle. */
  meanMinDihedral: number;
  /** The largest radius-edge ratio. */
  maxRadiusEdge: number;
  /** The smallest volume and the sum of the (signed) volumes. */
  minVolume: number;
  totalVolume: number;
  /** Tetrahedra with a dihedral angle below `sliverAngle`. */
  slivers: number;
  /** Every dihedral angle (six per tetrahedron) in 18 bins of 10 degrees: `histogram[k]` counts
   * the angles in [10 k, 10 k + 10) (180 in the last bin). */
  histogram: number[];
}

/** The quality after one stage. */
export interface Mesh3dStage extends TetQuality {
  /** `"delaunay refinement"`, `"odt"`, `"perturbation"` or `"exudation"`. */
  stage: string;
}

/** What `mesh3d` did. */
export interface Mesh3dReport {
  /** The boundary was recovered and every tetrahedron met the bounds after refinement (the
   * sliver stages are reported in `stages`). False when a budget ended the work. */
  complete: boolean;
  /** Vertices added to the surface's (on its edges, on its triangles and inside). */
  steinerPoints: number;
  /** Boundary recovery, over the whole run. */
  conform: {
    /** Every subsegment and subface recovered (and unencroached), the inside consistent. */
    complete: boolean;
    /** Steiner points on input edges, and inside input triangles. */
    edgePoints: number;
    facePoints: number;
    /** At the end: pieces of input edges and triangles missing or encroached. */
    badSubsegments: number;
    badSubfaces: number;
    /** Of those subfaces, the ones missing from the tetrahedralization. */
    missingSubfaces: number;
    /** Faces where the inside/outside flood fill met a contradiction. */
    inconsistentFaces: number;
  };
  /** Quality refinement. */
  refine: {
    /** Every inside tetrahedron met the bounds at the end. */
    complete: boolean;
    /** Passes made. */
    passes: number;
    /** Circumcentres inserted inside the domain. */
    interiorPoints: number;
    /** Circumcentres not inserted because they encroached the boundary (split instead). */
    yielded: number;
    /** Tetrahedra over the bounds at the end. */
    badLeft: number;
  };
  /** Sliver exudation (zeros when it did not run). */
  exudation: {
    /** Rounds over the slivers made. */
    rounds: number;
    /** Weight changes applied. */
    pumped: number;
    /** Vertices with a nonzero weight at the end (see `weights`). */
    weighted: number;
  };
  /** The quality after each stage, in order (the first is "delaunay refinement"). */
  stages: Mesh3dStage[];
  /** The final quality. */
  quality: TetQuality;
}

/** The kinds of input feature a vertex of a `mesh3d` result lies on, by their code in
 * `featureKinds`: an input vertex, the interior of an input edge, of a facet, of the domain. */
export const FEATURE_KINDS = ['corner', 'edge', 'facet', 'interior'] as const;

/** A name of `FEATURE_KINDS`. */
export type FeatureKind = (typeof FEATURE_KINDS)[number];

/** What `mesh3d` returns: a `TetMesh` (README.md) with its boundary and report. */
export interface Mesh3dResult extends TetMesh {
  /** x, y, z per vertex: the surface's vertices with their ids, then the Steiner points. */
  vertices: Float64Array;
  /** Four vertex ids per tetrahedron, positively oriented: for (a, b, c, d),
   * `(b - a) . ((c - a) x (d - a)) > 0`. */
  tetrahedra: Uint32Array;
  /** Entry `4 t + k`: the tetrahedron across the face opposite vertex k of t, -1 on the boundary. */
  neighbors: Int32Array;
  /** Per vertex, its weight: the tetrahedra are the regular (weighted Delaunay) tetrahedralization
   * of the weighted vertices inside the boundary. All zero (a Delaunay mesh) unless exudation gave
   * weights. */
  weights: Float64Array;
  /** The boundary faces, three vertex ids each, counter-clockwise seen from outside: each facet
   * (see `triangleFacets`) is the union of some of them. */
  boundary: Uint32Array;
  /** Per boundary face, the facet it lies in (2^32 - 1: none, only in an incomplete mesh). */
  boundaryFaces: Uint32Array;
  /** Per input triangle, its facet: exactly coplanar neighbouring triangles form one facet (as
   * TetGen merges them), each triangle its own with `mergeCoplanar: false`. */
  triangleFacets: Uint32Array;
  /** The input edges: the edges between two facets (a flat edge, such as the diagonal of a cube's
   * face, is inside a facet and not one), two vertex ids each (ids of the surface), smaller first. */
  edges: Uint32Array;
  /** The subsegments: the boundary edges lying on an input edge, two vertex ids each, grouped by
   * input edge in the order of `edges`, each group chained from the edge's first vertex to its
   * second (in a complete mesh). */
  subsegments: Uint32Array;
  /** Per vertex, the input feature it lies on, by its index in `FEATURE_KINDS`: 0 an input vertex
   * (the surface's vertices), 1 the interior of an input edge, 2 the interior of a facet, 3 the
   * interior of the domain. Decided by the mesher where it puts the point, not measured. */
  featureKinds: Uint8Array;
  /** Per vertex, which feature: the surface's vertex id (a corner), the index of the edge in
   * `edges` (edge: pair `edges[2 i], edges[2 i + 1]`), the facet (see `triangleFacets`), or
   * 2^32 - 1 (interior). */
  featureIndices: Uint32Array;
  report: Mesh3dReport;
}

/**
 * Tetrahedral mesh of the solid bounded by `surface` (a `Surface`: x, y, z per vertex, three
 * vertex ids per triangle, counter-clockwise seen from outside): Delaunay refinement (boundary
 * recovery by Steiner points, circumcentres of tetrahedra over `radiusEdge` or `maxVolume`), then
 * sliver removal (ODT, perturbation, exudation, in CGAL's order). The tetrahedra are positively
 * oriented and fill the solid exactly: their boundary faces tile the input triangles, their volume
 * is the surface's up to rounding. The surface's vertices keep their ids. Deterministic. Extra fields of `surface` (a reconstruction's
 * report) are ignored; the input arrays are not modified.
 *
 * Throws an Error naming the problem: `surface.vertices` (length not a multiple of 3, NaN,
 * Infinity, outside the exact predicates' range, a vertex in no triangle), `surface.triangles` (ids
 * out of range, degenerate triangles, not closed, not a 2-manifold, flipped or inward faces,
 * self-intersection: with the triangle ids), `options.<name>` (unknown, wrong type, out of range).
 */
export function mesh3d(surface: Surface, options?: Mesh3dOptions): Mesh3dResult {
  assertReady();
  if (surface == null || typeof surface !== 'object') throw new Error('surface: expected { vertices, triangles }');
  const vertices = asFloat64(surface.vertices, 'surface.vertices');
  const triangles = asIds(surface.triangles, 'surface.triangles');
  let rest: Omit<Mesh3dOptions, 'onProgress'> | undefined = options;
  let report: ((stage: string, done: number, total: number) => void) | undefined;
  if (options != null && typeof options === 'object' && 'onProgress' in options) {
    const { onProgress, ...others } = options;
    rest = others;
    if (onProgress !== undefined) {
      if (typeof onProgress !== 'function') throw new Error('options.onProgress: expected a function');
      report = (stage, done, total) => onProgress({ stage, done, total });
    }
  }
  const m = raw.mesh3d(vertices, triangles, plain(rest), report);
  try {
    return {
      vertices: m.takeVertices(),
      tetrahedra: m.takeTetrahedra(),
      weights: m.takeWeights(),
      neighbors: m.takeNeighbors(),
      boundary: m.takeBoundary(),
      boundaryFaces: m.takeBoundaryFaces(),
      triangleFacets: m.takeTriangleFacets(),
      edges: m.takeEdges(),
      subsegments: m.takeSubsegments(),
      featureKinds: m.takeFeatureKinds(),
      featureIndices: m.takeFeatureIndices(),
      report: m.report() as Mesh3dReport,
    };
  } finally {
    m.free();
  }
}
