// Structured meshes, the course's gallery of alternatives to Delaunay refinement: a regular grid over
// the shape, a grid deformed onto it, the advancing front (with its steps, for a replay), and a
// quadtree triangulated (with its cells, for an overlay).

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { meshFromRaw, pslgParts } from './mesh-raw.js';
import { asString, plain } from './coords.js';
import type { Mesh2D, Pslg } from './mesh.js';

/**
 * Which structured mesh:
 * - `'grid'`: squares of side `size` over the bounding box, each split into two right triangles, kept
 *   when their centroid is strictly inside the domain. The boundary is a staircase (the lesson's
 *   point: a plain grid does not fit a shape). Its vertices are the grid nodes only (not the input's),
 *   its `segments` the staircase, with `segmentSources` 0xffffffff where an edge lies on no input
 *   segment.
 * - `'deformed'`: an n x m grid mapped onto a polygon without holes by transfinite (Coons)
 *   interpolation of four sides (corners: the vertices nearest the bounding box's corners), each quad
 *   split along its better diagonal. Throws for shapes with holes, and for shapes too far from a
 *   quadrilateral (the map folds over even after smoothing), e.g. an L-shape.
 * - `'advancingFront'`: near-equilateral triangles of edge about `size` grown inward from the
 *   boundary; stuck fronts are closed by a constrained Delaunay triangulation.
 * - `'quadtree'`: a 2:1 balanced quadtree, cells of `size` at the boundary grading to 8 `size`
 *   inside; its corners and the boundary resampled at `size`, constrained Delaunay triangulated.
 */
export type StructuredKind = 'grid' | 'deformed' | 'advancingFront' | 'quadtree';

/** Options of the structured meshes. */
export interface StructuredOptions {
  /** Target edge length. 0, negative or absent: the bounding box's diagonal / 30. */
  size?: number;
  /** The most triangles the size may ask for (default 1 000 000): more throws an error naming `size`. */
  maxTriangles?: number;
}

/** How an advancing-front step found its apex. */
export type FrontApex = 'existing' | 'new' | 'closure';

const APEX: FrontApex[] = ['existing', 'new', 'closure'];

/** The advancing front, triangle by triangle. */
export interface AdvancingFront {
  /** The final mesh: triangle k is step k. Its `segments` (the resampled boundary) are the initial
   * front. */
  mesh: Mesh2D;
  /** Three vertex ids per step, Delaunator's order (the same as `mesh.triangles`). */
  triangles: Uint32Array;
  /** Per step: an existing front vertex closed the triangle, a new vertex was placed, or the triangle
   * belongs to the final constrained triangulation of what the front left. */
  apex: FrontApex[];
}

/**
 * A structured mesh of a polygon with holes (`shape`: its segments must form disjoint closed rings;
 * the domain is what lies inside an odd number of rings, so hole seeds are optional, and must lie
 * outside the domain if given; `regions` are ignored: every attribute is 0).
 *
 * Guarantees: triangles in Delaunator's order, never flat; except for `'grid'`, the triangles cover
 * the domain exactly, every input vertex on a ring keeps its id and is a mesh vertex, and every input
 * segment is a chain of `segments` (the quadtree mesh is moreover constrained Delaunay). Quality is
 * measured in `stats` (minAngle, maxAngle, histogram), not bounded: the advancing front measured 26
 * degrees and more on a square, 22 on a disk; the deformed grid squeezes the cells at the corners of
 * round shapes (12 degrees on a disk).
 *
 * Throws an `Error` naming the problem: `shape` (not closed rings, holes or folding for `'deformed'`),
 * `holes` (a seed inside the domain), `size` (not finite, or beyond `maxTriangles`), `kind` (unknown),
 * and the PSLG checks of `constrained` (crossing or zero-length segments, NaN coordinates).
 */
export function structuredMesh(shape: Pslg, kind: StructuredKind, options?: StructuredOptions): Mesh2D {
  assertReady();
  const [v, s, h] = pslgParts(shape);
  return meshFromRaw(raw.structuredMesh(v, s, h, asString(kind, 'kind'), plain(options)));
}

/**
 * The advancing front with its steps, for a lesson's replay. The front before step 0 is
 * `mesh.segments` (the resampled boundary as directed edges u -> v); step k's triangle, read from
 * `triangles` in the order given, updates it edge by edge: for each of its edges u -> v, the front
 * edge v -> u is removed if present, otherwise u -> v is added. After the last step the front is empty.
 * Same shapes, options and errors as `structuredMesh(shape, 'advancingFront', options)`.
 */
export function advancingFront(shape: Pslg, options?: StructuredOptions): AdvancingFront {
  assertReady();
  const [v, s, h] = pslgParts(shape);
  const f = raw.advancingFrontSteps(v, s, h, plain(options));
  try {
    const mesh = meshFromRaw(f.takeMesh());
    const triangles = f.takeTriangles();
    const apex = Array.from(f.takeApex(), (a) => APEX[a]);
    return { mesh, triangles, apex };
  } finally {
    f.free();
  }
}

/**
 * The quadtree's leaves, x0, y0, x1, y1 per cell (all of them, over the square on the bounding box,
 * outside the domain too), sorted by level: the overlay of the `'quadtree'` lesson. Leaves sharing an
 * edge differ in size by at most a factor 2; leaves meeting the boundary are at most `size` wide.
 */
export function quadtreeCells(shape: Pslg, options?: StructuredOptions): Float64Array {
  assertReady();
  const [v, s, h] = pslgParts(shape);
  return raw.quadtreeCells(v, s, h, plain(options));
}
