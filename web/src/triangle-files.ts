// Triangle's file formats in 2D: `.node` (points), `.poly` (a PSLG: vertices, segments, holes,
// regions), plain `x y` point files read; `.node`, `.ele` and `.poly` written. The readers and
// writers are the core's (`crustmesh::formats::triangle`, the CLI's), so a file the page writes is
// one the CLI and Triangle read. Coordinates are the file's (Triangle's y points up).

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { asFloat64, asString, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';

/** Formats `readTriangle` reads. */
export type TriangleReadFormat = 'node' | 'poly' | 'xy';
/** Formats `writeTriangle` writes. */
export type TriangleWriteFormat = 'node' | 'ele' | 'poly';

/** What a Triangle file holds, as a PSLG (a point file: no segments, holes or regions). */
export interface TriangleFile {
  /** x, y per vertex. */
  vertices: Float64Array;
  /** Pairs of 0-based vertex ids. */
  segments: Uint32Array;
  /** x, y per hole seed. */
  holes: Float64Array;
  /** x, y, attribute, maximum area per region. */
  regions: Float64Array;
}

/**
 * Reads a `.node` file, a `.poly` file (with its own vertices: a `.poly` that lists 0 vertices
 * needs its `.node`, which this does not take) or plain `x y` lines. `#` starts a comment; fields
 * are separated by spaces, tabs or commas; the numbering starts where the file starts it (0 or 1),
 * ids come back 0-based. Throws an Error naming the line and what was expected there (`line 4:
 * expected x (a number), found "abc"`), a truncated file, or a segment naming a missing vertex.
 */
export function readTriangle(text: string, format: TriangleReadFormat): TriangleFile {
  assertReady();
  if (typeof text !== 'string') throw new Error('text: expected a string (the file content)');
  const f = raw.readTriangle(text, asString(format, 'format'));
  try {
    return { vertices: f.takeVertices(), segments: f.takeSegments(), holes: f.takeHoles(), regions: f.takeRegions() };
  } finally {
    f.free();
  }
}

/** Vertex ids as a Uint32Array (none when absent); throws an Error naming the first that is not one. */
function ids(a: ArrayLike<number> | undefined, argument: string): Uint32Array {
  return asIds(a ?? [], argument);
}

/**
 * Writes a mesh or a PSLG as Triangle does, numbered from 1: `node` its vertices, `ele` its
 * triangles (three 0-based ids each in, 1-based out), `poly` its vertices, segments and holes.
 * Coordinates are written with the shortest decimals that read back exactly. Throws an Error
 * naming `mesh.vertices` (odd length, a non-finite value), `mesh.triangles` or `mesh.segments` (an
 * id out of range), or `format`.
 */
export function writeTriangle(
  mesh: { vertices: Coords; triangles?: ArrayLike<number>; segments?: ArrayLike<number>; holes?: Coords },
  format: TriangleWriteFormat,
): string {
  assertReady();
  if (mesh == null || typeof mesh !== 'object') throw new Error('mesh: expected { vertices, triangles, segments, holes }');
  return raw.writeTriangle(
    asString(format, 'format'),
    asFloat64(mesh.vertices, 'mesh.vertices'),
    ids(mesh.triangles, 'mesh.triangles'),
    ids(mesh.segments, 'mesh.segments'),
    asFloat64(mesh.holes ?? [], 'mesh.holes'),
  );
}

/** Formats `writeTetMesh` writes. */
export type TetMeshWriteFormat = 'mesh' | 'node' | 'ele';

/**
 * Writes a tetrahedral mesh (a `TetMesh`, as `mesh3d` gives it), numbered from 1: `mesh` as
 * Medit's `.mesh` (vertices, the boundary triangles when given, tetrahedra), `node` its vertices and
 * `ele` its tetrahedra as TetGen's files (a `.node` and `.ele` pair TetGen and its viewers read).
 * Throws an Error naming `mesh.vertices` (a length not a multiple of 3, a non-finite value),
 * `mesh.tetrahedra` or `mesh.boundary` (an id out of range), or `format`.
 */
export function writeTetMesh(
  mesh: { vertices: Coords; tetrahedra: ArrayLike<number>; boundary?: ArrayLike<number> },
  format: TetMeshWriteFormat,
): string {
  assertReady();
  if (mesh == null || typeof mesh !== 'object') throw new Error('mesh: expected { vertices, tetrahedra, boundary }');
  return raw.writeTetMesh(asString(format, 'format'), asFloat64(mesh.vertices, 'mesh.vertices'), ids(mesh.tetrahedra, 'mesh.tetrahedra'), ids(mesh.boundary, 'mesh.boundary'));
}
