// Lesson "Why quality matters: Poisson on the mesh": -lap u = f on the unit square with the exact
// solution u = sin(pi x) sin(pi y), solved with linear finite elements (solvePoisson) on a good mesh
// (Delaunay refinement) or a bad one (strips of flat triangles, angles near 180 degrees), at a chosen
// fineness. Left: u_h; right: the error, both as heat maps; the errors and the condition are reported.

import { orient2d, palette, fade, quality, refine, solvePoisson, type Mesh2D, type PoissonSolution } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { STEINER_BUDGET, deg, offerMesh, meshEdges, viridis } from '../pslg.js';

/** Elements per side of the square, per fineness level. */
const LEVELS = [4, 6, 8, 11, 16, 22, 30, 40];
/** The two panels: left u_h, right the error; the unit square maps to SIDE x SIDE world units. */
const SIDE = 400;
const PANELS = [30, 470];
const TOP = 60;
/** The error's colour scale: log10 of the error from ERR_LO to ERR_HI. */
const [ERR_LO, ERR_HI] = [-4, 0];
/** Colours in bands (adjacent triangles of one band are one fill, without anti-aliased seams). */
const BANDS = 40;
const band = (t: number) => viridis((Math.floor(Math.min(0.9999, Math.max(0, t)) * BANDS) + 0.5) / BANDS);

const exact = (x: number, y: number) => Math.sin(Math.PI * x) * Math.sin(Math.PI * y);
const problem = { f: (x: number, y: number) => 2 * Math.PI * Math.PI * exact(x, y), g: 0, exact };
const square = { vertices: [0, 0, 1, 0, 1, 1, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 0] };

/** A deliberately bad mesh of the unit square: `rows` + 1 horizontal rows of points, the even ones
 * at x = i / cols, the odd ones shifted by half a column (plus the two ends), consecutive rows zipped
 * into triangles. With rows much closer than columns, each triangle has an angle near 180 degrees.
 * Triangles in Delaunator's order, as the package's meshes. */
export function squashedStrips(cols: number, rows: number): { vertices: Float64Array; triangles: Uint32Array } {
  const v: number[] = [];
  const lines: number[][] = [];
  for (let j = 0; j <= rows; j++) {
    const xs = j % 2 === 0 ? Array.from({ length: cols + 1 }, (_, i) => i / cols) : [0, ...Array.from({ length: cols }, (_, i) => (i + 0.5) / cols), 1];
    lines.push(xs.map((x) => {
      v.push(x, j / rows);
      return v.length / 2 - 1;
    }));
  }
  const t: number[] = [];
  // Delaunator's order, which the package's exact orient2d calls positive (clockwise with y up).
  const orient = (a: number, b: number, c: number) => orient2d(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], v[2 * c], v[2 * c + 1]);
  const add = (a: number, b: number, c: number) => (orient(a, b, c) < 0 ? t.push(a, c, b) : t.push(a, b, c));
  for (let j = 0; j < rows; j++) {
    const [lo, hi] = [lines[j], lines[j + 1]];
    let [i, k] = [0, 0];
    while (i < lo.length - 1 || k < hi.length - 1) {
      const a = i < lo.length - 1 ? v[2 * lo[i + 1]] : Infinity;
      const b = k < hi.length - 1 ? v[2 * hi[k + 1]] : Infinity;
      if (a <= b) add(lo[i], lo[++i], hi[k]);
      else add(hi[k], hi[++k], lo[i]);
    }
  }
  return { vertices: Float64Array.from(v), triangles: Uint32Array.from(t) };
}

