// The named jobs the page runs off the main thread (web/page/worker.ts) and, for comparison, on it
// (jobs.ts `runHere`): each a function of plain arguments that calls the package and reports its
// progress. Only type imports from 'crustmesh' here: the worker has no import map, so the package
// itself comes in as an argument (imported by URL in the worker, by name in the page).

import type * as Crustmesh from 'crustmesh';
import { random } from './random.js';
import type { Mesh2D, Mesh3dOptions, Mesh3dProgress, Mesh3dResult, OptimizeOptions, OptimizePhases, Pslg, Quality, Reconstruction3d, Surface, SurfaceShape } from 'crustmesh';

/** How far a job is: `done` of `total` steps, the current one named by `label`. */
export interface Progress {
  done: number;
  total: number;
  label: string;
}

/** The arguments and the result of each job kind. */
export interface JobTypes {
  /** One `mesh3d` call. */
  mesh3d: { args: { surface: Surface; options: Mesh3dOptions }; result: { mesh: Mesh3dResult; ms: number } };
  /** `mesh3d` once per named set of options (the stages of sliver removal), one step each. */
  mesh3dVariants: {
    args: { surface: Surface; variants: [key: string, options: Mesh3dOptions][] };
    result: { key: string; mesh: Mesh3dResult; ms: number }[];
  };
  /** A 3D reconstruction (the crust or the cocone) of given samples, or of samples of a shape. */
  reconstruct: {
    args: { method: 'crust' | 'cocone'; samples?: Float64Array; shape?: { surface: SurfaceShape; n: number; seed: number }; options?: Crust3dOrCocone };
    result: { samples: Float64Array; result: Reconstruction3d; ms: number };
  };
  /** Refinement alternating with smoothing (`optimize`). */
  optimize: { args: { pslg: Pslg; options: OptimizeOptions }; result: Mesh2D & { phases: OptimizePhases } };
  /** One refinement, then Lloyd and ODT from it, with the quality of the three. */
  refineThenSmooth: {
    args: { pslg: Pslg; minAngle: number; maxArea: number; maxSteiner: number; iterations: number };
    result: { meshes: Mesh2D[]; reports: Quality[] };
  };
  /** `n` random points in [0, width] x [0, height] (a seeded generator), triangulated. */
  randomTriangulation: {
    args: { n: number; seed: number; width: number; height: number };
    result: { points: number; triangles: number; hull: number; ms: number; generateMs: number };
  };
}

type Crust3dOrCocone = Crust3dOptions & CoconeOptions;
type Crust3dOptions = NonNullable<Parameters<typeof Crustmesh.crust3d>[1]>;
type CoconeOptions = NonNullable<Parameters<typeof Crustmesh.cocone>[1]>;

export type JobKind = keyof JobTypes;
export type JobArgs<K extends JobKind> = JobTypes[K]['args'];
export type JobResult<K extends JobKind> = JobTypes[K]['result'];
export type JobFunction<K extends JobKind> = (args: JobArgs<K>, progress: (p: Progress) => void) => JobResult<K>;

/** Points generated per progress step of `randomTriangulation`. */
const BATCH = 100_000;

/** The jobs, calling the package `pkg` (after its `init()`). */
export function jobKinds(pkg: typeof Crustmesh): { [K in JobKind]: JobFunction<K> } {
  return {
    mesh3d({ surface, options }, progress) {
      // The package's own steps: passes of refinement (of at most maxPasses), sweeps, rounds.
      const onProgress = (p: Mesh3dProgress) =>
        progress({ done: p.done, total: p.total, label: `mesh3d: ${p.stage}${p.stage === 'delaunay refinement' ? ' passes (at most)' : ''}` });
      const t0 = performance.now();
      const mesh = pkg.mesh3d(surface, { ...options, onProgress });
      return { mesh, ms: performance.now() - t0 };
    },

    mesh3dVariants({ surface, variants }, progress) {
      return variants.map(([key, options], k) => {
        progress({ done: k, total: variants.length, label: `mesh3d: ${key}` });
        // Within a variant: its stage and step, after the variants' count.
        const onProgress = (p: Mesh3dProgress) =>
          progress({ done: k, total: variants.length, label: `mesh3d: ${key}, ${p.stage} ${p.done + 1} of at most ${p.total}` });
        const t0 = performance.now();
        const mesh = pkg.mesh3d(surface, { ...options, onProgress });
        return { key, mesh, ms: performance.now() - t0 };
      });
    },

    reconstruct({ method, samples, shape, options }, progress) {
      progress({ done: 0, total: 2, label: 'samples' });
      const points = samples ?? pkg.surfaceSamples(shape!.surface, shape!.n, shape!.seed);
      progress({ done: 1, total: 2, label: method === 'crust' ? 'crust3d' : 'cocone' });
      const t0 = performance.now();
      const result = method === 'crust' ? pkg.crust3d(points, options) : pkg.cocone(points, options);
      return { samples: points, result, ms: performance.now() - t0 };
    },

    optimize({ pslg, options }, progress) {
      progress({ done: 0, total: 1, label: 'optimize' });
      return pkg.optimize(pslg, options);
    },

    refineThenSmooth({ pslg, minAngle, maxArea, maxSteiner, iterations }, progress) {
      const total = 4;
      progress({ done: 0, total, label: 'refine' });
      const dr = pkg.refine(pslg, { minAngle, maxArea, maxSteiner });
      progress({ done: 1, total, label: 'Lloyd' });
      const lloyd = pkg.lloyd(dr, { iterations, tolerance: 0 });
      progress({ done: 2, total, label: 'ODT' });
      const odt = pkg.odt(dr, { iterations, tolerance: 0 });
      progress({ done: 3, total, label: 'quality' });
      const meshes = [dr, lloyd, odt];
      return { meshes, reports: meshes.map((m) => pkg.quality(m)) };
    },

    randomTriangulation({ n, seed, width, height }, progress) {
      const steps = Math.ceil(n / BATCH);
      const total = steps + 1;
      const t0 = performance.now();
      const coords = new Float64Array(2 * n);
      const rand = random(seed);
      for (let s = 0; s < steps; s++) {
        progress({ done: s, total, label: 'random points' });
        for (let i = s * BATCH; i < Math.min(n, (s + 1) * BATCH); i++) {
          coords[2 * i] = rand() * width;
          coords[2 * i + 1] = rand() * height;
        }
      }
      progress({ done: steps, total, label: 'triangulate' });
      const t1 = performance.now();
      const t = pkg.triangulate(coords);
      const ms = performance.now() - t1;
      return { points: n, triangles: t.triangles.length / 3, hull: t.hull.length, ms, generateMs: t1 - t0 };
    },
  };
}

/** The transferable buffers of a result: those of its typed arrays, each once (none of wasm
 * memory: the package copies its results out). */
export function transferables(value: unknown, out = new Set<ArrayBuffer>(), seen = new Set<object>()): ArrayBuffer[] {
  if (value === null || typeof value !== 'object' || seen.has(value)) return [...out];
  seen.add(value);
  if (ArrayBuffer.isView(value)) {
    if (value.buffer instanceof ArrayBuffer && value.buffer.byteLength > 0) out.add(value.buffer);
  } else if (Array.isArray(value)) {
    for (const v of value) transferables(v, out, seen);
  } else {
    for (const v of Object.values(value)) transferables(v, out, seen);
  }
  return [...out];
}
