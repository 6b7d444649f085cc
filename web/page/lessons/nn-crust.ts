// Lesson "NN-crust beside the crust": the same sample reconstructed both ways, side by side, with the
// errors of each counted as epsilon moves.

import { crust, nnCrust, palette, fade, type Sample } from 'crustmesh';
import { WORLD_WIDTH, type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, truthEdges, compareEdges, dashed } from '../curves.js';

export const nnCrustLesson: Lesson = {
  id: 'nn-crust',
  title: 'NN-crust beside the crust',
  chapter: 'reconstruction',
  idea:
    '<b>NN-crust</b> (Dey, Kumar): join every sample p to its nearest neighbour q, then to the nearest sample s on the ' +
    'other side (the angle qps at least 90&deg;). Both edges are Delaunay edges, found on the triangulation. It is exact ' +
    'for &epsilon; &lt; 1/3 and works in any dimension. Left: the crust; right: NN-crust, on the same sample. Move ' +
    '&epsilon; and compare where each one starts to fail (thick red: wrong edges, dashed orange: missed ones).',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('rose');
    curvePicker(host, state, false); // presets only: the picture is drawn at half size
    let eps = 0.3;
    let sample: Sample = state.features.sample(eps);
    let left = compareEdges(crust(sample.points).edges, truthEdges(sample.curve));
    let right = left;
    const scene = host.scene.order('curve', 'ok', 'missing', 'extra', 'samples', 'divider');

    // Two half-size copies of the picture side by side.
    const half = (pts: ArrayLike<number>, side: 0 | 1) => {
      const out = new Float64Array(pts.length);
      for (let i = 0; i < pts.length; i += 2) {
        out[i] = side * WORLD_WIDTH / 2 + pts[i] / 2;
        out[i + 1] = 150 + pts[i + 1] / 2;
      }
      return out;
    };

    function update() {
      sample = state.features.sample(eps);
      const truth = truthEdges(sample.curve);
      left = compareEdges(crust(sample.points).edges, truth);
      right = compareEdges(nnCrust(sample.points).edges, truth);
      host.setStat('samples', 'samples', sample.points.length / 2);
      host.setStat('crust-errors', 'crust: wrong + missed', `${left.extra.length / 2} + ${left.missing.length / 2}`);
      host.setStat('nn-errors', 'NN-crust: wrong + missed', `${right.extra.length / 2} + ${right.missing.length / 2}`);
      host.redraw();
    }
    state.onChange(update);

    host.onFrame = () => {
      for (const l of ['curve', 'ok', 'missing', 'extra', 'samples', 'divider']) scene.clear(l);
      ([[left, 0], [right, 1]] as const).forEach(([cmp, side]) => {
        const pts = half(sample.points, side);
        scene.polyline('curve', half(state.curve.points, side), true, { color: fade(colors.ink, 0.25), width: 1 });
        scene.segments('ok', pts, cmp.right, { color: colors.edge, width: 2 });
        const dash = dashed(pts, cmp.missing, 6 * host.worldPerPixel, 4 * host.worldPerPixel);
        scene.segments('missing', dash.coords, dash.ids, { color: colors.circle, width: 2.5 });
        scene.segments('extra', pts, cmp.extra, { color: colors.point, width: 4 });
        scene.points('samples', pts, { color: colors.ink, radius: 2.5 });
      });
      scene.polyline('divider', [WORLD_WIDTH / 2, 20, WORLD_WIDTH / 2, 580], false, { color: fade(colors.muted, 0.6), width: 1 });
    };

    host.slider('epsilon', 'epsilon', 0.05, 1.2, 0.01, eps, (v) => {
      eps = v;
      update();
    });
    update();
    return { unmount: () => state.free() };
  },
};
