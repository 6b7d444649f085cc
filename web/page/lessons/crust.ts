// Lesson "The crust, step by step": Voronoi diagram of the samples, keep its vertices, Delaunay of
// samples and Voronoi vertices together, keep the sample-sample edges; the 0.4 and 0.25 theorems
// shown by counting missing and extra edges as epsilon moves.

import { crust, Delaunay, palette, fade, type Sample, type CrustResult } from 'crustmesh';
import { WORLD_HEIGHT, WORLD_WIDTH, type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve, truthEdges, compareEdges } from '../curves.js';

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
    'in the crust (no blue edge missing); for a 0.25-sample every crust edge is a curve edge (no red edge). Step through ' +
    'the algorithm, then move &epsilon;.',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('rose');
    const picker = curvePicker(host, state);
    let eps = 0.3;
    let step = 5;
    let sample: Sample = state.features.sample(eps);
    let result: CrustResult = crust(sample.points, { stages: true });
    let cmp = compareEdges(result.edges, truthEdges(sample.curve));
    const scene = host.scene.order('cells', 'combined', 'curve', 'right', 'missing', 'extra', 'vertices', 'samples');

    /** Points from a file, reconstructed instead of a sample of the curve (no truth to compare with). */
    let loaded: Float64Array | null = null;

    function update() {
      if (loaded) {
        // Every edge counts as "right": there is no curve to tell right from wrong.
        result = crust(loaded, { stages: true });
        sample = { points: loaded, curve: new Uint32Array(loaded.length / 2), vertex: new Uint32Array(loaded.length / 2), complete: true };
        cmp = { right: Array.from(result.edges), missing: [], extra: [] };
      } else {
        sample = state.features.sample(eps);
        result = crust(sample.points, { stages: true });
        cmp = compareEdges(result.edges, truthEdges(sample.curve));
      }
      host.setStat('samples', 'samples', sample.points.length / 2);
      host.setStat('voronoi-vertices', 'Voronoi vertices', (result.stages?.voronoiVertices.length ?? 0) / 2);
      host.setStat('edges', 'crust edges', result.edges.length / 2);
      host.setStat('missing', 'missing curve edges', loaded ? '-' : cmp.missing.length / 2);
      host.setStat('extra', 'extra edges', loaded ? '-' : cmp.extra.length / 2);
      host.redraw();
    }
    /** Reconstructs points from a file (or a link); the library's message if it cannot. */
    function useLoaded(points: Float64Array): void {
      const before = loaded;
      loaded = points;
      try {
        update();
      } catch (e) {
        loaded = before;
        update();
        host.message(`these points cannot be reconstructed: ${e instanceof Error ? e.message : String(e)}`);
      }
    }
    state.onChange(() => {
      loaded = null; // another curve: back to its samples
      update();
    });

    host.onFrame = () => {
      if (loaded) scene.clear('curve');
      else drawCurve(host, state, picker, fade(colors.ink, step >= 5 ? 0.25 : 0.15));
      for (const l of ['cells', 'combined', 'right', 'missing', 'extra', 'vertices', 'samples']) scene.clear(l);
      const stages = result.stages;
      if (step >= 2 && step <= 3) {
        const v = new Delaunay(sample.points).voronoi([-WORLD_WIDTH, -WORLD_HEIGHT, 2 * WORLD_WIDTH, 2 * WORLD_HEIGHT]);
        scene.polygons('cells', v.cellCoords, v.offsets, { stroke: fade(colors.voronoi, 0.8), width: 1 });
      }
      if (stages && step >= 3) scene.points('vertices', stages.voronoiVertices, { color: step >= 5 ? fade(colors.voronoi, 0.35) : colors.voronoi, radius: 2.5 });
      if (stages && step === 4) scene.edges('combined', stages.combined.coords, stages.combined, { color: fade(colors.edge, 0.55), width: 1 });
      if (step >= 5) {
        scene.segments('right', sample.points, cmp.right, { color: colors.edge, width: 2.5 });
        scene.segments('missing', sample.points, cmp.missing, { color: colors.circle, width: 2, state: 'muted' });
        scene.segments('extra', sample.points, cmp.extra, { color: colors.point, width: 3 });
      }
      scene.points('samples', sample.points, { color: colors.ink, radius: step >= 5 ? 2 : 3 });
    };

    host.select('step', 'step', STEPS, String(step), (v) => {
      step = Number(v);
      host.redraw();
    });
    host.slider('epsilon', 'epsilon', 0.05, 1.2, 0.01, eps, (v) => {
      eps = v;
      loaded = null; // a new sample of the curve
      update();
    });
    host.offer({
      accepts: ['points'],
      load(data, name) {
        if (data.kind !== 'points') return;
        useLoaded(data.points);
        if (loaded === data.points) host.message(`${name}: ${data.points.length / 2} points; their crust (no curve to compare with: move epsilon or pick a curve to go back)`);
      },
      // The crust as a PSLG: the samples and the edges kept.
      mesh: () => ({ dimension: 2, vertices: sample.points, triangles: [], segments: result.edges }),
      getState: () => (loaded ? { points: Array.from(loaded) } : undefined),
      setState(s) {
        const points = (s as { points?: unknown } | null)?.points;
        if (!Array.isArray(points) || points.length % 2 !== 0 || !points.every((v) => typeof v === 'number' && Number.isFinite(v))) {
          host.message('the link\u2019s points are not a list of x, y numbers');
          return;
        }
        useLoaded(Float64Array.from(points));
      },
    });
    update();
    return { unmount: () => state.free() };
  },
};
