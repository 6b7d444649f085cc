// Lesson "The lemma": a disk meeting the curve in two or more pieces contains a medial-axis point.
// The student drags the disk and changes its radius; the page counts the pieces and says whether
// the disk holds a medial-axis point.

import { palette, fade } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve } from '../curves.js';

/** Number of connected pieces of a closed polyline inside a disk (runs of vertices inside). */
export function piecesInside(points: Float64Array, cx: number, cy: number, r: number): number {
  const n = points.length / 2;
  const inside = (i: number) => (points[2 * i] - cx) ** 2 + (points[2 * i + 1] - cy) ** 2 < r * r;
  let pieces = 0;
  let all = true;
  for (let i = 0; i < n; i++) {
    const here = inside(i);
    all &&= here;
    if (here && !inside((i + n - 1) % n)) pieces++;
  }
  return all ? 1 : pieces;
}

export const lemmaLesson: Lesson = {
  id: 'lemma',
  title: 'The lemma: two pieces, a medial-axis point',
  chapter: 'reconstruction',
  idea:
    '<b>Lemma.</b> If a disk meets the curve in two or more connected pieces, it contains a point of the medial axis. ' +
    '(Proof idea: shrink the disk towards a point of one piece while it still meets another; the last disk touches the ' +
    'curve twice and is empty: its centre is on the medial axis.) So a disk free of the medial axis meets the curve in ' +
    'at most one piece. Drag the disk and change its radius: whenever the count reaches two, a medial-axis point is inside.',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('neck');
    const picker = curvePicker(host, state);
    let axis = state.features.medialAxis();
    let [cx, cy, r] = [450, 300, 60];
    let dragging = false;
    const scene = host.scene.order('axis', 'disk', 'curve', 'inside');

    function measure() {
      const pieces = piecesInside(state.curve.points, cx, cy, r);
      let holds = false;
      for (let i = 0; i < axis.vertices.length && !holds; i += 2) {
        holds = (axis.vertices[i] - cx) ** 2 + (axis.vertices[i + 1] - cy) ** 2 < r * r;
      }
      host.setStat('pieces', 'pieces of the curve in the disk', pieces);
      host.setStat('contains-axis', 'medial-axis point inside', holds ? 'yes' : 'no');
      host.setStat('lemma', 'lemma holds', pieces < 2 || holds ? 'yes' : 'no');
      host.redraw();
    }
    state.onChange(() => {
      axis = state.features.medialAxis();
      measure();
    });

    host.onFrame = () => {
      drawCurve(host, state, picker, colors.ink);
      scene.clear('axis').clear('disk').clear('inside');
      scene.segments('axis', axis.vertices, axis.edges, { color: fade(colors.voronoi, 0.9), width: 1.25 });
      scene.circles('disk', [cx, cy, r], { color: colors.circle, width: 2.5 });
      const inner: number[] = [];
      const p = state.curve.points;
      for (let i = 0; i < p.length; i += 2) if ((p[i] - cx) ** 2 + (p[i + 1] - cy) ** 2 < r * r) inner.push(p[i], p[i + 1]);
      scene.points('inside', inner, { color: colors.highlight, radius: 1.5 });
    };

    host.listen(host.canvas, 'pointerdown', (e) => {
      if (picker.drawing() || e.button !== 0) return;
      dragging = true;
      [cx, cy] = host.worldOf(e);
      host.canvas.setPointerCapture(e.pointerId);
      measure();
    });
    host.listen(host.canvas, 'pointermove', (e) => {
      if (!dragging) return;
      [cx, cy] = host.worldOf(e);
      measure();
    });
    host.listen(host.canvas, 'pointerup', () => {
      dragging = false;
    });
    host.slider('radius', 'disk radius', 5, 250, 1, r, (v) => {
      r = v;
      measure();
    });
    measure();
    return { unmount: () => state.free() };
  },
};
