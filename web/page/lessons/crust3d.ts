// Lessons "The crust in 3D, step by step", "The cocone" and "The bunny": surface reconstruction from
// point clouds, with the stages of the algorithms and the manifold extraction's report. The
// sampling and the reconstructions run in the page's worker (host.compute); drawing stays here.

import { fade, palette, readSurface, type Reconstruction3d, type SurfaceShape, type View3d } from 'crustmesh';
import type { Lesson, LessonHost } from '../lesson.js';
import type { JobArgs } from '../job-kinds.js';
import { Stage3d, viewControls } from '../stage3d.js';

const SHAPES: Record<string, SurfaceShape> = {
  sphere: { kind: 'sphere', radius: 1 },
  ellipsoid: { kind: 'ellipsoid', a: 1.2, b: 0.8, c: 0.5 },
  torus: { kind: 'torus', major: 1, minor: 0.4 },
};

/** Shows a reconstruction's report as the lesson's numbers. */
function report(host: LessonHost, r: Reconstruction3d): void {
  host.setStat('triangles', 'triangles', r.triangles.length / 3);
  host.setStat('closed', 'closed manifold', r.report.closed ? 'yes' : 'no');
  host.setStat('genus', 'genus', r.report.genus ?? '-');
  host.setStat('boundary-loops', 'boundary loops (holes)', r.report.boundaryLoops.length);
  host.setStat('unused', 'unused samples', r.unused.length);
}

/** Boundary loops as segments (pairs of ids). */
function loopSegments(r: Reconstruction3d): number[] {
  const ids: number[] = [];
  for (const loop of r.report.boundaryLoops) {
    for (let i = 0; i < loop.length; i++) ids.push(loop[i], loop[(i + 1) % loop.length]);
  }
  return ids;
}

/** What a reconstruction's result tells the one who asked for it: it worked, or the library's error. */
interface Outcome {
  ok(): void;
  failed(error: Error): void;
}

/**
 * Offers a lesson's toolbar 3D point clouds from files (and links) and its surface for download.
 * `use` reconstructs a cloud instead of the lesson's own samples (in the worker) and says how it
 * went; when it fails, `use(null)` goes back to them and the library's message is shown. `loaded`
 * is the cloud in use, or null.
 */
function offerCloud(
  host: LessonHost,
  use: (points: Float64Array | null, outcome?: Outcome) => void,
  surface: () => Reconstruction3d | null,
  loaded: () => Float64Array | null,
): void {
  const take = (points: Float64Array, name: string) => {
    use(points, {
      ok: () => host.message(`${name}: ${points.length / 3} samples reconstructed (the lesson\u2019s drop-down or sample slider brings its own back)`),
      failed: (e) => {
        use(null);
        host.message(`${name}: these points cannot be reconstructed: ${e.message}`);
      },
    });
  };
  host.offer({
    accepts: ['cloud'],
    load(data, name) {
      if (data.kind === 'cloud') take(data.points, name);
    },
    // A cloud from a file goes into the link (too many points for an address: the toolbar keeps
    // the settings only).
    getState() {
      const c = loaded();
      return c ? { cloud: Array.from(c) } : undefined;
    },
    setState(state) {
      const c = (state as { cloud?: unknown } | null)?.cloud;
      if (Array.isArray(c) && c.length % 3 === 0 && c.every((v) => typeof v === 'number' && Number.isFinite(v))) take(Float64Array.from(c), 'the link\u2019s samples');
      else host.message('the link\u2019s samples are not a list of x, y, z numbers');
    },
    mesh: () => {
      const r = surface();
      return r ? { dimension: 3, vertices: r.vertices, triangles: r.triangles } : null;
    },
  });
}

const CRUST_STEPS: [string, string][] = [
  ['1', '1. the samples'],
  ['2', '2. their poles'],
  ['3', '3. Del(S u P): triangles of three samples'],
  ['4', '4. normal filtering'],
  ['5', '5. pruning sharp edges'],
  ['6', '6. walking the outer surface'],
];

