// Lesson "From points to shape": the Delaunay triangulation and the Voronoi diagram of a point set
// the student edits (click to add, drag to move, right-click or Delete to remove), on the main
// thread; and a large set (a million random points) triangulated in the page's worker, timed, with
// the same job on the main thread for comparison (the page freezes meanwhile).

import { Delaunay, circumcircle, palette, fade } from 'crustmesh';
import { WORLD_HEIGHT, WORLD_WIDTH, type Lesson, type LessonHost } from '../lesson.js';

/** Pointer distance (CSS pixels) within which a press grabs a point. */
const GRAB_RADIUS_PX = 10;

/** A reproducible example: a loose ring of points around a few inner ones. */
function example(): number[] {
  const pts: number[] = [];
  let s = 12345;
  const rand = () => ((s = (s * 16807) % 2147483647) / 2147483647);
  for (let i = 0; i < 24; i++) {
    const a = (2 * Math.PI * i) / 24;
    const r = 230 + 25 * (rand() - 0.5);
    pts.push(WORLD_WIDTH / 2 + r * Math.cos(a) * 1.3, WORLD_HEIGHT / 2 + r * Math.sin(a));
  }
  for (let i = 0; i < 16; i++) pts.push(WORLD_WIDTH / 2 + (rand() - 0.5) * 420, WORLD_HEIGHT / 2 + (rand() - 0.5) * 300);
  return pts;
}

function randomPoints(n: number): number[] {
  const pts: number[] = [];
  for (let i = 0; i < n; i++) pts.push(15 + Math.random() * (WORLD_WIDTH - 30), 15 + Math.random() * (WORLD_HEIGHT - 30));
  return pts;
}

