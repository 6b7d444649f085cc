// Lesson "The circumcentre doubles the angle": a skinny triangle with smallest angle theta at w,
// opposite its shortest edge uv. Its circumcentre c sees uv at 2 theta (inscribed angle theorem), so
// the triangle uvc that inserting c creates on that edge has smallest angle min(2 theta, 90 - theta),
// and c is at distance R = |uv| / (2 sin theta) from u, v and w: farther than |uv| when theta < 30.

import { circumcircle, palette, fade } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { angles } from '../pslg.js';

/** Points of an arc around (x, y) from the direction of p to that of q, the short way round. */
function arc(x: number, y: number, px: number, py: number, qx: number, qy: number, r: number): number[] {
  const a = Math.atan2(py - y, px - x);
  let sweep = Math.atan2(qy - y, qx - x) - a;
  while (sweep > Math.PI) sweep -= 2 * Math.PI;
  while (sweep < -Math.PI) sweep += 2 * Math.PI;
  const out: number[] = [];
  for (let i = 0; i <= 24; i++) out.push(x + r * Math.cos(a + (sweep * i) / 24), y + r * Math.sin(a + (sweep * i) / 24));
  return out;
}

export const doublingAngleLesson: Lesson = {
  id: 'doubling-angle',
  title: 'The circumcentre doubles the angle',
  chapter: 'meshing',
  idea:
    'Let a triangle have smallest angle &theta; at w, opposite its shortest edge uv, and circumcircle of centre c and ' +
    'radius R. By the <b>inscribed angle theorem</b> c sees uv at <b>2&theta;</b>, so the triangle uvc that Ruppert ' +
    'creates on that edge by inserting c has smallest angle min(2&theta;, 90&deg; &minus; &theta;): the angle is ' +
    '<b>doubled</b>. And R / |uv| = 1 / (2 sin &theta;): for &theta; below 30&deg; the new vertex is farther from ' +
    'every vertex than the shortest edge is long (the circumcircle is empty), so refinement never makes edges ' +
    'shorter than the ones it repairs. Drag the apex w.',

  mount(host: LessonHost) {
    const colors = palette();
    const corners = [400, 470, 490, 470, 470, 110];
    let dragging = false;
    let view: { u: number; v: number; w: number; c: { x: number; y: number; r: number } } | null = null;
    const scene = host.scene.order('new', 'tri', 'circle', 'radii', 'short', 'arcs', 'marks');

    function update() {
      const p = corners;
      const len = (i: number, j: number) => Math.hypot(p[2 * j] - p[2 * i], p[2 * j + 1] - p[2 * i + 1]);
      // The shortest edge uv and the vertex w opposite it, where the smallest angle is.
      const [u, v, w] = [[0, 1, 2], [1, 2, 0], [2, 0, 1]].reduce((best, e) => (len(e[0], e[1]) < len(best[0], best[1]) ? e : best));
      const c = circumcircle(p[0], p[1], p[2], p[3], p[4], p[5]);
      if (!Number.isFinite(c.r) || c.r > 1e6) {
        view = null;
        host.message('the three points are (nearly) collinear: no circumcircle');
        host.redraw();
        return;
      }
      host.message('');
      view = { u, v, w, c };
      const theta = angles(p[2 * w], p[2 * w + 1], p[2 * u], p[2 * u + 1], p[2 * v], p[2 * v + 1])[0];
      const [atC, atU, atV] = angles(c.x, c.y, p[2 * u], p[2 * u + 1], p[2 * v], p[2 * v + 1]);
      const rad = (theta * Math.PI) / 180;
      host.setStat('theta', 'smallest angle θ', theta.toFixed(4));
      host.setStat('central', 'angle at c over the shortest edge', atC.toFixed(4));
      host.setStat('new-min', 'smallest angle of the new triangle', Math.min(atC, atU, atV).toFixed(4));
      host.setStat('new-bound', 'min(2θ, 90° − θ)', Math.min(2 * theta, 90 - theta).toFixed(4));
      host.setStat('ratio', 'R / shortest edge', (c.r / len(u, v)).toFixed(5));
      host.setStat('ratio-formula', '1 / (2 sin θ)', (1 / (2 * Math.sin(rad))).toFixed(5));
      host.redraw();
    }

    host.onFrame = () => {
      for (const l of ['new', 'tri', 'circle', 'radii', 'short', 'arcs', 'marks']) scene.clear(l);
      const p = corners;
      scene.points('marks', p, { color: colors.ink, radius: 4 });
      if (!view) {
        scene.polyline('tri', p, true, { color: colors.ink, width: 2 });
        return;
      }
      const { u, v, w, c } = view;
      const [ux, uy, vx, vy, wx, wy] = [p[2 * u], p[2 * u + 1], p[2 * v], p[2 * v + 1], p[2 * w], p[2 * w + 1]];
      scene.triangles('new', [ux, uy, vx, vy, c.x, c.y], Uint32Array.of(0, 1, 2), fade(colors.accent, 0.35));
      scene.polyline('new', [ux, uy, vx, vy, c.x, c.y], true, { color: colors.edge, width: 1.5 });
      scene.triangles('tri', p, Uint32Array.of(0, 1, 2), fade(colors.point, 0.18));
      scene.polyline('tri', p, true, { color: colors.ink, width: 2 });
      scene.circles('circle', [c.x, c.y, c.r], { color: colors.circle, width: 1.5 });
      scene.segments('radii', [c.x, c.y, wx, wy], [0, 1], { color: fade(colors.circle, 0.8), width: 1 });
      scene.segments('short', [ux, uy, vx, vy], [0, 1], { color: colors.highlight, width: 4 });
      scene.polyline('arcs', arc(wx, wy, ux, uy, vx, vy, 45), false, { color: colors.point, width: 2 });
      scene.polyline('arcs', arc(c.x, c.y, ux, uy, vx, vy, 28), false, { color: colors.edge, width: 2 });
      scene.points('marks', [c.x, c.y], { color: colors.edge, radius: 5 });
      scene.points('marks', [p[4], p[5]], { color: colors.point, radius: 6, state: 'selected' });
    };

    // The apex (the third corner) follows the pointer while the button is down.
    const move = (e: PointerEvent) => {
      [corners[4], corners[5]] = host.worldOf(e);
      update();
    };
    host.listen(host.canvas, 'pointerdown', (e) => {
      if (e.button !== 0) return;
      dragging = true;
      host.canvas.setPointerCapture(e.pointerId);
      move(e);
    });
    host.listen(host.canvas, 'pointermove', (e) => dragging && move(e));
    host.listen(host.canvas, 'pointerup', () => {
      dragging = false;
    });
    update();
    return { unmount: () => {} };
  },
};
