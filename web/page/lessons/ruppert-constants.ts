// Lesson "The proof's constants" (curriculum idea 24): Ruppert's proof with its constants
// C_T = (1 + 2 sin a) / (1 - 2 sqrt2 sin a) and C_S = (1 + sqrt2) / (1 - 2 sqrt2 sin a), finite only
// for a < arcsin(1 / (2 sqrt2)) = 20.7 degrees. Their curves on the left (log scale), the PSLG refined
// at the chosen bound on the right, with the spacing theorem |pq| >= lfs(p) / (C_S + 1) measured on
// the output: the closest vertex of every vertex, against lfs of the input PSLG (brute force).
// Also the helpers the size-optimality lesson shares: the constants, the closest pair relative to
// lfs, and the integral of 1 / lfs^2 over a domain.

import { palette, fade, refine, type Mesh2D, type Pslg, type Scene } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { PslgFeatures, STEINER_BUDGET, angleColors, deg, drawMesh, minAngles, slottedPlate, smallFeatures } from '../pslg.js';
import { fitPslg, type Box } from '../quality.js';

/** The largest angle bound the proof covers: 2 sqrt2 sin a < 1, degrees (20.705...). */
export const ALPHA_LIMIT = (Math.asin(1 / (2 * Math.SQRT2)) * 180) / Math.PI;

/** The proof's constants at the angle bound `alpha` (degrees); null where they do not exist. */
export function proofConstants(alpha: number): { ct: number; cs: number } | null {
  const s = Math.sin((alpha * Math.PI) / 180);
  const d = 1 - 2 * Math.SQRT2 * s;
  if (!(d > 0)) return null;
  return { ct: (1 + 2 * s) / d, cs: (1 + Math.SQRT2) / d };
}

/** The refinement the proof is about: circumcentres (no off-centres), diametral circles. */
export function ruppertMesh(pslg: Pslg, alpha: number): Mesh2D {
  return refine(pslg, { minAngle: alpha, offCenters: false, encroachment: 'circle', maxSteiner: STEINER_BUDGET });
}

/** The pair of output vertices closest relative to lfs: the vertex p whose nearest other vertex q
 * is at the smallest distance / lfs(p) (brute force over the vertices). */
export interface ClosestPair {
  p: number;
  q: number;
  distance: number;
  lfs: number;
  /** distance / lfs(p), the smallest over all vertices. */
  ratio: number;
}

export function closestPair(vertices: ArrayLike<number>, features: PslgFeatures): ClosestPair {
  const v = vertices;
  const n = v.length / 2;
  let best: ClosestPair = { p: -1, q: -1, distance: Infinity, lfs: Infinity, ratio: Infinity };
  for (let i = 0; i < n; i++) {
    let [d2, q] = [Infinity, -1];
    for (let j = 0; j < n; j++) {
      if (j === i) continue;
      const e = (v[2 * i] - v[2 * j]) ** 2 + (v[2 * i + 1] - v[2 * j + 1]) ** 2;
      if (e < d2) [d2, q] = [e, j];
    }
    const lfs = features.at(v[2 * i], v[2 * i + 1]).lfs;
    const d = Math.sqrt(d2);
    if (d / lfs < best.ratio) best = { p: i, q, distance: d, lfs, ratio: d / lfs };
  }
  return best;
}

/** The integral of 1 / lfs^2 over the domain of `pslg`: the midpoint rule (exact for quadratics) on
 * a fine mesh graded by lfs itself (no triangle larger than lfs / 3 across), so that the small
 * features are resolved; dimensionless (the same at any scale). */
