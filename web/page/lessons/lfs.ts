// Lesson "Local feature size": lfs(x) = the distance from x to the medial axis; a disk of radius
// lfs(x) follows the pointer along the curve.

import { palette, fade } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve } from '../curves.js';

export const lfsLesson: Lesson = {
  id: 'lfs',
  title: 'Local feature size',
  chapter: 'reconstruction',
  idea:
    'The <b>local feature size</b> lfs(x) of a curve point x is its distance to the medial axis. It is small where the ' +
    'curve bends sharply or comes close to another part of itself, large where it is flat and alone. It is ' +
    '1-Lipschitz: lfs(y) &le; lfs(x) + |xy|. Move the pointer near the curve: the disk of radius lfs(x) at the nearest ' +
    'curve point reaches the medial axis and no farther. (A polyline has lfs 0 at its corners; this is the lfs of the ' +
    'smooth curve the dense polyline stands for.)',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('neck');
    const picker = curvePicker(host, state);
    let axis = state.features.medialAxis();
    let values = state.features.atVertices();
    let at = 0;
    const scene = host.scene.order('axis', 'disk', 'curve', 'marks');

    function update() {
      axis = state.features.medialAxis();
      values = state.features.atVertices();
      at = Math.min(at, values.length - 1);
      let [lo, hi] = [Infinity, 0];
      for (const v of values) [lo, hi] = [Math.min(lo, v), Math.max(hi, v)];
      host.setStat('lfs-min', 'smallest lfs', lo.toFixed(1));
      host.setStat('lfs-max', 'largest lfs', hi.toFixed(1));
      show();
    }
    function show() {
      host.setStat('lfs-x', 'lfs(x)', values[at].toFixed(1));
      host.redraw();
    }
    state.onChange(update);

    host.onFrame = () => {
      drawCurve(host, state, picker, colors.ink);
      scene.clear('axis').clear('disk').clear('marks');
      scene.segments('axis', axis.vertices, axis.edges, { color: fade(colors.voronoi, 0.8), width: 1 });
      const p = state.curve.points;
      const [x, y] = [p[2 * at], p[2 * at + 1]];
      scene.circles('disk', [x, y, values[at]], { color: colors.circle, width: 2 });
      scene.points('marks', [x, y], { color: colors.point, radius: 5 });
    };

    host.listen(host.canvas, 'pointermove', (e) => {
      if (picker.drawing()) return;
      const [x, y] = host.worldOf(e);
      at = state.nearestVertex(x, y);
      show();
    });
    update();
    return { unmount: () => state.free() };
  },
};
