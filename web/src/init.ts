// Loading the wasm module: one `await init()` before any other call, in Node 20+ and in browsers.

import initWasm from './wasm/crustmesh.js';
import { wasmMemoryOf } from './raw.js';
import { importNode } from './node-import.js';

/** What `init` accepts: nothing (find the .wasm next to this file), a URL or path, the bytes, a
 * `Response`, or a compiled `WebAssembly.Module`. */
export type InitInput =
  | string
  | URL
  | Request
  | Response
  | Promise<Response>
  | BufferSource
  | WebAssembly.Module;

let loading: Promise<void> | null = null;
let ready = false;

/** The module's memory (for zero-copy views of pixel buffers); valid after `init()`. A new
 * instance (after an internal error restarted the module, web/src/raw.ts) has a new memory: ask
 * again rather than keeping it. */
export function wasmMemory(): WebAssembly.Memory {
  assertReady();
  return wasmMemoryOf();
}

// Node is detected without depending on its type definitions.
const nodeProcess = (globalThis as { process?: { versions?: { node?: string } } }).process;
const isNode = nodeProcess?.versions?.node != null;

interface NodeFs {
  readFile(path: URL): Promise<Uint8Array>;
}
interface NodeUrl {
  pathToFileURL(path: string): URL;
}

async function readNodeFile(url: URL): Promise<Uint8Array> {
  // Node's fetch does not take file: URLs, so read the file.
  const fs = await importNode<NodeFs>('fs/promises');
  return fs.readFile(url);
}

async function resolveInput(input?: InitInput): Promise<unknown> {
  if (input === undefined) {
    const url = new URL('./wasm/crustmesh_bg.wasm', import.meta.url);
    return isNode && url.protocol === 'file:' ? readNodeFile(url) : url;
  }
  if (isNode) {
    if (input instanceof URL && input.protocol === 'file:') return readNodeFile(input);
    if (typeof input === 'string' && !/^[a-z][a-z0-9+.-]*:\/\//i.test(input)) {
      const { pathToFileURL } = await importNode<NodeUrl>('url');
      return readNodeFile(pathToFileURL(input));
    }
    if (typeof input === 'string' && input.startsWith('file:')) return readNodeFile(new URL(input));
  }
  return input;
}

/**
 * Loads and instantiates the wasm module. Call once and await it before any other function;
 * later calls return the same promise. In Node the `.wasm` file is read from disk; in browsers it
 * is fetched relative to this module unless `input` says otherwise.
 */
export function init(input?: InitInput): Promise<void> {
  if (!loading) {
    loading = (async () => {
      const module_or_path = await resolveInput(input);
      // wasm-bindgen keeps the compiled module: a restart after an internal error instantiates it
      // again, synchronously (web/src/raw.ts).
      await initWasm({ module_or_path: module_or_path as never });
      ready = true;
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
    throw new Error('crustmesh: call `await init()` before using the library');
  }
}