export function lfsIntegral(pslg: Pslg, features: PslgFeatures): number {
  const q = refine(pslg, {
    minAngle: 30,
    maxSteiner: 200000,
    size: (x, y) => (features.at(x, y).lfs / 3) ** 2,
  });
  const v = q.vertices;
  const t = q.triangles;
  const inv = (i: number, j: number) => features.at((v[2 * i] + v[2 * j]) / 2, (v[2 * i + 1] + v[2 * j + 1]) / 2).lfs ** -2;
  let total = 0;
  for (let k = 0; k < t.length; k += 3) {
    const [a, b, c] = [t[k], t[k + 1], t[k + 2]];
    const area = Math.abs((v[2 * b] - v[2 * a]) * (v[2 * c + 1] - v[2 * a + 1]) - (v[2 * c] - v[2 * a]) * (v[2 * b + 1] - v[2 * a + 1])) / 2;
    total += (area * (inv(a, b) + inv(b, c) + inv(c, a))) / 3;
  }
  return total;
}

/** Draws the closest pair: p-q thick, a circle of radius lfs(p) around p, and the empty disk of
 * radius lfs(p) / (C_S + 1) the theorem promises (when the constant exists). */
export function drawClosestPair(scene: Scene, layer: string, vertices: ArrayLike<number>, pair: ClosestPair, cs: number | null): void {
  const colors = palette();
  scene.clear(layer);
  if (pair.p < 0) return;
  const v = vertices;
  const [px, py] = [v[2 * pair.p], v[2 * pair.p + 1]];
  scene.circles(layer, [px, py, pair.lfs], { color: fade(colors.voronoi, 0.9), width: 1.5 });
  if (cs !== null) scene.circles(layer, [px, py, pair.lfs / (cs + 1)], { color: colors.point, width: 2 });
  scene.segments(layer, [px, py, v[2 * pair.q], v[2 * pair.q + 1]], [0, 1], { color: colors.highlight, width: 4 });
  scene.points(layer, [px, py], { color: colors.highlight, radius: 5 });
}

const DOMAINS: Record<string, { label: string; pslg: () => Pslg }> = {
  features: { label: 'small features in a square', pslg: smallFeatures },
  slotted: { label: 'plate with a slot', pslg: slottedPlate },
};

const PLOT: Box = { x: 50, y: 50, w: 380, h: 480 };
const MESH_BOX: Box = { x: 450, y: 20, w: 440, h: 560 };
/** The plot's ranges: alpha in degrees, the constants on a log scale. */
const [A_MAX, LOG_MAX] = [35, 3];

const plotX = (alpha: number) => PLOT.x + (PLOT.w * alpha) / A_MAX;
const plotY = (c: number) => PLOT.y + PLOT.h * (1 - Math.min(LOG_MAX, Math.max(0, Math.log10(c))) / LOG_MAX);

/** The curve of one constant from alpha = 0 until it leaves the plot (10^LOG_MAX). */
function constantCurve(pick: (c: { ct: number; cs: number }) => number): number[] {
  const out: number[] = [];
  for (let k = 0; ; k++) {
    const alpha = (ALPHA_LIMIT * k) / 60;
    const c = proofConstants(alpha);
    if (!c || pick(c) > 10 ** LOG_MAX) {
      // The last stretch up to the top of the plot, where the curve leaves it.
      let [lo, hi] = [(ALPHA_LIMIT * (k - 1)) / 60, alpha];
      for (let i = 0; i < 40; i++) {
        const mid = (lo + hi) / 2;
        const m = proofConstants(mid);
        if (m && pick(m) <= 10 ** LOG_MAX) lo = mid;
        else hi = mid;
      }
      out.push(plotX(lo), plotY(10 ** LOG_MAX));
      return out;
    }
    out.push(plotX(alpha), plotY(pick(c)));
  }
}

/** The plot's frame: axes, ticks every 5 degrees and at every power of ten, grid lines at the
 * decades, the limit 20.7 degrees and the region beyond it shaded. */
