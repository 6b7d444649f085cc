// Per-triangle measures of a 2D mesh: the angles of each triangle, its smallest angle (what
// `quality` summarises over the mesh, one value per triangle, for colouring).

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { asFloat64, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';

/** The three angles (degrees) of each triangle (three vertex ids each into `vertices`, x, y each),
 * at its corners in the order given, either orientation; a degenerate triangle has 0, 0 and 180. */
export function triangleAngles(vertices: Coords, triangles: ArrayLike<number>): Float64Array {
  assertReady();
  return raw.triangleAngles(asFloat64(vertices, 'vertices'), asIds(triangles, 'triangles'));
}

/** The smallest angle (degrees) of each triangle. */
export function minAngles(vertices: Coords, triangles: ArrayLike<number>): Float64Array {
  assertReady();
  return raw.minAngles(asFloat64(vertices, 'vertices'), asIds(triangles, 'triangles'));
}
