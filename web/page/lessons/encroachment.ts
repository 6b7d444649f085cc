// Lesson "Encroached segments": a segment is encroached by a vertex strictly inside its diametral
// circle, i.e. a vertex that sees it at an angle above 90 degrees. The student drags points about;
// "split" does Ruppert's first rule alone: split encroached segments at their midpoints until none
// is left.

import { dotSign, palette, fade, triangleAngles } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';

/** The input segments (x0, y0, x1, y1): apart, or meeting at a right angle. */
const SEGMENTS = [
  [120, 470, 420, 470],
  [520, 120, 800, 220],
  [560, 470, 820, 400],
  [120, 120, 120, 330],
  [120, 120, 380, 120],
];
/** The free points the student drags. */
const POINTS = [280, 280, 690, 330, 470, 300];
/** Splitting stops here (a point on a segment would encroach it for ever). */
const MAX_SPLITS = 200;

/** The encroachment test (the package's exact one): p sees ab at more than 90 degrees. */
export function encroaches(px: number, py: number, ax: number, ay: number, bx: number, by: number): boolean {
  return dotSign(ax, ay, bx, by, px, py) < 0;
}

export const encroachmentLesson: Lesson = {
  id: 'encroachment',
  title: 'Encroached segments',
  chapter: 'meshing',
  idea:
    'The <b>diametral circle</b> of a segment is the smallest circle through its ends. A vertex strictly inside it ' +
    '<b>encroaches</b> the segment; by Thales\' theorem that is a vertex that sees the segment at an angle above ' +
    '90&deg;, decided without square roots by dot(a &minus; p, b &minus; p) &lt; 0. An encroached segment cannot stay a ' +
    'Delaunay edge of a good mesh, so Ruppert <b>splits it at its midpoint</b>; the halves have smaller circles, and ' +
    'the midpoint is a new vertex that may encroach others. Drag the points (click to add one), then split.',

  mount(host: LessonHost) {
    const colors = palette();
    let vertices: number[] = [];
    let subsegments: number[] = [];
    let points: number[] = [];
    let selected = 0;
    let dragging = false;
    let splits = 0;
    let encroached: boolean[] = [];
    /** Pairs (point index in `points` or -1 - vertex, subsegment) of encroachments, to draw sight lines. */
    let witnesses: [number, number][] = [];
    const scene = host.scene.order('circles', 'sight', 'segments', 'vertices', 'points');

    function reset() {
      vertices = SEGMENTS.flat();
      subsegments = SEGMENTS.flatMap((_, k) => [2 * k, 2 * k + 1]);
      points = [...POINTS];
      [splits, selected] = [0, 0];
    }

    /** Every vertex (segment ends, split points) and every free point, as x, y. */
    function encroachers(): number[] {
      return [...points, ...vertices];
    }

    function measure() {
      const p = encroachers();
      encroached = [];
      witnesses = [];
      for (let s = 0; s < subsegments.length; s += 2) {
        const [a, b] = [subsegments[s], subsegments[s + 1]];
        let hit = false;
        for (let i = 0; i < p.length; i += 2) {
          if (encroaches(p[i], p[i + 1], vertices[2 * a], vertices[2 * a + 1], vertices[2 * b], vertices[2 * b + 1])) {
            hit = true;
            witnesses.push([i / 2, s / 2]);
          }
        }
        encroached.push(hit);
      }
    }

    function update() {
      measure();
      host.setStat('encroached', 'encroached segments', encroached.filter(Boolean).length);
      host.setStat('subsegments', 'segments', subsegments.length / 2);
      host.setStat('splits', 'splits', splits);
      // The widest angle at which the selected point sees a segment: above 90 exactly when it encroaches.
      // The package's triangle angles at the point, one triangle (point, a, b) per segment a b.
      const seen = [points[2 * selected], points[2 * selected + 1], ...vertices];
      const fans = Array.from(subsegments, (v, k) => (k % 2 === 0 ? [0, v + 1] : [v + 1])).flat();
      const at = triangleAngles(seen, fans);
      let widest = 0;
      for (let k = 0; k < at.length; k += 3) widest = Math.max(widest, at[k]);
      host.setStat('angle', 'widest angle at the selected point', widest.toFixed(1));
      host.redraw();
    }

    /** Ruppert's first rule alone: split an encroached segment at its midpoint, until none is. */
    function splitAll() {
      let done = 0;
      for (;;) {
        measure();
        const s = encroached.indexOf(true);
        if (s < 0 || done >= MAX_SPLITS) break;
        const [a, b] = [subsegments[2 * s], subsegments[2 * s + 1]];
        vertices.push((vertices[2 * a] + vertices[2 * b]) / 2, (vertices[2 * a + 1] + vertices[2 * b + 1]) / 2);
        const m = vertices.length / 2 - 1;
        subsegments.splice(2 * s, 2, a, m, m, b);
        done++;
      }
      splits += done;
      host.message(
        done >= MAX_SPLITS
          ? `stopped after ${done} splits: a point on a segment encroaches it however small it gets`
          : `${done} split${done === 1 ? '' : 's'}: no segment is encroached now`,
      );
      update();
    }

    host.onFrame = () => {
      for (const l of ['circles', 'sight', 'segments', 'vertices', 'points']) scene.clear(l);
      const plain: number[] = [];
      const hot: number[] = [];
      for (let s = 0; s < subsegments.length; s += 2) {
        const [a, b] = [subsegments[s], subsegments[s + 1]];
        const [ax, ay, bx, by] = [vertices[2 * a], vertices[2 * a + 1], vertices[2 * b], vertices[2 * b + 1]];
        (encroached[s / 2] ? hot : plain).push((ax + bx) / 2, (ay + by) / 2, Math.hypot(bx - ax, by - ay) / 2);
      }
      scene.circles('circles', plain, { color: fade(colors.circle, 0.55), width: 1 });
      scene.circles('circles', hot, { color: colors.highlight, width: 2 });
      // Sight lines from each encroaching point to the ends of the segment it encroaches.
      const p = encroachers();
      const sight: number[] = [];
      for (const [i, s] of witnesses) {
        const [a, b] = [subsegments[2 * s], subsegments[2 * s + 1]];
        sight.push(p[2 * i], p[2 * i + 1], vertices[2 * a], vertices[2 * a + 1], p[2 * i], p[2 * i + 1], vertices[2 * b], vertices[2 * b + 1]);
      }
      scene.segments('sight', sight, Array.from({ length: sight.length / 2 }, (_, i) => i), { color: fade(colors.highlight, 0.6), width: 1 });
      const good = subsegments.filter((_, k) => !encroached[k >> 1]);
      const bad = subsegments.filter((_, k) => encroached[k >> 1]);
      scene.segments('segments', vertices, good, { color: colors.ink, width: 2.5 });
      scene.segments('segments', vertices, bad, { color: colors.highlight, width: 3.5 });
      scene.points('vertices', vertices.slice(0, 4 * SEGMENTS.length), { color: colors.ink, radius: 3.5 });
      scene.points('vertices', vertices.slice(4 * SEGMENTS.length), { color: colors.accent, radius: 3.5 });
      scene.points('points', points, { color: colors.point, radius: 6 });
      scene.points('points', points.slice(2 * selected, 2 * selected + 2), { color: colors.point, radius: 6, state: 'selected' });
    };

    host.listen(host.canvas, 'pointerdown', (e) => {
      if (e.button !== 0) return;
      const [x, y] = host.worldOf(e);
      let [best, bestD] = [-1, 16 * host.worldPerPixel];
      for (let i = 0; i < points.length; i += 2) {
        const d = Math.hypot(points[i] - x, points[i + 1] - y);
        if (d <= bestD) [best, bestD] = [i / 2, d];
      }
      if (best < 0) {
        points.push(x, y);
        best = points.length / 2 - 1;
      }
      selected = best;
      dragging = true;
      host.canvas.setPointerCapture(e.pointerId);
      update();
    });
    host.listen(host.canvas, 'pointermove', (e) => {
      if (!dragging) return;
      [points[2 * selected], points[2 * selected + 1]] = host.worldOf(e);
      update();
    });
    host.listen(host.canvas, 'pointerup', () => {
      dragging = false;
    });

    host.button('split', 'split encroached segments', splitAll);
    host.button('reset', 'reset', () => {
      reset();
      host.message('');
      update();
    });
    reset();
    update();
    return { unmount: () => {} };
  },
};
