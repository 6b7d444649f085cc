// Internal to the package: what both entries' `init()` accept and how it is read (Node reads
// files; browsers fetch), shared by 'crustmesh' (web/src/init.ts) and 'crustmesh/delaunay'.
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
  // Node's fetch does not take file: URLs, so read the file. The specifier is built at run time
  // so that bundlers for the browser do not try to resolve Node's built-ins.
  const fs = await importNode<NodeFs>('fs/promises');
  return fs.readFile(url);
}

/** What wasm-bindgen's init takes for `input`; `defaultUrl` when none: the .wasm next to the entry,
 * a `new URL` of a literal relative to `import.meta.url` written in the entry's own file, so that
 * bundlers find it. */
export async function resolveInput(input: InitInput | undefined, defaultUrl: () => URL): Promise<unknown> {
  if (input === undefined) {
    const url = defaultUrl();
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
