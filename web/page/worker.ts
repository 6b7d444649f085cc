// The page's module worker: the same npm package as the page, imported by URL (an import map does
// not apply inside workers), initialised from the compiled module the page sends first, then named
// jobs (job-kinds.ts) one after another: { id, kind, args } in; { id, progress } while it runs,
// { id, result } (its typed arrays transferred, not copied) or { id, error } out.

import type * as Crustmesh from 'crustmesh';
import { jobKinds, transferables, type JobKind, type Progress } from './job-kinds.js';

/** What the page posts: the compiled wasm module once, then jobs. */
export type ToWorker = { module: WebAssembly.Module } | { id: number; kind: JobKind; args: unknown };
/** What the worker posts back. */
export type FromWorker =
  | { id: number; progress: Progress }
  | { id: number; result: unknown }
  | { id: number; error: string };

/** The dedicated worker's global scope, as far as used here (the page's lib is DOM's). */
interface WorkerScope {
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
  addEventListener(type: 'message', listener: (e: MessageEvent<ToWorker>) => void): void;
}
const scope = self as unknown as WorkerScope;

/** The jobs, once the package is loaded; jobs posted before the module arrive wait for it. */
let haveModule!: (module: WebAssembly.Module) => void;
const kinds = new Promise<WebAssembly.Module>((resolve) => (haveModule = resolve)).then(load);

async function load(module: WebAssembly.Module): Promise<ReturnType<typeof jobKinds>> {
  const pkg = (await import(new URL('../index.js', import.meta.url).href)) as typeof Crustmesh;
  await pkg.init(module);
  return jobKinds(pkg);
}

scope.addEventListener('message', (e) => {
  const data = e.data;
  if ('module' in data) {
    haveModule(data.module);
    return;
  }
  const { id, kind, args } = data;
  // Jobs wait for the module; each then runs to its end in one task (the page cancels by
  // terminating the worker).
  void kinds
    .then((all) => {
      const job = all[kind] as (args: unknown, progress: (p: Progress) => void) => unknown;
      if (!job) throw new Error(`no job named ${JSON.stringify(kind)}`);
      const result = job(args, (progress) => scope.postMessage({ id, progress }));
      try {
        scope.postMessage({ id, result }, transferables(result));
      } catch {
        // A buffer that cannot be transferred (none is expected): copied instead.
        scope.postMessage({ id, result });
      }
    })
    .catch((error: unknown) => scope.postMessage({ id, error: error instanceof Error ? error.message : String(error) }));
});
