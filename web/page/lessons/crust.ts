// Lesson "The crust, step by step": Voronoi diagram of the samples, keep its vertices, Delaunay of
// samples and Voronoi vertices together, keep the sample-sample edges; the 0.4 and 0.25 theorems
// shown by counting missing and extra edges as epsilon moves.

import { crust, Delaunay, palette, fade, type Sample, type CrustResult } from 'crustmesh';
import { WORLD_HEIGHT, WORLD_WIDTH, type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve, truthEdges, compareEdges, dashed } from '../curves.js';

/** Pointer distance (CSS pixels) within which a press grabs a sample. */
const GRAB_RADIUS_PX = 10;
/** The size of the random sample (the page benchmark drags one of its points: bench/page-drag.mjs). */
const RANDOM_ON_CURVE = 5000;

/** `n` points at uniformly random arc lengths along a closed polyline, in their order along it. */
function randomOnCurve(dense: Float64Array, n: number): Float64Array {
  const m = dense.length / 2;
  const at = new Float64Array(m + 1);
  for (let i = 0; i < m; i++) {
    const j = (i + 1) % m;
    at[i + 1] = at[i] + Math.hypot(dense[2 * j] - dense[2 * i], dense[2 * j + 1] - dense[2 * i + 1]);
  }
  const ts = Array.from({ length: n }, () => Math.random() * at[m]).sort((a, b) => a - b);
  const out = new Float64Array(2 * n);
  let i = 0;
  ts.forEach((t, k) => {
    while (i < m - 1 && at[i + 1] < t) i++;
    const j = (i + 1) % m;
    const f = (t - at[i]) / (at[i + 1] - at[i] || 1);
    out[2 * k] = dense[2 * i] + f * (dense[2 * j] - dense[2 * i]);
    out[2 * k + 1] = dense[2 * i + 1] + f * (dense[2 * j + 1] - dense[2 * i + 1]);
  });
  return out;
}

const STEPS: [string, string][] = [
  ['1', '1. the samples'],
  ['2', '2. their Voronoi diagram'],
  ['3', '3. keep the Voronoi vertices'],
  ['4', '4. Delaunay of samples and vertices'],
  ['5', '5. keep the sample-sample edges'],
];

