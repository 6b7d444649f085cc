// Internal to the package: the Delaunay family's door to wasm (triangulate, Delaunator, Delaunay,
// Voronoi, the predicates). Both entries give these the same
// functions: the full module (`init()` from 'crustmesh', web/src/init.ts) and the small one
// (`init()` from 'crustmesh/delaunay', web/src/delaunay-entry.ts) register their guarded bindings
// here, so that the Delaunay family's files import neither glue and the small entry's bundle
// holds no byte of the full one.
//
// Both modules compute the same results bit for bit (tests/delaunay-entry.test.mjs), so either
// may serve: the full module once its `init()` has resolved, else the small one. No object of
// the Delaunay family holds wasm memory (every result is a plain typed array, each raw result is
// freed before the call returns), so nothing made under one instance can reach the other.

/** A raw triangulation, taken once and freed. */
export interface RawTriangulationLike {
  takeTriangles(): Uint32Array;
  takeHalfedges(): Int32Array;
  takeHull(): Uint32Array;
  free(): void;
}

/** Raw Voronoi arrays, taken once and freed. */
export interface RawVoronoiLike {
  takeCircumcenters(): Float64Array;
  takeCellCoords(): Float64Array;
  takeOffsets(): Uint32Array;
  free(): void;
}

/** What each module gives the Delaunay family (both glues have these exports). */
export interface DelaunayBindings {
  triangulate(coords: Float64Array): RawTriangulationLike;
  voronoi(coords: Float64Array, triangles: Uint32Array, halfedges: Int32Array, hull: Uint32Array, bounds: Float64Array): RawVoronoiLike;
  orient2d(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number;
  incircle(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): number;
  dotSign(ax: number, ay: number, bx: number, by: number, px: number, py: number): number;
  circumcircle(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): Float64Array;
}

/** Which module: the full one ('crustmesh') or the small one ('crustmesh/delaunay'). */
export type ModuleName = 'full' | 'small';

const modules: Partial<Record<ModuleName, DelaunayBindings>> = {};

/** Called by each entry's `init()` once its module is instantiated. */
export function registerBindings(name: ModuleName, bindings: DelaunayBindings): void {
  modules[name] = bindings;
}

/** Whether this module's `init()` has resolved. */
export function isRegistered(name: ModuleName): boolean {
  return modules[name] !== undefined;
}

/** The bindings the Delaunay family calls: the full module's if it is ready, else the small one's;
 * a clear error when neither entry's `init()` has resolved. */
export function delaunayBackend(): DelaunayBindings {
  const b = modules.full ?? modules.small;
  if (b === undefined) {
    throw new Error("crustmesh: call `await init()` before using the library (from 'crustmesh', or from 'crustmesh/delaunay')");
  }
  return b;
}