function drawAxes(scene: Scene, layer: string): void {
  const colors = palette();
  const [x0, y0, x1, y1] = [PLOT.x, PLOT.y + PLOT.h, PLOT.x + PLOT.w, PLOT.y];
  scene.polygons(layer, [plotX(ALPHA_LIMIT), y1, x1, y1, x1, y0, plotX(ALPHA_LIMIT), y0], Uint32Array.of(0, 4), { fill: fade(colors.muted, 0.18) });
  const pts: number[] = [x0, y0, x1, y0, x0, y0, x0, y1];
  for (let a = 0; a <= A_MAX; a += 5) pts.push(plotX(a), y0, plotX(a), y0 + (a % 10 === 0 ? 10 : 5));
  for (let e = 0; e <= LOG_MAX; e++) {
    for (let m = 1; m < 10 && e + Math.log10(m) <= LOG_MAX; m++) pts.push(x0, plotY(m * 10 ** e), x0 - (m === 1 ? 10 : 4), plotY(m * 10 ** e));
  }
  scene.segments(layer, pts, Array.from({ length: pts.length / 2 }, (_, i) => i), { color: colors.ink, width: 1 });
  const grid: number[] = [];
  for (let e = 1; e <= LOG_MAX; e++) grid.push(x0, plotY(10 ** e), x1, plotY(10 ** e));
  scene.segments(layer, grid, Array.from({ length: grid.length / 2 }, (_, i) => i), { color: fade(colors.muted, 0.5), width: 0.75 });
  scene.segments(layer, [plotX(ALPHA_LIMIT), y0, plotX(ALPHA_LIMIT), y1], [0, 1], { color: colors.ink, width: 1.5 });
}

