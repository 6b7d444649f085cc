// Lesson "Refinement, then smoothing": one domain refined (Delaunay refinement, DR), then the same
// mesh smoothed by Lloyd's iteration and by ODT, in three panels, each with its angle histogram and
// its quality numbers. The refinement and the smoothing run in the page's worker (host.compute).

import { palette, type Mesh2D, type Quality } from 'crustmesh';
import { WORLD_HEIGHT, type Lesson, type LessonHost } from '../lesson.js';
import { STEINER_BUDGET, angleColors, deg, drawMesh, minAngles } from '../pslg.js';
import { SMOOTH_DOMAINS, drawHistogram, fitPslg, regroup, type Box } from '../quality.js';

const PANEL = 300;
const NAMES = ['dr', 'lloyd', 'odt'] as const;
const TITLES = ['DR', 'DR + Lloyd', 'DR + ODT'];

/** The share of all angles above 90 degrees (per cent), and the standard deviation of all angles
 * (degrees; 0 would be a mesh of equilateral triangles), from the one-degree histogram. */
function spread(q: Quality): { obtuse: number; std: number } {
  let [obtuse, total, sum, squares] = [0, 0, 0, 0];
  q.angleHistogram.forEach((n, d) => {
    const a = d + 0.5;
    [total, sum, squares] = [total + n, sum + n * a, squares + n * a * a];
    if (d >= 90) obtuse += n;
  });
  if (!total) return { obtuse: 0, std: 0 };
  return { obtuse: (100 * obtuse) / total, std: Math.sqrt(Math.max(0, squares / total - (sum / total) ** 2)) };
}

export const smoothingCompareLesson: Lesson = {
  id: 'smoothing-compare',
  title: 'Refinement, then smoothing',
  chapter: 'meshing',
  idea:
    'Three meshes of one domain, with the same vertices on its boundary. Left: <b>Delaunay refinement</b> (DR) at ' +
    'the angle bound. Middle: the same mesh after <b>Lloyd</b> iterations (each vertex to the centroid of its ' +
    'Voronoi cell). Right: after <b>ODT</b> iterations (optimal Delaunay triangulation: each vertex to the ' +
    'area-weighted mean of the circumcentres of its triangles, which minimises the error of interpolating ' +
    '|x|&sup2;). Smoothing keeps the vertex count and the smallest angle (a move that would lower it is taken ' +
    'back) and lowers the <b>largest</b> angle, which refinement does not control: fewer obtuse angles, and the ' +
    'histograms (5&deg; bars, ticks every 30&deg;, the long one at 60&deg;) narrow around 60&deg; (a smaller ' +
    'spread). ODT usually removes the large angles best, Lloyd evens out the sizes.',

  mount(host: LessonHost) {
    const colors = palette();
    let [domain, minAngle, iterations] = ['plate', 25, 30];
    let meshes: Mesh2D[] = [];
    let reports: Quality[] = [];
    let fills: number[][] = [];
    let scale = 1;
    const layers = NAMES.map((n) => ({ fill: `fill-${n}`, edges: `edges-${n}`, segments: `segments-${n}`, hist: `hist-${n}` }));
    const scene = host.scene.order(...layers.flatMap((l) => [l.fill, l.edges, l.segments, l.hist]), 'dividers');
    const meshBox = (k: number): Box => ({ x: k * PANEL + 8, y: 8, w: PANEL - 16, h: 400 });
    const histBox = (k: number): Box => ({ x: k * PANEL + 25, y: 445, w: PANEL - 50, h: 125 });

    function update() {
      // One refinement in the left panel's box, smoothed twice; the copies are shifted into their
      // panels for drawing only, so the three start from exactly the same mesh.
      const pslg = fitPslg(SMOOTH_DOMAINS[domain].pslg(), meshBox(0), 4);
      const [bound, steps] = [minAngle, iterations];
      host.compute('refineThenSmooth', { pslg, minAngle: bound, maxArea: 250, maxSteiner: STEINER_BUDGET, iterations: steps }, (r) => {
        [meshes, reports] = [r.meshes, r.reports];
        show(bound, steps);
      }, { label: 'refine, Lloyd, ODT' });
    }

    let shownBound = minAngle;
    function show(bound: number, iterations: number) {
      shownBound = bound;
      fills = meshes.map((m) => angleColors(minAngles(m.vertices, m.triangles), 0.7));
      scale = Math.max(
        1e-9,
        ...reports.flatMap((q) => {
          const bins = regroup(q.angleHistogram, 5);
          const total = bins.reduce((a, b) => a + b, 0) || 1;
          return bins.map((b) => b / total);
        }),
      );
      host.setStat('vertices', 'vertices (each)', meshes[0].vertices.length / 2);
      reports.forEach((q, k) => {
        const n = NAMES[k];
        host.setStat(`min-${n}`, `${TITLES[k]}: smallest`, deg(q.minAngle));
        host.setStat(`max-${n}`, 'largest', deg(q.maxAngle));
        host.setStat(`mean-min-${n}`, 'mean smallest', deg(q.triangleMinAngle.mean));
        const { obtuse, std } = spread(q);
        host.setStat(`obtuse-${n}`, '% of angles above 90', obtuse.toFixed(1));
        host.setStat(`spread-${n}`, 'spread of angles (std)', std.toFixed(1));
      });
      const [d, l, o] = reports.map((q) => q.maxAngle);
      host.message(
        `Largest angle: ${deg(d, 1)}\u00b0 after refinement, ${deg(l, 1)}\u00b0 after ${iterations} Lloyd iterations, ` +
          `${deg(o, 1)}\u00b0 after ${iterations} ODT iterations.`,
      );
      host.redraw();
    }

    host.onFrame = () => {
      meshes.forEach((m, k) => {
        const l = layers[k];
        drawMesh(scene, l, { ...m, vertices: m.vertices.map((c, i) => (i % 2 ? c : c + k * PANEL)) }, fills[k]);
        scene.clear(l.hist);
        drawHistogram(scene, l.hist, reports[k].angleHistogram, histBox(k), {
          scale,
          fill: [colors.edge, colors.voronoi, colors.point][k],
          marks: [{ angle: shownBound, color: colors.muted }],
        });
      });
      const lines = [PANEL, 0, PANEL, WORLD_HEIGHT, 2 * PANEL, 0, 2 * PANEL, WORLD_HEIGHT];
      scene.clear('dividers').segments('dividers', lines, [0, 1, 2, 3], { color: colors.muted, width: 1 });
    };

    host.select('domain', 'domain', Object.entries(SMOOTH_DOMAINS).map(([k, d]) => [k, d.label]), domain, (v) => {
      domain = v;
      update();
    });
    host.slider('min-angle', 'angle bound (degrees)', 15, 33, 1, minAngle, (v) => {
      minAngle = v;
      update();
    });
    host.slider('iterations', 'smoothing iterations', 0, 100, 1, iterations, (v) => {
      iterations = v;
      update();
    });
    update();
    return { unmount: () => {} };
  },
};