export const poissonLesson: Lesson = {
  id: 'poisson-quality',
  title: 'Why quality matters: Poisson on the mesh',
  chapter: 'meshing',
  idea:
    'Solve &minus;&Delta;u = f on the unit square, u = 0 on its boundary, with f = 2&pi;&sup2; sin(&pi;x) sin(&pi;y), ' +
    'so that the <b>exact solution</b> is u = sin(&pi;x) sin(&pi;y). Linear finite elements: u<sub>h</sub> is linear ' +
    'on each triangle, found by conjugate gradients on the stiffness matrix. Left: u<sub>h</sub> (viridis, 0 dark to ' +
    '1 yellow); right: the error |u &minus; u<sub>h</sub>| at each triangle\'s centroid on a log scale (dark ' +
    '10<sup>&minus;4</sup>, yellow 1). On a <b>good</b> mesh (Delaunay refinement, no angle below 28&deg;) the ' +
    'error falls like h&sup2; as the mesh is refined. On a <b>bad</b> mesh of about as many vertices, strips of flat ' +
    'triangles with angles near 180&deg;, the gradient of u<sub>h</sub> is badly wrong inside each flat triangle ' +
    '(the interpolation error grows with the largest angle, Babu&scaron;ka and Aziz) and the error is many times ' +
    'larger. The condition number of the matrix grows with 1/h&sup2; and with small angles.',

  mount(host: LessonHost) {
    const colors = palette();
    let [kind, level, showEdges] = ['good', 4, true];
    let mesh: { vertices: Float64Array; triangles: Uint32Array };
    let solution: PoissonSolution;
    let [uFill, errFill] = [[] as number[], [] as number[]];
    const scene = host.scene.order('u', 'error', 'edges', 'frame', 'bars');

    function update() {
      const n = LEVELS[level - 1];
      if (kind === 'good') {
        const m: Mesh2D = refine(square, { minAngle: 28, maxArea: 0.6 / (n * n), maxSteiner: STEINER_BUDGET });
        mesh = { vertices: m.vertices, triangles: m.triangles };
      } else {
        const cols = Math.max(2, Math.round(n / 3));
        mesh = squashedStrips(cols, Math.round(((n + 1) * (n + 1)) / (cols + 1)));
      }
      solution = solvePoisson(mesh, problem);
      const q = quality({ ...mesh, segments: new Uint32Array(0), triangleAttributes: new Float64Array(0) } as Mesh2D);
      const [v, t, u] = [mesh.vertices, mesh.triangles, solution.u];
      [uFill, errFill] = [[], []];
      for (let k = 0; k < t.length; k += 3) {
        const [a, b, c] = [t[k], t[k + 1], t[k + 2]];
        const uh = (u[a] + u[b] + u[c]) / 3;
        const e = Math.abs(uh - exact((v[2 * a] + v[2 * b] + v[2 * c]) / 3, (v[2 * a + 1] + v[2 * b + 1] + v[2 * c + 1]) / 3));
        uFill.push(band(uh));
        errFill.push(band((Math.log10(Math.max(e, 1e-12)) - ERR_LO) / (ERR_HI - ERR_LO)));
      }
      host.setStat('vertices', 'vertices', v.length / 2);
      host.setStat('triangles', 'triangles', t.length / 3);
      host.setStat('min-angle', 'smallest angle', deg(q.minAngle));
      host.setStat('max-angle', 'largest angle', deg(q.maxAngle));
      host.setStat('l2-error', 'L2 error', (solution.l2Error ?? NaN).toExponential(3));
      host.setStat('max-error', 'max error (vertices)', (solution.maxError ?? NaN).toExponential(3));
      host.setStat('h1-error', 'H1 error', (solution.h1Error ?? NaN).toExponential(3));
      host.setStat('condition', 'condition estimate', solution.condition.toFixed(1));
      host.setStat('cg', 'CG iterations', solution.iterations);
      host.message(
        kind === 'good'
          ? `A good mesh: ${v.length / 2} vertices, largest angle ${deg(q.maxAngle, 1)}\u00b0; L2 error ${(solution.l2Error ?? NaN).toExponential(2)}.`
          : `A bad mesh: ${v.length / 2} vertices, largest angle ${deg(q.maxAngle, 1)}\u00b0; L2 error ${(solution.l2Error ?? NaN).toExponential(2)}, compare the good mesh at this fineness.`,
      );
      host.redraw();
    }

    /** Unit-square coordinates to the world of panel x0 (y up). */
    const place = (x0: number) => mesh.vertices.map((c, i) => (i % 2 ? TOP + SIDE * (1 - c) : x0 + SIDE * c));

    host.onFrame = () => {
      scene.clear('u').clear('error').clear('edges').clear('frame').clear('bars');
      const [left, right] = [place(PANELS[0]), place(PANELS[1])];
      scene.triangles('u', left, mesh.triangles, uFill);
      scene.triangles('error', right, mesh.triangles, errFill);
      if (showEdges) {
        const edges = meshEdges(mesh.triangles);
        for (const coords of [left, right]) scene.segments('edges', coords, edges, { color: fade(colors.background, 0.45), width: 0.6 });
      }
      for (const x0 of PANELS) scene.polyline('frame', [x0, TOP, x0 + SIDE, TOP, x0 + SIDE, TOP + SIDE, x0, TOP + SIDE], true, { color: colors.ink, width: 1.5 });
      // Colour bars under the panels: the bands from 0 (left) to 1 (right).
      const steps = BANDS;
      const coords: number[] = [];
      const tris: number[] = [];
      const fills: number[] = [];
      for (const x0 of PANELS) {
        for (let s = 0; s < steps; s++) {
          const [l, r, y0, y1] = [x0 + (SIDE * s) / steps, x0 + (SIDE * (s + 1)) / steps, TOP + SIDE + 25, TOP + SIDE + 45];
          const base = coords.length / 2;
          coords.push(l, y0, r, y0, r, y1, l, y1);
          tris.push(base, base + 2, base + 1, base, base + 3, base + 2);
          fills.push(band((s + 0.5) / steps), band((s + 0.5) / steps));
        }
      }
      scene.triangles('bars', coords, Uint32Array.from(tris), fills);
    };

    host.select('mesh', 'mesh', [['good', 'good: Delaunay refinement (28\u00b0)'], ['bad', 'bad: strips of flat triangles']], kind, (v) => {
      kind = v;
      update();
    });
    host.slider('fineness', 'fineness', 1, LEVELS.length, 1, level, (v) => {
      level = v;
      update();
    });
    host.toggle('edges', 'mesh edges', showEdges, (on) => {
      showEdges = on;
      host.redraw();
    });
    offerMesh(host, () => ({ ...mesh, segments: [] }));
    update();
    return { unmount: () => {} };
  },
};
