// Lesson "Curve neighbours are Delaunay neighbours": for an epsilon-sample with epsilon < 1, every
// pair of samples adjacent along the curve is a Delaunay edge.

import { Delaunay, palette, fade, type Sample } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve, truthEdges, compareEdges, dashed } from '../curves.js';

export const delaunayNeighboursLesson: Lesson = {
  id: 'delaunay-neighbours',
  title: 'Curve neighbours are Delaunay neighbours',
  chapter: 'reconstruction',
  idea:
    '<b>Theorem.</b> If S is an &epsilon;-sample of a smooth curve with &epsilon; &lt; 1, two samples that are neighbours ' +
    'along the curve are neighbours in the Delaunay triangulation of S. (The disk through them centred on the curve ' +
    'between them meets the curve in one piece, so by the lemma it holds no medial-axis point, and it is empty.) So the ' +
    'curve we look for is made of Delaunay edges: <b>reconstruction = choosing the right Delaunay edges</b>. Raise ' +
    '&epsilon; past 1 and watch curve edges (green) drop out of the triangulation (red, dashed).',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('neck');
    const picker = curvePicker(host, state);
    let eps = 0.6;
    let sample: Sample = state.features.sample(eps);
    let delaunay = new Delaunay(sample.points);
    let found = { right: [] as number[], missing: [] as number[] };
    const scene = host.scene.order('curve', 'delaunay', 'good', 'bad', 'samples');

    function update() {
      sample = state.features.sample(eps);
      delaunay = new Delaunay(sample.points);
      const pairs: number[] = [];
      const t = delaunay.triangles;
      for (let e = 0; e < t.length; e++) pairs.push(t[e], t[e % 3 === 2 ? e - 2 : e + 1]);
      const c = compareEdges(pairs, truthEdges(sample.curve));
      found = { right: c.right, missing: c.missing };
      host.setStat('samples', 'samples', sample.points.length / 2);
      host.setStat('achieved', 'achieved epsilon', state.features.samplingEpsilon(sample.points).toFixed(3));
      host.setStat('missing', 'curve edges not in Delaunay', c.missing.length / 2);
      host.redraw();
    }
    state.onChange(update);

    host.onFrame = () => {
      drawCurve(host, state, picker, fade(colors.ink, 0.35));
      scene.clear('delaunay').clear('good').clear('bad').clear('samples');
      scene.edges('delaunay', sample.points, delaunay, { color: fade(colors.edge, 0.5), width: 1 });
      scene.segments('good', sample.points, found.right, { color: colors.voronoi, width: 3 });
      const dash = dashed(sample.points, found.missing, 6 * host.worldPerPixel, 4 * host.worldPerPixel);
      scene.segments('bad', dash.coords, dash.ids, { color: colors.point, width: 3 });
      scene.points('samples', sample.points, { color: colors.ink, radius: 3 });
    };

    host.slider('epsilon', 'epsilon', 0.1, 2, 0.01, eps, (v) => {
      eps = v;
      update();
    });
    update();
    return { unmount: () => state.free() };
  },
};