export const pointsToShape: Lesson = {
  id: 'points-to-shape',
  title: 'From points to shape',
  chapter: 'reconstruction',
  idea:
    'A sensor gives points without structure. The <b>Delaunay triangulation</b> connects them: no point lies inside the ' +
    'circumcircle of any triangle. Its dual, the <b>Voronoi diagram</b>, gives each point the region of the plane closer to ' +
    'it than to any other; each Voronoi vertex is the centre of an empty circumcircle. The shape we want to recover is a ' +
    'subset of the Delaunay edges, so Delaunay is a good start. Click to add points, drag them, right-click (or select and ' +
    'press Delete) to remove one.',

  mount(host: LessonHost) {
    const colors = palette();
    let coords = example();
    let selected = -1;
    let dragging = -1;
    let show = { edges: true, voronoi: false, circles: false };
    let delaunay = new Delaunay(coords);

    const scene = host.scene.order('voronoi', 'circles', 'edges', 'points', 'selection');

    function recompute() {
      delaunay = new Delaunay(coords);
      host.setStat('points', 'points', coords.length / 2);
      host.setStat('triangles', 'triangles', delaunay.triangles.length / 3);
      host.redraw();
    }

    host.onFrame = () => {
      const flat = Float64Array.from(coords);
      scene.clear('edges').clear('points').clear('voronoi').clear('circles').clear('selection');
      if (show.edges) scene.edges('edges', flat, delaunay, { color: colors.edge, width: 1.25 });
      if (show.voronoi && coords.length >= 2) {
        const v = delaunay.voronoi([0, 0, WORLD_WIDTH, WORLD_HEIGHT]);
        scene.polygons('voronoi', v.cellCoords, v.offsets, { fill: fade(colors.voronoi, 0.08), stroke: colors.voronoi, width: 1.25 });
      }
      if (show.circles) {
        const t = delaunay.triangles;
        const circles: number[] = [];
        for (let i = 0; i < t.length; i += 3) {
          const [a, b, c] = [t[i], t[i + 1], t[i + 2]];
          const cc = circumcircle(flat[2 * a], flat[2 * a + 1], flat[2 * b], flat[2 * b + 1], flat[2 * c], flat[2 * c + 1]);
          circles.push(cc.x, cc.y, cc.r);
        }
        scene.circles('circles', circles, { color: fade(colors.circle, 0.7), width: 1 });
      }
      scene.points('points', flat, { color: colors.point, radius: 4 });
      if (selected >= 0 && selected < coords.length / 2) {
        scene.points('selection', [flat[2 * selected], flat[2 * selected + 1]], { color: colors.highlight, radius: 4, state: 'selected' });
      }
    };

    /** The point within the grab radius of (x, y) (twice as far for a finger), or -1. */
    function pointAt(x: number, y: number, touch = false): number {
      if (coords.length === 0) return -1;
      const i = delaunay.find(x, y);
      if (i < 0) return -1;
      const d = Math.hypot(coords[2 * i] - x, coords[2 * i + 1] - y);
      return d <= GRAB_RADIUS_PX * (touch ? 2 : 1) * host.worldPerPixel ? i : -1;
    }

    function remove(i: number) {
      coords.splice(2 * i, 2);
      selected = -1;
      recompute();
    }

    const canvas = host.canvas;
    host.listen(canvas, 'pointerdown', (e) => {
      if (e.button !== 0) return;
      const [x, y] = host.worldOf(e);
      const hit = pointAt(x, y, e.pointerType === 'touch');
      if (hit >= 0) {
        dragging = hit;
        selected = hit;
        canvas.setPointerCapture(e.pointerId);
      } else {
        coords.push(x, y);
        selected = coords.length / 2 - 1;
      }
      recompute();
    });
    host.listen(canvas, 'pointermove', (e) => {
      if (dragging < 0) return;
      const [x, y] = host.worldOf(e);
      coords[2 * dragging] = Math.min(WORLD_WIDTH, Math.max(0, x));
      coords[2 * dragging + 1] = Math.min(WORLD_HEIGHT, Math.max(0, y));
      recompute(); // live re-triangulation while dragging
    });
    const release = () => {
      dragging = -1;
    };
    host.listen(canvas, 'pointerup', release);
    host.listen(canvas, 'pointercancel', release);
    host.listen(canvas, 'contextmenu', (e) => {
      e.preventDefault();
      const [x, y] = host.worldOf(e);
      const hit = pointAt(x, y);
      if (hit >= 0) remove(hit);
    });
    host.listen(canvas, 'keydown', (e) => {
      if ((e.key === 'Delete' || e.key === 'Backspace') && selected >= 0) {
        e.preventDefault();
        remove(selected);
      }
    });

    host.toggle('show-edges', 'Delaunay edges', show.edges, (on) => {
      show = { ...show, edges: on };
      host.redraw();
    });
    host.toggle('show-voronoi', 'Voronoi cells', show.voronoi, (on) => {
      show = { ...show, voronoi: on };
      host.redraw();
    });
    host.toggle('show-circles', 'circumcircles', show.circles, (on) => {
      show = { ...show, circles: on };
      host.redraw();
    });
    const count = host.number('random-count', 'N', 200, 3, 50000);
    host.button('random', 'random N points', () => {
      const n = Math.max(3, Math.min(50000, Math.round(Number(count.value)) || 200));
      coords = randomPoints(n);
      selected = -1;
      recompute();
    });
    host.button('example', 'example', () => {
      coords = example();
      selected = -1;
      recompute();
    });
    host.button('clear', 'clear', () => {
      coords = [];
      selected = -1;
      recompute();
    });

    // The large set: counted and timed, not drawn (millions of edges are no picture).
    const largeCount = host.select('large-count', 'large set', [['100000', '100,000'], ['1000000', '1,000,000'], ['2000000', '2,000,000']], '1000000', () => {});
    const mainThread = host.toggle('large-main', 'on the main thread (the page freezes)', false, () => {});
    host.button('large-set', 'triangulate the large set', () => {
      const n = Number(largeCount.value);
      const where = mainThread.checked ? 'on the main thread' : 'in a worker';
      host.message(`triangulating ${n.toLocaleString('en-US')} random points ${where}...`);
      host.compute('randomTriangulation', { n, seed: 1, width: WORLD_WIDTH, height: WORLD_HEIGHT }, (r) => {
        host.setStat('large-triangles', 'large set: triangles', r.triangles);
        host.setStat('large-ms', 'triangulate (ms)', Math.round(r.ms));
        host.message(
          `${r.points.toLocaleString('en-US')} random points triangulated ${where}: ${r.triangles.toLocaleString('en-US')} triangles, ` +
            `${r.hull} on the hull, in ${Math.round(r.ms)} ms (${Math.round(r.generateMs)} ms to draw the points at random); not drawn.`,
        );
      }, { label: `${n.toLocaleString('en-US')} points`, mainThread: mainThread.checked });
    });

    host.offer({
      accepts: ['points'],
      load(data) {
        if (data.kind !== 'points') return;
        coords = Array.from(data.points);
        selected = -1;
        recompute();
      },
      mesh: () => ({ dimension: 2, vertices: coords, triangles: delaunay.triangles }),
      getState: () => ({ points: coords }),
      setState(state) {
        const points = (state as { points?: unknown } | null)?.points;
        if (!Array.isArray(points) || points.length % 2 !== 0 || !points.every((v) => typeof v === 'number' && Number.isFinite(v))) {
          host.message('the link\u2019s points are not a list of x, y numbers');
          return;
        }
        coords = points;
        selected = -1;
        recompute();
      },
    });

    recompute();
    return { unmount() {} };
  },
};
