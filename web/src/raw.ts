// Internal to the package: the one door to the full module's raw wasm-bindgen bindings, every
// call guarded (web/src/guard.ts: a panic becomes a plain `Error` and restarts the module).

import * as glue from './wasm/crustmesh.js';
import { guardGlue } from './guard.js';

type Glue = typeof glue;

const guard = guardGlue(glue);

/** The raw bindings, every call guarded. */
export const raw: Glue = guard.raw;

/** How many times the module was restarted after an internal error (for tests). */
export function restarts(): number {
  return guard.restarts();
}

let memory: WebAssembly.Memory | null = null;
let memoryInstance = -1;

/** The current instance's memory (it changes when the module is restarted). */
export function wasmMemoryOf(): WebAssembly.Memory {
  if (memory === null || memoryInstance !== guard.restarts()) {
    memory = raw.__crustmesh_memory() as WebAssembly.Memory;
    memoryInstance = guard.restarts();
  }
  return memory;
}
