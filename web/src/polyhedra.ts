// The inputs and measures of 3D meshing: the test polyhedra (closed, outward-oriented surfaces),
// their sharp edges, the quality of tetrahedra (dihedral angles, radius-edge ratios, the statistics
// of `mesh3d`'s report) and circumcentres in 3D. Arrays as in space.ts: flat, not reordered.

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { asFloat64, show, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';
import type { Surface } from './space.js';
import type { TetQuality } from './mesh3d.js';

/** The test domains of 3D meshing. */
export type PolyhedronKind = 'cube' | 'octahedron' | 'icosphere' | 'torus' | 'wedge';

/** The parameters of `polyhedron`, by kind (each optional, its default in brackets). */
export interface PolyhedronParams {
  /** cube: the side [1]; the cube is [0, size]^3. */
  size?: number;
  /** octahedron: the distance of the vertices from the origin [1]; icosphere: the sphere's radius [1]. */
  radius?: number;
  /** icosphere: how many times each triangle of the icosahedron is split in four, 0 to 7 [1]. */
  subdivisions?: number;
  /** torus (about the z axis): the radius of the centre circle [1] and of the tube [0.4], below it. */
  majorRadius?: number;
  minorRadius?: number;
  /** torus: quads around the z axis [12] and around the tube [6], each at least 3. */
  majorSegments?: number;
  minorSegments?: number;
  /** wedge: the interior dihedral angle of its edge along the y axis, degrees in (0, 180) [30]. */
  angle?: number;
}

/** A closed polyhedron: a `Surface` (outward by the right-hand rule) and its volume. */
export interface Polyhedron extends Surface {
  /** The enclosed volume (positive). */
  volume: number;
}

const PARAMS: Record<PolyhedronKind, [keyof PolyhedronParams, number][]> = {
  cube: [['size', 1]],
  octahedron: [['radius', 1]],
  icosphere: [['radius', 1], ['subdivisions', 1]],
  torus: [['majorRadius', 1], ['minorRadius', 0.4], ['majorSegments', 12], ['minorSegments', 6]],
  wedge: [['angle', 30]],
};

/**
 * One of the test domains of 3D meshing, as the Rust core builds them (`crustmesh::polyhedron`),
 * checked as `mesh3d` checks its input: the cube [0, size]^3 (8 vertices, 12 triangles), the regular
 * octahedron, the icosphere (`20 * 4^subdivisions` triangles on the sphere about the origin), the
 * torus (`2 majorSegments minorSegments` triangles) and the wedge (a triangular prism from y = 0 to
 * 1 whose edge from vertex 0 to vertex 3 has the interior dihedral angle `angle`, the other long
 * edges `(180 - angle) / 2`). Throws an Error naming `kind` or `params.<name>` (unknown, not a
 * number, out of range).
 */
export function polyhedron(kind: PolyhedronKind, params: PolyhedronParams = {}): Polyhedron {
  assertReady();
  if (!Object.hasOwn(PARAMS, kind)) {
    throw new Error(`kind: ${show(kind)}: expected "cube", "octahedron", "icosphere", "torus" or "wedge"`);
  }
  if (params == null || typeof params !== 'object') throw new Error('params: expected an object');
  const names = PARAMS[kind];
  for (const key of Object.keys(params)) {
    if (!names.some(([name]) => name === key)) {
      throw new Error(`params: unknown field \`${key}\` for ${kind}, expected ${names.map(([n]) => n).join(', ')}`);
    }
  }
  const values = names.map(([name, fallback]) => {
    const v = params[name] ?? fallback;
    if (typeof v !== 'number') throw new Error(`params.${name}: ${show(v)}: expected a number`);
    return v;
  });
  const p = raw.polyhedron(kind, Float64Array.from(values));
  try {
    return { vertices: p.takeVertices(), triangles: p.takeTriangles(), volume: p.volume() };
  } finally {
    p.free();
  }
}

/**
 * The creases of a closed surface: the edges whose interior dihedral angle (measured inside the
 * solid, in floating point: 90 at a cube's edge, 180 on a flat one, above 180 at a reflex edge) is
 * below `angleDegrees` or above `360 - angleDegrees`, in [0, 180]. Pairs of vertex ids, smaller
 * first, sorted. The surface is checked as `mesh3d` checks it (Errors name `surface.vertices`,
 * `surface.triangles` or `angle`).
 */
export function sharpEdges(surface: Surface, angleDegrees: number): Uint32Array {
  assertReady();
  if (surface == null || typeof surface !== 'object') throw new Error('surface: expected { vertices, triangles }');
  if (typeof angleDegrees !== 'number') throw new Error(`angle: ${show(angleDegrees)}: expected degrees`);
  return raw.sharpEdges(asFloat64(surface.vertices, 'surface.vertices'), asIds(surface.triangles, 'surface.triangles'), angleDegrees);
}

function tetArgs(vertices: Coords, tetrahedra: ArrayLike<number>): [Float64Array, Uint32Array] {
  return [asFloat64(vertices, 'vertices'), asIds(tetrahedra, 'tetrahedra')];
}

/** The six dihedral angles (degrees) of each tetrahedron (four vertex ids each into `vertices`, x,
 * y, z each), along its edges 01, 02, 03, 12, 13, 23: 0 or 180 for a flat one, 0 where a face has
 * no area. As `mesh3d` measures them (the same bits in every browser and natively). */
export function dihedralAngles(vertices: Coords, tetrahedra: ArrayLike<number>): Float64Array {
  assertReady();
  return raw.dihedralAngles(...tetArgs(vertices, tetrahedra));
}

/** The smallest dihedral angle (degrees) of each tetrahedron: below `sliverAngle`, `mesh3d`'s
 * report counts it as a sliver. */
export function minDihedrals(vertices: Coords, tetrahedra: ArrayLike<number>): Float64Array {
  assertReady();
  return raw.minDihedrals(...tetArgs(vertices, tetrahedra));
}

/** The radius-edge ratio (circumradius over shortest edge) of each tetrahedron; Infinity for a
 * flat one. */
export function radiusEdgeRatios(vertices: Coords, tetrahedra: ArrayLike<number>): Float64Array {
  assertReady();
  return raw.radiusEdgeRatios(...tetArgs(vertices, tetrahedra));
}

/** The quality statistics of any tetrahedra, as `mesh3d`'s report gives them (`TetQuality`),
 * slivers counted below `sliverAngle` degrees (default 15). */
export function tetQuality(vertices: Coords, tetrahedra: ArrayLike<number>, sliverAngle = 15): TetQuality {
  assertReady();
  if (typeof sliverAngle !== 'number') throw new Error(`sliverAngle: ${show(sliverAngle)}: expected degrees`);
  return raw.tetQuality(...tetArgs(vertices, tetrahedra), sliverAngle) as TetQuality;
}

/**
 * The circumcentre (x, y, z) of each cell of `corners` vertex ids: 3, triangles in 3D (the centre
 * of the circle through the three corners, in their plane: the centre of the smallest sphere
 * through them, a subface's equatorial sphere), or 4, tetrahedra (the centre of the sphere through
 * the four). Floating point; not finite for a degenerate cell.
 */
export function circumcenters3d(vertices: Coords, cells: ArrayLike<number>, corners: 3 | 4): Float64Array {
  assertReady();
  if (corners !== 3 && corners !== 4) throw new Error(`corners: ${show(corners)}: expected 3 (triangles) or 4 (tetrahedra)`);
  return raw.circumcenters3d(asFloat64(vertices, 'vertices'), asIds(cells, 'cells'), corners);
}
