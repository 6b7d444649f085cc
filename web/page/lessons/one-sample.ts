// Lesson "A 1-sample is not enough": near epsilon = 1 the sample no longer says which Delaunay edges
// belong to the curve; the student slides where the sparsest possible sample starts and watches the
// crust fail.

import { crust, palette, fade, FeatureSize, type Sample } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, truthEdges, compareEdges, drawCurve, dashed, type Picker } from '../curves.js';

export const oneSampleLesson: Lesson = {
  id: 'one-sample',
  title: 'A 1-sample is not enough',
  chapter: 'reconstruction',
  idea:
    'The theorems need &epsilon; &lt; 1, and not by accident: at &epsilon; = 1 a sample can fit two different curves, and ' +
    'no algorithm can tell which one it came from. Here the rose is sampled as sparsely as a 1-sample may be, starting ' +
    'from the point the slider chooses; for many starts the crust joins samples that are not neighbours along the curve ' +
    '(thick red) and misses curve edges (dashed orange).',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('rose');
    const none: Picker = { drawing: () => false, stroke: () => [] };
    let start = 125;
    let eps = 0.98;
    let sample: Sample = state.features.sample(eps);
    let result = { right: [] as number[], extra: [] as number[], missing: [] as number[] };
    const scene = host.scene.order('curve', 'right', 'missing', 'extra', 'samples');

    function update() {
      // Rotate the curve so that the walk starts at vertex `start`.
      const p = state.curve.points;
      const n = p.length / 2;
      const rotated = new Float64Array(p.length);
      for (let k = 0; k < n; k++) {
        rotated[2 * k] = p[2 * ((start + k) % n)];
        rotated[2 * k + 1] = p[2 * ((start + k) % n) + 1];
      }
      const f = new FeatureSize({ points: rotated, closed: true });
      try {
        sample = f.sample(eps, { safety: 1 });
        host.setStat('achieved', 'achieved epsilon', state.features.samplingEpsilon(sample.points).toFixed(3));
      } finally {
        f.free();
      }
      result = compareEdges(crust(sample.points).edges, truthEdges(sample.curve));
      host.setStat('samples', 'samples', sample.points.length / 2);
      host.setStat('wrong', 'wrong crust edges', result.extra.length / 2);
      host.setStat('missed', 'missed curve edges', result.missing.length / 2);
      host.redraw();
    }

    host.onFrame = () => {
      drawCurve(host, state, none, fade(colors.ink, 0.3));
      scene.clear('right').clear('missing').clear('extra').clear('samples');
      scene.segments('right', sample.points, result.right, { color: colors.edge, width: 2 });
      const dash = dashed(sample.points, result.missing, 6 * host.worldPerPixel, 4 * host.worldPerPixel);
      scene.segments('missing', dash.coords, dash.ids, { color: colors.circle, width: 2.5 });
      scene.segments('extra', sample.points, result.extra, { color: colors.point, width: 4 });
      scene.points('samples', sample.points, { color: colors.ink, radius: 3.5 });
    };

    host.slider('start', 'start of the sample', 0, 1975, 25, start, (v) => {
      start = v;
      update();
    });
    host.slider('epsilon', 'epsilon', 0.8, 1, 0.01, eps, (v) => {
      eps = v;
      update();
    });
    update();
    return { unmount: () => state.free() };
  },
};
