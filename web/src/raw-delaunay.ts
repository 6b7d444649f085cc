// Internal to the package: the one door to the small module's raw bindings (the wasm of
// 'crustmesh/delaunay', crates/crustmesh-delaunay-wasm), every call guarded like the full
// module's (web/src/guard.ts), with its own instance counter.

import * as glue from './wasm-delaunay/crustmesh_delaunay.js';
import { guardGlue } from './guard.js';

type Glue = typeof glue;

const guard = guardGlue(glue);

/** The raw bindings, every call guarded. */
export const raw: Glue = guard.raw;

/** How many times the small module was restarted after an internal error (for tests). */
export function restarts(): number {
  return guard.restarts();
}
