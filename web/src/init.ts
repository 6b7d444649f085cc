// Loading the wasm module: one `await init()` before any other call, in Node 20+ and in browsers.

import initWasm from './wasm/crustmesh.js';
import { raw, wasmMemoryOf } from './raw.js';
import { registerBindings, isRegistered } from './backend.js';
import { resolveInput, type InitInput } from './load.js';

export type { InitInput };

let loading: Promise<void> | null = null;
let ready = false;

/** The module's memory (for zero-copy views of pixel buffers); valid after `init()`. A new
 * instance (after an internal error restarted the module, web/src/raw.ts) has a new memory: ask
 * again rather than keeping it. */
export function wasmMemory(): WebAssembly.Memory {
  assertReady();
  return wasmMemoryOf();
}

/**
 * Loads and instantiates the wasm module. Call once and await it before any other function;
 * later calls return the same promise. In Node the `.wasm` file is read from disk; in browsers it
 * is fetched relative to this module unless `input` says otherwise.
 */
export function init(input?: InitInput): Promise<void> {
  if (!loading) {
    loading = (async () => {
      const module_or_path = await resolveInput(input, () => new URL('./wasm/crustmesh_bg.wasm', import.meta.url));
      // wasm-bindgen keeps the compiled module: a restart after an internal error instantiates it
      // again, synchronously (web/src/raw.ts).
      await initWasm({ module_or_path: module_or_path as never });
      ready = true;
      registerBindings('full', raw);
    })();
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

/** Throws a clear error when a function is called before `init()` finished. */
export function assertReady(): void {
  if (!ready) {
    if (isRegistered('small')) {
      // Only 'crustmesh/delaunay' was initialised: its module holds the Delaunay family alone.
      throw new Error(
        "crustmesh: call `await init()` from 'crustmesh' before using this function (the init() of 'crustmesh/delaunay' loads only the Delaunay family)",
      );
    }
    throw new Error('crustmesh: call `await init()` before using the library');
  }
}
