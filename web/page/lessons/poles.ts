// Lessons "Poles and approximate normals" and "The medial axis from the poles": the poles of samples
// of a sphere, an ellipsoid or a torus; pole vectors against the true normals; the pole set against
// all Voronoi vertices, measured by their distance to the true medial axis.

import { delaunay3d, fade, palette, poles, surfaceSamples, type SurfaceShape, type View3d } from 'crustmesh';
import type { Lesson, LessonHost } from '../lesson.js';
import { Stage3d, viewControls } from '../stage3d.js';

type Shape = 'sphere' | 'ellipsoid' | 'torus';
const SHAPES: Record<Shape, SurfaceShape> = {
  sphere: { kind: 'sphere', radius: 1 },
  ellipsoid: { kind: 'ellipsoid', a: 1.2, b: 0.8, c: 0.5 },
  torus: { kind: 'torus', major: 1, minor: 0.35 },
};

/** The true unit normal of the shape at a point on it. */
function trueNormal(shape: Shape, p: ArrayLike<number>, i: number): [number, number, number] {
  const [x, y, z] = [p[3 * i], p[3 * i + 1], p[3 * i + 2]];
  let n: [number, number, number];
  if (shape === 'sphere') n = [x, y, z];
  else if (shape === 'ellipsoid') n = [x / 1.44, y / 0.64, z / 0.25];
  else {
    const r = Math.hypot(x, y) || 1;
    n = [x - x / r, y - y / r, z];
  }
  const l = Math.hypot(...n) || 1;
  return [n[0] / l, n[1] / l, n[2] / l];
}

/** Distance from a point to the shape's inner medial axis (the centre of the sphere, the centre
 * circle of the torus; for the ellipsoid, to its medial sheet in the xy plane: |z| there). */
function medialDistance(shape: Shape, x: number, y: number, z: number): number {
  if (shape === 'sphere') return Math.hypot(x, y, z);
  if (shape === 'torus') return Math.hypot(Math.hypot(x, y) - 1, z);
  // The ellipsoid's medial axis is the ellipse-bounded sheet in z = 0 with semi-axes
  // (a^2 - c^2)/a and (b^2 - c^2)/b.
  const ax = (1.44 - 0.25) / 1.2, by = (0.64 - 0.25) / 0.8;
  const q = Math.hypot(x / ax, y / by);
  return q <= 1 ? Math.abs(z) : Math.hypot(Math.abs(z), (q - 1) * Math.min(ax, by));
}

function shapePicker(host: LessonHost, value: Shape, onChange: (s: Shape) => void): void {
  host.select('shape', 'surface', [['sphere', 'sphere'], ['ellipsoid', 'ellipsoid'], ['torus', 'torus']], value, (v) => onChange(v as Shape));
}

export const polesLesson: Lesson = {
  id: 'poles',
  title: 'Poles and approximate normals',
  chapter: 'reconstruction',
  idea:
    'The Voronoi cell of a sample of a smooth surface is long and thin along the normal. Its farthest vertex is the ' +
    '<b>positive pole</b> p<sup>+</sup>; the farthest vertex on the other side is the <b>negative pole</b> ' +
    'p<sup>&minus;</sup>. The <b>pole vector</b> from the sample to p<sup>+</sup> approximates the normal line, within ' +
    'about 2 arcsin(&epsilon; / (1 &minus; &epsilon;)) for an &epsilon;-sample (on the convex hull the cell is ' +
    'unbounded, and the average outward normal of the hull triangles stands in). More samples, smaller &epsilon;, ' +
    'better normals: watch the angle error.',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape: Shape = 'ellipsoid';
    let n = 1500;
    let showPoles = true;
    let samples: Float64Array = new Float64Array();
    let result: ReturnType<typeof poles> | null = null;

    function compute() {
      samples = surfaceSamples(SHAPES[shape], n, 1);
      result = poles(samples);
      let sum = 0;
      let worst = 0;
      const count = samples.length / 3;
      for (let i = 0; i < count; i++) {
        const t = trueNormal(shape, samples, i);
        const e = result.normals;
        const c = Math.abs(t[0] * e[3 * i] + t[1] * e[3 * i + 1] + t[2] * e[3 * i + 2]);
        const angle = (Math.acos(Math.min(1, c)) * 180) / Math.PI;
        sum += angle;
        worst = Math.max(worst, angle);
      }
      host.setStat('samples', 'samples', count);
      host.setStat('mean-error', 'mean normal error (deg)', (sum / count).toFixed(2));
      host.setStat('max-error', 'largest normal error (deg)', worst.toFixed(1));
      stage.changed(true);
    }

    stage.onFill = (view: View3d) => {
      if (!result) return;
      view.points(samples, { color: colors.ink, radius: 2 });
      const scale = shape === 'torus' ? 0.12 : 0.2;
      view.vectors(samples, result.normals, scale, { color: colors.edge, width: 1.2 });
      if (showPoles) {
        // Inner poles: those within the shape's reach; the far outer poles would shrink the view.
        const inner: number[] = [];
        for (let i = 0; i < result.poleSet.length; i += 3) {
          const [x, y, z] = [result.poleSet[i], result.poleSet[i + 1], result.poleSet[i + 2]];
          if (Math.hypot(x, y, z) < 1.6) inner.push(x, y, z);
        }
        view.points(inner, { color: fade(colors.point, 0.8), radius: 2 });
      }
    };

    shapePicker(host, shape, (s) => {
      shape = s;
      compute();
    });
    host.slider('samples', 'samples', 200, 6000, 100, n, (v) => {
      n = v;
      compute();
    });
    host.toggle('show-poles', 'poles (red)', showPoles, (on) => {
      showPoles = on;
      stage.changed();
    });
    viewControls(host, stage);
    compute();
    return { unmount: () => stage.free() };
  },
};