export const crust3dLesson: Lesson = {
  id: 'crust-3d',
  title: 'The crust in 3D, step by step',
  chapter: 'reconstruction',
  idea:
    '<b>3D crust</b> (Amenta, Bern, Kamvysselis): compute the poles P of the samples S, tetrahedralize S and P ' +
    'together, keep the triangles whose three vertices are samples (the poles block the ones that cut through the ' +
    'shape), drop those whose normal is far from the pole vectors, then <b>extract a manifold</b>: remove triangles at ' +
    'sharp edges (a fold of more than 3&pi;/2, or a single triangle) and walk the outer surface, orienting it ' +
    'outward. Slivers put extra triangles among the candidates; the extraction chooses among them. Step through, ' +
    'and thin the sample until the surface breaks.',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape = 'torus';
    let n = 2000;
    let step = 6;
    let samples: Float64Array = new Float64Array();
    let result: Reconstruction3d | null = null;

    /** A point cloud from a file, reconstructed instead of samples of a surface. */
    let cloud: Float64Array | null = null;

    function compute(outcome?: Outcome) {
      const source: JobArgs<'reconstruct'> = cloud ? { method: 'crust', samples: cloud } : { method: 'crust', shape: { surface: SHAPES[shape], n, seed: 5 } };
      host.compute('reconstruct', { ...source, options: { stages: true } }, (r) => {
        [samples, result] = [r.samples, r.result];
        show();
        outcome?.ok();
      }, { label: 'crust3d', onError: outcome?.failed });
    }

    function show() {
      if (!result) return;
      const s = result.stages!;
      host.setStat('samples', 'samples', samples.length / 3);
      host.setStat('poles', 'poles', s.poles.poleSet.length / 3);
      host.setStat('candidates', 'candidate triangles', s.candidates.length / 3);
      host.setStat('filtered', 'after normal filtering', s.filtered.length / 3);
      host.setStat('pruned', 'after pruning', s.pruned.length / 3);
      report(host, result);
      stage.changed(true);
    }

    stage.onFill = (view: View3d) => {
      if (!result?.stages) return;
      const s = result.stages;
      const wire = { back: colors.highlight, wireframe: fade(colors.ink, 0.35) };
      if (step >= 3) {
        const triangles = step === 3 ? s.candidates : step === 4 ? s.filtered : step === 5 ? s.pruned : result.triangles;
        view.surface(samples, triangles, { color: colors.accent, ...wire, back: step === 6 ? colors.circle : null });
        if (step === 6) view.segments(samples, loopSegments(result), { color: colors.point, width: 2.5 });
      }
      view.points(samples, { color: colors.ink, radius: step >= 3 ? 1.2 : 2 });
      if (step === 2) {
        const inner: number[] = [];
        const q = s.poles.poleSet;
        for (let i = 0; i < q.length; i += 3) if (Math.hypot(q[i], q[i + 1], q[i + 2]) < 2) inner.push(q[i], q[i + 1], q[i + 2]);
        view.points(inner, { color: colors.point, radius: 2 });
      }
    };

    host.select('step', 'step', CRUST_STEPS, String(step), (v) => {
      step = Number(v);
      stage.changed();
    });
    host.select('shape', 'surface', [['sphere', 'sphere'], ['ellipsoid', 'ellipsoid'], ['torus', 'torus']], shape, (v) => {
      shape = v;
      cloud = null;
      compute();
    });
    host.slider('samples', 'samples', 200, 8000, 100, n, (v) => {
      n = v;
      cloud = null;
      compute();
    });
    viewControls(host, stage);
    offerCloud(host, (points, outcome) => {
      cloud = points;
      compute(outcome);
    }, () => result, () => cloud);
    compute();
    return { unmount: () => stage.free() };
  },
};

export const coconeLesson: Lesson = {
  id: 'cocone',
  title: 'The cocone',
  chapter: 'reconstruction',
  idea:
    'The <b>cocone</b> of a sample p is the part of its Voronoi cell that makes an angle of at least &pi;/2 &minus; ' +
    '&theta; with the pole line: the cell minus a double cone around the estimated normal, a slab around the tangent ' +
    'plane. <b>Cocone</b> (Amenta, Choi, Dey, Leekha) keeps the Delaunay triangles whose dual Voronoi edge meets the ' +
    'cocones of all three vertices, then extracts a manifold as the crust does: one tetrahedralization instead of two, ' +
    'and the first algorithm with a proof that the result is homeomorphic to the surface. Widen &theta; (default ' +
    '&pi;/8 = 22.5&deg;) to let in more candidates; narrow it until holes appear.',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape = 'ellipsoid';
    let n = 3000;
    let theta = 22.5;
    let candidates = false;
    let samples: Float64Array = new Float64Array();
    let result: Reconstruction3d | null = null;

    /** A point cloud from a file, reconstructed instead of samples of a surface. */
    let cloud: Float64Array | null = null;

    /** Reconstructs (in the worker) the samples the controls say: a loaded cloud or samples of the
     * surface (the same seed, so theta alone changes nothing else); `resample` re-frames the view. */
    function compute(resample: boolean, outcome?: Outcome) {
      const source: JobArgs<'reconstruct'> = cloud ? { method: 'cocone', samples: cloud } : { method: 'cocone', shape: { surface: SHAPES[shape], n, seed: 6 } };
      host.compute('reconstruct', { ...source, options: { theta: (theta * Math.PI) / 180, stages: true } }, (r) => {
        [samples, result] = [r.samples, r.result];
        host.setStat('samples', 'samples', samples.length / 3);
        host.setStat('candidates', 'candidate triangles', result.stages!.candidates.length / 3);
        report(host, result);
        stage.changed(resample);
        outcome?.ok();
      }, { label: 'cocone', onError: outcome?.failed });
    }

    stage.onFill = (view: View3d) => {
      if (!result) return;
      if (candidates) view.surface(samples, result.stages!.candidates, { color: colors.yellow, back: null, wireframe: fade(colors.ink, 0.3) });
      else view.surface(samples, result.triangles, { color: colors.accent, wireframe: fade(colors.ink, 0.25) });
      view.segments(samples, loopSegments(result), { color: colors.point, width: 2.5 });
      view.points(samples, { color: colors.ink, radius: 1.2 });
    };

    host.select('shape', 'surface', [['sphere', 'sphere'], ['ellipsoid', 'ellipsoid'], ['torus', 'torus']], shape, (v) => {
      shape = v;
      cloud = null;
      compute(true);
    });
    host.slider('theta', 'theta (deg)', 1, 60, 0.5, theta, (v) => {
      theta = v;
      compute(false);
    });
    host.slider('samples', 'samples', 200, 8000, 100, n, (v) => {
      n = v;
      cloud = null;
      compute(true);
    });
    offerCloud(host, (points, outcome) => {
      cloud = points;
      compute(true, outcome);
    }, () => result, () => cloud);
    host.toggle('candidates', 'candidates before manifold extraction', candidates, (on) => {
      candidates = on;
      stage.changed();
    });
    viewControls(host, stage);
    compute(true);
    return { unmount: () => stage.free() };
  },
};

