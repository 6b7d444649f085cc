// The page's client of its worker (web/page/worker.ts): `jobs.run(kind, args, { onProgress })`
// posts a named job and returns a promise of its result. One worker, started on the first job,
// runs the jobs in order. Cancelling the running job terminates the worker (a wasm call cannot be
// interrupted otherwise); its promise rejects with a `JobCancelled`, the jobs queued behind it go
// to a fresh worker. The wasm module is compiled once and sent to every worker.

import * as crustmesh from 'crustmesh';
import { jobKinds, type JobArgs, type JobKind, type JobResult, type Progress } from './job-kinds.js';
import type { FromWorker, ToWorker } from './worker.js';

export type { Progress } from './job-kinds.js';

/** Why a job's promise was rejected without an error of its own. */
export type CancelReason = 'cancelled' | 'superseded' | 'left';

/** The rejection of a cancelled job: expected, to be handled quietly. */
export class JobCancelled extends Error {
  readonly reason: CancelReason;
  constructor(reason: CancelReason) {
    super(reason);
    this.name = 'JobCancelled';
    this.reason = reason;
  }
}

export interface RunOptions {
  /** Called with each progress message of the job. */
  onProgress?: (progress: Progress) => void;
}

interface Pending {
  kind: JobKind;
  args: unknown;
  onProgress?: (progress: Progress) => void;
  resolve(result: unknown): void;
  reject(error: Error): void;
}

export class Jobs {
  #worker: Worker | null = null;
  /** In the order posted: the first one is the one the worker is running. */
  readonly #pending = new Map<number, Pending>();
  #next = 1;
  #module: Promise<WebAssembly.Module> | null = null;
  /** Workers started so far (a cancellation starts a fresh one). */
  started = 0;

  /** Runs `kind` in the worker; rejects with the job's error, or a `JobCancelled`. */
  run<K extends JobKind>(kind: K, args: JobArgs<K>, options: RunOptions = {}): Promise<JobResult<K>> & { id: number } {
    const id = this.#next++;
    let entry!: Pending;
    const promise = new Promise<unknown>((resolve, reject) => {
      entry = { kind, args, onProgress: options.onProgress, resolve, reject };
    }) as Promise<JobResult<K>> & { id: number };
    promise.id = id;
    this.#pending.set(id, entry);
    this.#post(id, entry);
    return promise;
  }

  /** Whether a job is waiting or running. */
  get busy(): boolean {
    return this.#pending.size > 0;
  }

  /**
   * Cancels job `id` (every job without one). The running job is stopped by terminating the
   * worker; the others queued behind it are posted again to a fresh worker, started at once.
   */
  cancel(id?: number, reason: CancelReason = 'cancelled'): void {
    const ids = id === undefined ? [...this.#pending.keys()] : this.#pending.has(id) ? [id] : [];
    if (!ids.length) return;
    const running = this.#pending.keys().next().value;
    for (const i of ids) {
      const entry = this.#pending.get(i)!;
      this.#pending.delete(i);
      entry.reject(new JobCancelled(reason));
    }
    // A job queued behind the running one is dropped from the map: its result, if it comes, is ignored.
    if (running !== undefined && ids.includes(running)) {
      this.#worker?.terminate();
      this.#worker = null;
      for (const [i, entry] of this.#pending) this.#post(i, entry);
    }
  }

  #post(id: number, entry: Pending): void {
    const message: ToWorker = { id, kind: entry.kind, args: entry.args };
    this.#ensureWorker().postMessage(message);
  }

  #ensureWorker(): Worker {
    if (this.#worker) return this.#worker;
    const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    this.#worker = worker;
    this.started++;
    this.#module ??= WebAssembly.compileStreaming(fetch(new URL('../wasm/crustmesh_bg.wasm', import.meta.url)));
    this.#module.then(
      (module) => worker.postMessage({ module } satisfies ToWorker),
      (e: unknown) => this.#fail(worker, `the wasm module could not be compiled: ${e instanceof Error ? e.message : String(e)}`),
    );
    worker.addEventListener('message', (e: MessageEvent<FromWorker>) => {
      if (worker !== this.#worker) return;
      const data = e.data;
      const entry = this.#pending.get(data.id);
      if (!entry) return;
      if ('progress' in data) {
        entry.onProgress?.(data.progress);
        return;
      }
      this.#pending.delete(data.id);
      if ('result' in data) entry.resolve(data.result);
      else entry.reject(new Error(data.error));
    });
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      this.#fail(worker, `the page's worker failed: ${e.message || 'it could not be loaded'}`);
    });
    return worker;
  }

  /** The worker broke (not a job's error): every job fails, the next one starts a fresh worker. */
  #fail(worker: Worker, message: string): void {
    if (worker !== this.#worker) return;
    worker.terminate();
    this.#worker = null;
    const entries = [...this.#pending.values()];
    this.#pending.clear();
    for (const entry of entries) entry.reject(new Error(message));
  }
}

/** The page's jobs: one worker for every lesson (one lesson is shown at a time). */
export const jobs = new Jobs();

let here: ReturnType<typeof jobKinds> | null = null;

/** Runs `kind` on the main thread, synchronously (the comparison the "large set" demo offers). */
export function runHere<K extends JobKind>(kind: K, args: JobArgs<K>, options: RunOptions = {}): JobResult<K> {
  here ??= jobKinds(crustmesh);
  const job = here[kind] as (args: JobArgs<K>, progress: (p: Progress) => void) => JobResult<K>;
  return job(args, (p) => options.onProgress?.(p));
}