export const crustLesson: Lesson = {
  id: 'crust',
  title: 'The crust, step by step',
  chapter: 'reconstruction',
  idea:
    '<b>Crust</b> (Amenta, Bern, Eppstein): compute the Voronoi diagram of the samples S, keep its vertices V (they ' +
    'approximate the medial axis), triangulate S and V together, and keep the edges between two samples. Voronoi ' +
    'vertices block the Delaunay edges that cut across the shape. <b>Theorems:</b> for a 0.4-sample every curve edge is ' +
    'in the crust (no dashed orange edge: none missing); for a 0.25-sample every crust edge is a curve edge (no thick ' +
    'vermillion edge: none extra). Step through the algorithm, then move &epsilon;; drag a sample off the curve.',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('rose');
    const picker = curvePicker(host, state);
    let eps = 0.3;
    let step = 5;
    let sample: Sample = state.features.sample(eps);
    let result: CrustResult = crust(sample.points);
    let cmp = compareEdges(result.edges, truthEdges(sample.curve));
    const scene = host.scene.order('cells', 'combined', 'curve', 'right', 'missing', 'extra', 'vertices', 'samples');

    /**
     * Points reconstructed instead of an epsilon-sample of the curve: from a file (no truth to compare
     * with: `curve` null), or samples in their order along the curve (random ones, or a sample with a
     * point dragged): the truth is the polygon through them in that order.
     */
    let custom: { points: Float64Array; curve: Uint32Array | null } | null = null;
    /** The sample being dragged, or -1. */
    let dragging = -1;

    /** The Voronoi vertices V of the samples (the circumcentres of Del(S), which the crust returns),
     * and Del(S) as a `Delaunay` for the Voronoi cells, built only when a step draws them. */
    let voronoiVertices: Float64Array = new Float64Array(0);
    let cells: Delaunay | null = null;

    /**
     * The crust of `points`. Del(S u V) is computed (the staged crust, `stages`) only when step 4
     * shows it: the one-step crust gives the same edges (tested) at a fraction of the cost, which is
     * what a drag of a sample of thousands needs; V comes with it, from the crust's own Del(S).
     */
    function reconstruct(points: Float64Array): CrustResult {
      const r = crust(points, { delaunay: true, stages: step === 4 });
      voronoiVertices = r.voronoiVertices ?? new Float64Array(0);
      cells = null;
      return r;
    }

    function update() {
      const t0 = performance.now();
      if (custom) {
        const n = custom.points.length / 2;
        result = reconstruct(custom.points);
        sample = { points: custom.points, curve: custom.curve ?? new Uint32Array(n), vertex: new Uint32Array(n), complete: true };
        // Without a curve every edge counts as "right": there is nothing to tell right from wrong.
        cmp = custom.curve ? compareEdges(result.edges, truthEdges(custom.curve)) : { right: Array.from(result.edges), missing: [], extra: [] };
      } else {
        sample = state.features.sample(eps);
        result = reconstruct(sample.points);
        cmp = compareEdges(result.edges, truthEdges(sample.curve));
      }
      host.setStat('samples', 'samples', sample.points.length / 2);
      host.setStat('voronoi-vertices', 'Voronoi vertices', voronoiVertices.length / 2);
      host.setStat('edges', 'crust edges', result.edges.length / 2);
      const truth = !custom || custom.curve !== null;
      host.setStat('missing', 'missing curve edges (dashed)', truth ? cmp.missing.length / 2 : '-');
      host.setStat('extra', 'extra edges (thick)', truth ? cmp.extra.length / 2 : '-');
      host.setStat('update-ms', 'crust (ms)', (performance.now() - t0).toFixed(1));
      host.redraw();
    }
    /** Reconstructs points from a file (or a link); the library's message if it cannot. */
    function useLoaded(points: Float64Array, curve: Uint32Array | null = null): void {
      const before = custom;
      custom = { points, curve };
      try {
        update();
      } catch (e) {
        custom = before;
        update();
        host.message(`these points cannot be reconstructed: ${e instanceof Error ? e.message : String(e)}`);
      }
    }
    state.onChange(() => {
      custom = null; // another curve: back to its samples
      update();
    });

    host.onFrame = () => {
      if (custom && !custom.curve) scene.clear('curve');
      else drawCurve(host, state, picker, fade(colors.ink, step >= 5 ? 0.25 : 0.15));
      for (const l of ['cells', 'combined', 'right', 'missing', 'extra', 'vertices', 'samples']) scene.clear(l);
      const stages = result.stages;
      if (step >= 2 && step <= 3) {
        cells ??= new Delaunay(sample.points);
        const v = cells.voronoi([-WORLD_WIDTH, -WORLD_HEIGHT, 2 * WORLD_WIDTH, 2 * WORLD_HEIGHT]);
        scene.polygons('cells', v.cellCoords, v.offsets, { stroke: fade(colors.voronoi, 0.8), width: 1 });
      }
      if (step >= 3) scene.points('vertices', voronoiVertices, { color: step >= 5 ? fade(colors.voronoi, 0.35) : colors.voronoi, radius: 2.5 });
      if (stages && step === 4) scene.edges('combined', stages.combined.coords, stages.combined, { color: fade(colors.edge, 0.55), width: 1 });
      if (step >= 5) {
        scene.segments('right', sample.points, cmp.right, { color: colors.edge, width: 2.5 });
        // Missing and extra edges differ by more than colour: missing ones dashed, extra ones thick.
        const dash = dashed(sample.points, cmp.missing, 6 * host.worldPerPixel, 4 * host.worldPerPixel);
        scene.segments('missing', dash.coords, dash.ids, { color: colors.circle, width: 2.5 });
        scene.segments('extra', sample.points, cmp.extra, { color: colors.point, width: 4 });
      }
      scene.points('samples', sample.points, { color: colors.ink, radius: step >= 5 ? 2 : 3 });
    };

    host.select('step', 'step', STEPS, String(step), (v) => {
      const staged = (step === 4) !== (Number(v) === 4);
      step = Number(v);
      if (staged) update();
      else host.redraw();
    });
    host.slider('epsilon', 'epsilon', 0.05, 1.2, 0.01, eps, (v) => {
      eps = v;
      custom = null; // a new sample of the curve
      update();
    });
    host.button('random-on-curve', `${RANDOM_ON_CURVE} random points on the curve`, () => {
      const points = randomOnCurve(state.curve.points, RANDOM_ON_CURVE);
      useLoaded(points, new Uint32Array(points.length / 2));
    });

    // Drag a sample: the crust is recomputed at every move (the samples keep their order along the
    // curve, so the missing and extra edges still compare with the polygon through them).
    host.listen(host.canvas, 'pointerdown', (e) => {
      if (picker.drawing() || e.button !== 0) return;
      const [x, y] = host.worldOf(e);
      const p = sample.points;
      let [best, bestD] = [-1, (GRAB_RADIUS_PX * host.worldPerPixel) ** 2];
      for (let i = 0; i < p.length; i += 2) {
        const d = (p[i] - x) ** 2 + (p[i + 1] - y) ** 2;
        if (d <= bestD) [best, bestD] = [i / 2, d];
      }
      if (best < 0) return;
      if (!custom) custom = { points: Float64Array.from(sample.points), curve: Uint32Array.from(sample.curve) };
      dragging = best;
      host.canvas.setPointerCapture(e.pointerId);
    });
    host.listen(host.canvas, 'pointermove', (e) => {
      if (dragging < 0 || !custom) return;
      const [x, y] = host.worldOf(e);
      custom.points[2 * dragging] = x;
      custom.points[2 * dragging + 1] = y;
      update();
    });
    const drop = () => {
      dragging = -1;
    };
    host.listen(host.canvas, 'pointerup', drop);
    host.listen(host.canvas, 'pointercancel', drop);
    host.offer({
      accepts: ['points'],
      load(data, name) {
        if (data.kind !== 'points') return;
        useLoaded(data.points);
        if (custom?.points === data.points) host.message(`${name}: ${data.points.length / 2} points; their crust (no curve to compare with: move epsilon or pick a curve to go back)`);
      },
      // The crust as a PSLG: the samples and the edges kept.
      mesh: () => ({ dimension: 2, vertices: sample.points, triangles: [], segments: result.edges }),
      getState: () => (custom ? { points: Array.from(custom.points), ...(custom.curve ? { curve: Array.from(custom.curve) } : {}) } : undefined),
      setState(s) {
        const points = (s as { points?: unknown } | null)?.points;
        if (!Array.isArray(points) || points.length % 2 !== 0 || !points.every((v) => typeof v === 'number' && Number.isFinite(v))) {
          host.message('the link\u2019s points are not a list of x, y numbers');
          return;
        }
        const curve = (s as { curve?: unknown }).curve;
        const ids = Array.isArray(curve) && curve.length === points.length / 2 && curve.every((v) => Number.isInteger(v) && v >= 0) ? Uint32Array.from(curve) : null;
        useLoaded(Float64Array.from(points), ids);
      },
    });
    update();
    return { unmount: () => state.free() };
  },
};