/** The scans of web/data/points3d (bunny, horse; their acknowledgment in its README.md). */
const SCANS: [string, string][] = [['bunny', 'the Stanford bunny (5,295 samples)'], ['horse', 'the horse (5,014 samples)']];

export const bunnyLesson: Lesson = {
  id: 'bunny',
  title: 'The bunny',
  chapter: 'reconstruction',
  idea:
    'A real scan: the <b>Stanford bunny</b>, 5,295 unorganized samples. Real scans have holes where the scanner did not ' +
    'see (the bunny\u2019s base), noise and uneven density; the reconstruction interpolates the samples, keeps no ' +
    'non-manifold edge and one orientation, and reports the holes it leaves (red). Compare the crust and the cocone. ' +
    '<small>Data: the Stanford 3D Scanning Repository (Stanford University Computer Graphics Laboratory), decimated, as ' +
    'distributed with the CLANN project; the horse model likewise.</small>',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let scan = 'bunny';
    let method = 'cocone';
    let samples: Float64Array = new Float64Array();
    let result: Reconstruction3d | null = null;
    let alive = true;

    /** Counts the loads: a scan arriving after a newer one (or a file) is dropped. */
    let generation = 0;

    /** The samples when they came from a file (or a link), not a scan. */
    let fromFile: Float64Array | null = null;

    async function load() {
      const mine = ++generation;
      fromFile = null;
      host.message(`loading ${scan}...`);
      const response = await fetch(`web/data/points3d/${scan}.xyz`);
      if (!response.ok) throw new Error(`${scan}.xyz: ${response.status}`);
      const text = await response.text();
      if (!alive || mine !== generation) return;
      samples = readSurface(text, 'xyz').vertices;
      host.message('');
      compute(true);
    }

    function compute(reframe = false, outcome?: Outcome) {
      if (!samples.length) return;
      const mine = samples;
      host.compute('reconstruct', { method: method as 'crust' | 'cocone', samples: mine }, (r) => {
        // The worker's copy of the samples, to draw with the triangles.
        [samples, result] = [r.samples, r.result];
        host.setStat('samples', 'samples', samples.length / 3);
        host.setStat('ms', 'reconstruction (ms)', Math.round(r.ms));
        report(host, r.result);
        host.setStat('non-manifold-edges', 'non-manifold edges', r.result.report.nonManifoldEdges);
        stage.changed(reframe);
        outcome?.ok();
      }, { label: method === 'crust' ? 'crust3d' : 'cocone', onError: outcome?.failed });
    }

    stage.onFill = (view: View3d) => {
      if (!result) return;
      view.surface(samples, result.triangles, { color: colors.accent });
      view.segments(samples, loopSegments(result), { color: colors.point, width: 2.5 });
    };

    host.select('scan', 'scan', SCANS, scan, (v) => {
      scan = v;
      load().catch((e) => host.message(String(e)));
    });
    host.select('method', 'method', [['cocone', 'cocone'], ['crust', 'crust']], method, (v) => {
      method = v;
      compute();
    });
    viewControls(host, stage);
    offerCloud(host, (points, outcome) => {
      if (!points) {
        load().catch((e) => host.message(String(e)));
        return;
      }
      generation++;
      samples = fromFile = points;
      compute(true, outcome);
    }, () => result, () => fromFile);
    load().catch((e) => host.message(String(e)));
    return {
      unmount: () => {
        alive = false;
        stage.free();
      },
    };
  },
};
