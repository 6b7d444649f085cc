// Lesson "Medial axis": the locus of centres of bitangent disks, drawn live for a curve the student
// picks or draws; a disk follows the pointer along the axis, touching the curve twice.

import { palette } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve, dashed } from '../curves.js';

export const medialAxisLesson: Lesson = {
  id: 'medial-axis',
  title: 'Medial axis',
  chapter: 'reconstruction',
  idea:
    'The <b>medial axis</b> of a curve is the locus of the centres of maximal empty disks: disks inside (or outside) ' +
    'the curve that touch it in two or more points, <i>bitangent</i> disks. For a dense sample of the curve, the Voronoi ' +
    'vertices lie close to it, and the Voronoi edges that do not cross the curve draw it: green and solid inside, purple and dashed outside. ' +
    'Move the pointer over the picture: the disk centred at the nearest medial-axis point touches the curve twice. ' +
    'Pick another curve, or draw your own.',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('rose');
    const picker = curvePicker(host, state);
    let axis = state.features.medialAxis();
    let pointer: [number, number] | null = null;
    const scene = host.scene.order('disk', 'inner', 'outer', 'curve', 'marks');

    function update() {
      axis = state.features.medialAxis();
      const inner = axis.inner.reduce((a, b) => a + b, 0);
      host.setStat('ma-points', 'medial-axis points', axis.vertices.length / 2);
      host.setStat('ma-inner', 'inner', inner);
      host.setStat('ma-outer', 'outer', axis.vertices.length / 2 - inner);
      host.redraw();
    }
    state.onChange(update);

    host.onFrame = () => {
      drawCurve(host, state, picker, colors.ink);
      scene.clear('inner').clear('outer').clear('disk').clear('marks');
      const innerIds: number[] = [];
      const outerIds: number[] = [];
      for (let e = 0; e < axis.edges.length; e += 2) {
        const [a, b] = [axis.edges[e], axis.edges[e + 1]];
        (axis.inner[a] && axis.inner[b] ? innerIds : outerIds).push(a, b);
      }
      scene.segments('inner', axis.vertices, innerIds, { color: colors.voronoi, width: 1.5 });
      const dash = dashed(axis.vertices, outerIds, 5 * host.worldPerPixel, 3 * host.worldPerPixel);
      scene.segments('outer', dash.coords, dash.ids, { color: colors.highlight, width: 1.5 });
      if (pointer && !picker.drawing()) {
        // The medial-axis point nearest to the pointer and its empty disk.
        let best = -1;
        let bestD = Infinity;
        for (let i = 0; i < axis.vertices.length; i += 2) {
          const d = (axis.vertices[i] - pointer[0]) ** 2 + (axis.vertices[i + 1] - pointer[1]) ** 2;
          if (d < bestD) [best, bestD] = [i / 2, d];
        }
        if (best >= 0) {
          const [cx, cy, r] = [axis.vertices[2 * best], axis.vertices[2 * best + 1], axis.radius[best]];
          scene.circles('disk', [cx, cy, r], { color: colors.circle, width: 2 });
          scene.points('marks', [cx, cy], { color: colors.circle, radius: 4 });
          host.setStat('radius', 'disk radius', r.toFixed(1));
        }
      }
    };

    host.listen(host.canvas, 'pointermove', (e) => {
      pointer = host.worldOf(e);
      host.redraw();
    });
    host.listen(host.canvas, 'pointerleave', () => {
      pointer = null;
      host.redraw();
    });
    update();
    return { unmount: () => state.free() };
  },
};
