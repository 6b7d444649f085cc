// 'crustmesh/delaunay': the Delaunay family alone, on its own small wasm module
// (crates/crustmesh-delaunay-wasm): Delaunator, Delaunay, Voronoi, triangulate and the exact
// predicates. `await init()` once, then every call is synchronous; the results are those of
// 'crustmesh', bit for bit.
//
// The two entries are independent instances, each with its own `init()`. Used together in one
// app, the Delaunay family runs on the full module once 'crustmesh' is initialised (the results
// being the same); a function of 'crustmesh' beyond this family, called when only this entry was
// initialised, throws an Error saying to call `init()` from 'crustmesh' (web/src/init.ts).

import initWasm from './wasm-delaunay/crustmesh_delaunay.js';
import { raw } from './raw-delaunay.js';
import { registerBindings } from './backend.js';
import { resolveInput, type InitInput } from './load.js';

export type { InitInput };
export { triangulate, Delaunator, type Triangulation } from './triangulate.js';
export { Delaunay } from './delaunay.js';
export { Voronoi, type Bounds, type CellPolygon } from './voronoi.js';
export { orient2d, incircle, dotSign, circumcircle } from './predicates.js';
export { Path, Polygon, type PathContext } from './path.js';
export { type Coords } from './coords.js';

let loading: Promise<void> | null = null;

/**
 * Loads and instantiates the small module. Call once and await it before any other function;
 * later calls return the same promise. In Node the `.wasm` file is read from disk; in browsers it
 * is fetched relative to this module unless `input` says otherwise (a URL or path, the bytes, a
 * `Response`, or a compiled `WebAssembly.Module`).
 */
export function init(input?: InitInput): Promise<void> {
  if (!loading) {
    loading = (async () => {
      const module_or_path = await resolveInput(input, () => new URL('./wasm-delaunay/crustmesh_delaunay_bg.wasm', import.meta.url));
      await initWasm({ module_or_path: module_or_path as never });
      registerBindings('small', raw);
    })();
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

export default init;
