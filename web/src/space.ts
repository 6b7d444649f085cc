// 3D: the Delaunay tetrahedralization, poles, surface reconstruction (the 3D crust and the cocone),
// evenly spread samples of the course's surfaces, and point-cloud / surface files.
//
// Flat arrays at the boundary: x, y, z per point, three vertex ids per triangle, four per
// tetrahedron. 3D triangles are not reordered (3D has no y-down convention): surfaces have outward
// normals by the right-hand rule (counter-clockwise seen from outside), tetrahedra positive volume.

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { assertReady } from './init.js';
import { asFloat64, isView, plain, show, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';

/** A triangulated surface in 3D (README.md): outward normals by the right-hand rule. */
export interface Surface {
  /** x, y, z per vertex. */
  vertices: Float64Array;
  /** Three vertex ids per triangle. */
  triangles: Uint32Array;
}

/** A tetrahedralization (`TetMesh`, README.md), with its hull and circumcentres. */
export interface TetMesh {
  /** x, y, z per point: a copy of the input (merged duplicates included, in no tetrahedron). */
  vertices: Float64Array;
  /**
   * Four vertex ids per tetrahedron, positively oriented: for (a, b, c, d),
   * `(b - a) . ((c - a) x (d - a)) > 0` (d lies on the side the right-hand normal of a, b, c points
   * to).
   */
  tetrahedra: Uint32Array;
  /** Entry `4 t + k`: the tetrahedron across the face opposite vertex k of tetrahedron t, -1 on the hull. */
  neighbors: Int32Array;
}

/** What `delaunay3d` returns. */
export interface Delaunay3d extends TetMesh {
  /** The hull triangles, three vertex ids each, outward normals by the right-hand rule. */
  hull: Uint32Array;
  /** x, y, z of each tetrahedron's circumcentre (the Voronoi vertices). */
  circumcenters: Float64Array;
}

/** The poles of 3D samples (Amenta, Bern and Kamvysselis): x, y, z per sample in each array. */
export interface Poles {
  /** p+, the farthest vertex of the sample's Voronoi cell; on the hull a finite stand-in outside it. */
  positive: Float64Array;
  /** p-, the farthest cell vertex on the other side of the sample from p+. */
  negative: Float64Array;
  /** The unit pole vector per sample, the normal estimate: a normal *line* (either sign), outward on
   * the hull; (0, 0, 0) for a sample with no cell. */
  normals: Float64Array;
  /** 1 per sample on the convex hull (unbounded Voronoi cell). */
  atInfinity: Uint8Array;
  /** The pole set, the approximate medial axis: x, y, z per pole. */
  poleSet: Float64Array;
}

/** What is measured on a reconstructed surface. */
export interface SurfaceReport {
  /** A closed, consistently oriented 2-manifold (no boundary loop, at least one triangle). */
  closed: boolean;
  /** A consistently oriented 2-manifold, possibly with boundary. */
  orientedManifold: boolean;
  /** Connected components (through shared edges). */
  components: number;
  /** V - E + F over the vertices used. */
  eulerCharacteristic: number;
  /** The genus of a closed connected surface (from V - E + F = 2 - 2g), else null. */
  genus: number | null;
  /** Edges with three or more triangles. */
  nonManifoldEdges: number;
  /** Vertices whose triangles form more than one fan. */
  nonManifoldVertices: number;
  /** The boundary (holes), one loop of vertex ids each, walked along the triangles' orientation. */
  boundaryLoops: Uint32Array[];
}

/** The steps of a 3D reconstruction, for the lessons. */
export interface Reconstruction3dStages {
  /** The poles of the samples. */
  poles: Poles;
  /** Candidate triangles (three sample ids each): for the crust, the triangles of Del(S u P)
   * spanned by samples; for the cocone, the Delaunay triangles whose dual Voronoi edge meets the
   * cocones of its three vertices. */
  candidates: Uint32Array;
  /** The candidates past the normal filter (the crust; equal to `candidates` for the cocone). */
  filtered: Uint32Array;
  /** What pruning sharp edges leaves (the manifold extraction then walks the outer surface). */
  pruned: Uint32Array;
}

/** A reconstructed surface. */
export interface Reconstruction3d extends Surface {
  /** The samples: a copy of the input. */
  vertices: Float64Array;
  /** Three sample ids per triangle, one orientation, outward on closed components. */
  triangles: Uint32Array;
  /** Sample ids in no triangle (duplicates, and samples where the reconstruction left a gap). */
  unused: Uint32Array;
  report: SurfaceReport;
  /** With `{ stages: true }`. */
  stages?: Reconstruction3dStages;
}

/** Options of `crust3d`. Angles in radians. */
export interface Crust3dOptions {
  /** Largest angle between a triangle's normal and the pole vector of each of its vertices
   * (default 3 pi / 8, 67.5 degrees; pi / 2 or more turns normal filtering off). Must be > 0. */
  normalAngle?: number;
  /** Gap around an edge above which it is sharp in the manifold extraction, in (pi, 2 pi]
   * (default 3 pi / 2). */
  sharpAngle?: number;
  /** Close the holes whose boundary loop has at most this many edges (a non-negative integer,
   * default 4; below 3: none), the small gaps where a surface triangle did not pass the filters. */
  closeHoles?: number;
  /** Keep the intermediate stages. */
  stages?: boolean;
}

/** Options of `cocone`. Angles in radians. */
export interface CoconeOptions {
  /** The cocone's half-angle around the estimated tangent plane, in (0, pi / 2) (default pi / 8). */
  theta?: number;
  /** As for `crust3d`: in (pi, 2 pi], default 3 pi / 2. */
  sharpAngle?: number;
  /** As for `crust3d`: default 4. */
  closeHoles?: number;
  /** Keep the intermediate stages. */
  stages?: boolean;
}

/** A smooth closed surface of the course: about the origin; the torus around the z axis. */
export type SurfaceShape =
  | { kind: 'sphere'; radius: number }
  | { kind: 'ellipsoid'; a: number; b: number; c: number }
  | { kind: 'torus'; major: number; minor: number };

/** Formats `readSurface` reads. */
export type SurfaceReadFormat = 'xyz' | 'ply' | 'off' | 'obj';
/** Formats `writeSurface` writes. */
export type SurfaceWriteFormat = 'off' | 'ply' | 'obj';

function polesFromRaw(p: wb.RawPoles): Poles {
  try {
    return {
      positive: p.takePositive(),
      negative: p.takeNegative(),
      normals: p.takeNormals(),
      atInfinity: p.takeAtInfinity(),
      poleSet: p.takePoleSet(),
    };
  } finally {
    p.free();
  }
}

/**
 * The 3D Delaunay tetrahedralization of `coords` (x, y, z per point): exact predicates, symbolic
 * perturbation for cospherical points (any input gives a valid Delaunay tetrahedralization),
 * deterministic. Duplicates are merged (the first copy kept, later ones in no tetrahedron); fewer
 * than four affinely independent points give no tetrahedra. Throws an Error naming `coords` and the
 * first bad index for NaN, Infinity, out-of-range values and a length not a multiple of 3.
 */
export function delaunay3d(coords: Coords): Delaunay3d {
  assertReady();
  const m = raw.delaunay3d(asFloat64(coords, 'coords'));
  try {
    return {
      vertices: m.takeVertices(),
      tetrahedra: m.takeTetrahedra(),
      neighbors: m.takeNeighbors(),
      hull: m.takeHull(),
      circumcenters: m.takeCircumcenters(),
    };
  } finally {
    m.free();
  }
}

/**
 * The poles of the samples `coords` (x, y, z per sample) through their Delaunay tetrahedralization:
 * the pole vectors estimate the normal lines, the pole set the medial axis. Errors as `delaunay3d`.
 */
export function poles(coords: Coords): Poles {
  assertReady();
  return polesFromRaw(raw.poles(asFloat64(coords, 'coords')));
}

function reconstructionFromRaw(r: wb.RawSurface3d): Reconstruction3d {
  try {
    const vertices = r.takeVertices();
    const triangles = r.takeTriangles();
    const unused = r.takeUnused();
    const ids = r.takeLoopIds();
    const offsets = r.takeLoopOffsets();
    const boundaryLoops: Uint32Array[] = [];
    for (let k = 0; k + 1 < offsets.length; k++) boundaryLoops.push(ids.slice(offsets[k], offsets[k + 1]));
    const genus = r.genus;
    const report: SurfaceReport = {
      closed: r.closed,
      orientedManifold: r.orientedManifold,
      components: r.components,
      eulerCharacteristic: r.eulerCharacteristic,
      genus: genus === undefined ? null : genus,
      nonManifoldEdges: r.nonManifoldEdges,
      nonManifoldVertices: r.nonManifoldVertices,
      boundaryLoops,
    };
    const out: Reconstruction3d = { vertices, triangles, unused, report };
    if (r.hasStages) {
      const p = r.takePoles();
      out.stages = {
        poles: p ? polesFromRaw(p) : emptyPoles(),
        candidates: r.takeCandidates(),
        filtered: r.takeFiltered(),
        pruned: r.takePruned(),
      };
    }
    return out;
  } finally {
    r.free();
  }
}

function emptyPoles(): Poles {
  return { positive: new Float64Array(), negative: new Float64Array(), normals: new Float64Array(), atInfinity: new Uint8Array(), poleSet: new Float64Array() };
}

/**
 * The 3D crust (Amenta, Bern and Kamvysselis): the triangles of Del(S u P) (samples and poles)
 * spanned by samples, normal-filtered, then a manifold extracted (sharp edges pruned, the outer
 * surface walked and oriented outward). For a dense sample of a smooth closed surface: a closed
 * manifold through every sample, of the surface's genus. Undersampling, sharp features and noise
 * leave holes (`report.boundaryLoops`) or unused samples.
 *
 * Throws an Error naming the problem: `coords` as `delaunay3d`, `options.normalAngle` (not a
 * positive finite angle), `options.sharpAngle` (outside (pi, 2 pi]), an unknown option or a wrong
 * type.
 */
export function crust3d(coords: Coords, options?: Crust3dOptions): Reconstruction3d {
  assertReady();
  return reconstructionFromRaw(raw.crust3d(asFloat64(coords, 'coords'), plain(options)));
}

/**
 * The cocone (Amenta, Choi, Dey and Leekha): the Delaunay triangles whose dual Voronoi edge meets
 * the cocones (the Voronoi cell minus a double cone of half-angle pi / 2 - theta around the pole
 * vector) of its three vertices, then the same manifold extraction as `crust3d`. One
 * tetrahedralization instead of two: faster than the crust.
 *
 * Throws an Error naming the problem: `coords` as `delaunay3d`, `options.theta` (outside
 * (0, pi / 2)), `options.sharpAngle` (outside (pi, 2 pi]), an unknown option or a wrong type.
 */
export function cocone(coords: Coords, options?: CoconeOptions): Reconstruction3d {
  assertReady();
  return reconstructionFromRaw(raw.cocone(asFloat64(coords, 'coords'), plain(options)));
}

/**
 * About `n` evenly spread samples (within a few percent of `n`) of a sphere, ellipsoid or torus: a
 * maximal Poisson-disk sample (spacing between r and about 2 r), x, y, z per sample, deterministic
 * for a given `seed` (a non-negative integer, default 0). Throws an Error naming `shape` (unknown
 * kind, a missing or unknown field, sizes out of range: positive, and minor < major for the
 * torus), `n` or `seed` (not a non-negative integer; n at most 10 million).
 */
export function surfaceSamples(shape: SurfaceShape, n: number, seed = 0): Float64Array {
  assertReady();
  if (typeof n !== 'number') throw new Error(`n: expected a number, got ${typeof n}`);
  if (typeof seed !== 'number') throw new Error(`seed: expected a number, got ${typeof seed}`);
  return raw.surfaceSamples(plain(shape), n, seed);
}

const READ_FORMATS: readonly string[] = ['xyz', 'ply', 'off', 'obj'];
const WRITE_FORMATS: readonly string[] = ['off', 'ply', 'obj'];

/**
 * Reads a point cloud or a triangle surface: `.xyz` (x y z lines), `.ply` (ASCII and binary, both
 * endians), `.off` or `.obj`; polygons are fan-triangulated keeping the file's orientation, a point
 * cloud has no triangles. `bytes` is the file's content (a string is encoded as UTF-8). Throws an
 * Error naming the line (`line 5: ...`) or, in a binary `.ply` body, the byte offset (`ply: byte
 * 1234: ...`) and what was expected: truncated files, wrong counts, non-numbers, non-finite values,
 * face ids out of range.
 */
export function readSurface(bytes: Uint8Array | string, format: SurfaceReadFormat): Surface {
  assertReady();
  if (!READ_FORMATS.includes(format)) {
    throw new Error(`format: ${show(format)}: expected "xyz", "ply", "off" or "obj"`);
  }
  let data: Uint8Array;
  if (typeof bytes === 'string') data = new TextEncoder().encode(bytes);
  else if (isView(bytes, Uint8Array)) data = bytes;
  else throw new Error('bytes: expected a Uint8Array or a string');
  const s = raw.readSurface(data, format);
  try {
    return { vertices: s.takeVertices(), triangles: s.takeTriangles() };
  } finally {
    s.free();
  }
}

/**
 * Writes a surface (or a point cloud: no triangles) as `.off`, ASCII `.ply` (double coordinates) or
 * `.obj` (1-based ids), with the shortest decimals that read back exactly: `readSurface` returns
 * the same arrays. Throws an Error naming `surface.vertices` or `surface.triangles` (length, a
 * non-finite coordinate, an id out of range) or `format`.
 */
export function writeSurface(surface: { vertices: Coords; triangles?: ArrayLike<number> }, format: SurfaceWriteFormat): string {
  assertReady();
  if (surface == null || typeof surface !== 'object') throw new Error('surface: expected { vertices, triangles }');
  if (!WRITE_FORMATS.includes(format)) {
    throw new Error(`format: ${show(format)}: expected "off", "ply" or "obj"`);
  }
  const vertices = asFloat64(surface.vertices, 'surface.vertices');
  const triangles = asIds(surface.triangles ?? new Uint32Array(), 'surface.triangles');
  return raw.writeSurface(vertices, triangles, format);
}