export const ruppertConstantsLesson: Lesson = {
  id: 'ruppert-constants',
  title: 'The proof\'s constants',
  chapter: 'meshing',
  idea:
    'Ruppert\'s proof (input angles &ge; 90&deg;) finds constants C<sub>S</sub> &ge; C<sub>T</sub> &ge; 1 such that an ' +
    'input vertex p is at least lfs(p) from every other vertex, an inserted circumcentre at least lfs(p) / C<sub>T</sub>, a ' +
    'split midpoint at least lfs(p) / C<sub>S</sub>. The induction needs C<sub>T</sub> &ge; 1 + 2 C<sub>S</sub> sin &alpha; ' +
    'and C<sub>S</sub> &ge; 1 + &radic;2 C<sub>T</sub>, solved by <b>C<sub>T</sub> = (1 + 2 sin &alpha;) / (1 &minus; 2&radic;2 ' +
    'sin &alpha;)</b> and <b>C<sub>S</sub> = (1 + &radic;2) / (1 &minus; 2&radic;2 sin &alpha;)</b>: finite only while ' +
    '2&radic;2 sin &alpha; &lt; 1, i.e. <b>&alpha; &lt; arcsin(1 / (2&radic;2)) = 20.7&deg;</b> (radius-edge bound ' +
    'B = 1 / (2 sin &alpha;) &gt; &radic;2). Then no two output vertices are closer than <b>lfs(p) / (C<sub>S</sub> + 1)</b>, ' +
    'and the refinement ends. Left: C<sub>T</sub> (blue) and C<sub>S</sub> (vermilion) against &alpha; (ticks every 5&deg;; ' +
    'log scale, ticks at 1, 10, 100, 1000). Right: the PSLG refined at &alpha; (circumcentres, diametral circles); purple: the ' +
    'vertex closest to another relative to its lfs, green: the circle of radius lfs(p), vermilion: the disk ' +
    'lfs(p) / (C<sub>S</sub> + 1) the theorem keeps empty. The limit is the <b>proof\'s, not the algorithm\'s</b>: above ' +
    '20.7&deg; (grey) the library still terminates, up to about 34&deg;.',

  mount(host: LessonHost) {
    const colors = palette();
    let [domain, alpha] = ['features', 15];
    let pslg: Pslg;
    let features: PslgFeatures;
    let mesh: Mesh2D;
    let fills: number[] = [];
    let pair: ClosestPair;
    let constants: { ct: number; cs: number } | null = null;
    const curves = { ct: constantCurve((c) => c.ct), cs: constantCurve((c) => c.cs) };
    const scene = host.scene.order('axes', 'curves', 'marker', 'fill', 'edges', 'segments', 'pair');

    function setDomain() {
      pslg = fitPslg(DOMAINS[domain].pslg(), MESH_BOX, 10);
      features = new PslgFeatures(pslg);
    }

    function update() {
      constants = proofConstants(alpha);
      mesh = ruppertMesh(pslg, alpha);
      fills = angleColors(minAngles(mesh.vertices, mesh.triangles), 0.35);
      pair = closestPair(mesh.vertices, features);
      const n = mesh.vertices.length / 2;
      host.setStat('alpha', 'angle bound α', `${alpha.toFixed(1)}°`);
      host.setStat('radius-edge', 'B = 1 / (2 sin α)', (1 / (2 * Math.sin((alpha * Math.PI) / 180))).toFixed(3));
      host.setStat('c-t', 'C_T', constants ? constants.ct.toFixed(2) : 'none');
      host.setStat('c-s', 'C_S', constants ? constants.cs.toFixed(2) : 'none');
      host.setStat('bound', 'lfs / (C_S + 1) over lfs', constants ? (1 / (constants.cs + 1)).toFixed(4) : 'none');
      host.setStat('measured', 'closest vertex / lfs, smallest over vertices', pair.ratio.toFixed(4));
      host.setStat('holds', 'spacing theorem holds', constants ? (pair.ratio >= 1 / (constants.cs + 1) ? 'yes' : 'no') : 'no bound');
      host.setStat('vertices', 'vertices', n);
      host.setStat('min-angle', 'smallest angle', deg(mesh.stats.minAngle));
      host.setStat('complete', 'refinement ended', mesh.stats.complete ? 'yes' : 'no');
      host.message(
        constants
          ? `α = ${alpha.toFixed(1)}° < 20.7°: C_S = ${constants.cs.toFixed(1)}, so no vertex may come closer than lfs / ${(constants.cs + 1).toFixed(1)} to another; ` +
              `the closest here is at ${pair.ratio.toFixed(3)} lfs, ${(pair.ratio * (constants.cs + 1)).toFixed(0)} times the proof's bound: the constants are pessimistic, but finite.`
          : `α = ${alpha.toFixed(1)}° ≥ 20.7°: 1 − 2√2 sin α ≤ 0, the proof gives no constant and promises nothing. Yet the refinement ` +
              `${mesh.stats.complete ? 'ended' : 'ran out of budget'} with ${n} vertices, every angle ≥ ${deg(mesh.stats.minAngle)}°` +
              `: the limit is the proof's, not the algorithm's (Shewchuk's analysis reaches 28.6°, practice about 34°).`,
      );
      host.redraw();
    }

    host.onFrame = () => {
      scene.clear('axes').clear('curves').clear('marker');
      drawAxes(scene, 'axes');
      scene.polyline('curves', curves.ct, false, { color: colors.edge, width: 2.5 });
      scene.polyline('curves', curves.cs, false, { color: colors.point, width: 2.5 });
      scene.segments('marker', [plotX(alpha), PLOT.y + PLOT.h, plotX(alpha), PLOT.y], [0, 1], { color: colors.highlight, width: 2.5 });
      if (constants) {
        scene.points('marker', [plotX(alpha), plotY(constants.ct)], { color: colors.edge, radius: 5 });
        scene.points('marker', [plotX(alpha), plotY(constants.cs)], { color: colors.point, radius: 5 });
      }
      drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, fills);
      drawClosestPair(scene, 'pair', mesh.vertices, pair, constants?.cs ?? null);
    };

    host.select('domain', 'domain', Object.entries(DOMAINS).map(([k, d]) => [k, d.label]), domain, (v) => {
      domain = v;
      setDomain();
      update();
    });
    host.slider('alpha', 'angle bound α (degrees)', 1, 34, 0.1, alpha, (v) => {
      alpha = v;
      update();
    });
    setDomain();
    update();
    return { unmount: () => {} };
  },
};