export const medialAxis3dLesson: Lesson = {
  id: 'medial-axis-3d',
  title: 'The medial axis from the poles',
  chapter: 'reconstruction',
  idea:
    'In 2D the Voronoi vertices of a dense sample approach the medial axis. In 3D they do not: slivers put Voronoi ' +
    'vertices close to the surface, however dense the sample. Only the <b>poles</b> converge to the medial axis. ' +
    'Compare all Voronoi vertices (grey) with the poles (red), and their distances to the true medial axis (the ' +
    'torus\u2019s centre circle, the ellipsoid\u2019s medial sheet).',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape: Shape = 'torus';
    let n = 2000;
    let showAll = true;
    let samples: Float64Array = new Float64Array();
    let voronoi: number[] = [];
    let inner: number[] = [];

    function compute() {
      samples = surfaceSamples(SHAPES[shape], n, 2);
      const del = delaunay3d(samples);
      const p = poles(samples);
      const reach = shape === 'torus' ? 0.35 : shape === 'sphere' ? 1 : 0.5;
      const near = (pts: ArrayLike<number>) => {
        let k = 0;
        let total = 0;
        const kept: number[] = [];
        for (let i = 0; i < pts.length; i += 3) {
          const [x, y, z] = [pts[i], pts[i + 1], pts[i + 2]];
          if (!(Math.hypot(x, y, z) < 2)) continue;
          total++;
          if (medialDistance(shape, x, y, z) < 0.2 * reach) k++;
          kept.push(x, y, z);
        }
        return { share: total ? k / total : 0, kept };
      };
      const all = near(del.circumcenters);
      // Inner poles only: the inner medial axis is what the distances are measured to.
      const inside: number[] = [];
      for (let i = 0; i < samples.length / 3; i++) {
        for (const q of [p.positive, p.negative]) {
          const [x, y, z] = [q[3 * i], q[3 * i + 1], q[3 * i + 2]];
          const d = medialDistance(shape, x, y, z);
          if (d < reach) inside.push(x, y, z);
        }
      }
      const poleNear = near(inside);
      voronoi = all.kept;
      inner = poleNear.kept;
      host.setStat('voronoi-vertices', 'Voronoi vertices', all.kept.length / 3);
      host.setStat('voronoi-near', 'of them near the medial axis (%)', (100 * all.share).toFixed(1));
      host.setStat('poles', 'inner poles', inner.length / 3);
      host.setStat('poles-near', 'of them near the medial axis (%)', (100 * poleNear.share).toFixed(1));
      stage.changed(true);
    }

    stage.onFill = (view: View3d) => {
      view.points(samples, { color: fade(colors.ink, 0.35), radius: 1.2 });
      if (showAll) view.points(voronoi, { color: fade(colors.muted, 0.6), radius: 1.2 });
      view.points(inner, { color: colors.point, radius: 2 });
    };

    shapePicker(host, shape, (s) => {
      shape = s;
      compute();
    });
    host.slider('samples', 'samples', 300, 6000, 100, n, (v) => {
      n = v;
      compute();
    });
    host.toggle('show-voronoi', 'all Voronoi vertices (grey)', showAll, (on) => {
      showAll = on;
      stage.changed();
    });
    viewControls(host, stage);
    compute();
    return { unmount: () => stage.free() };
  },
};
