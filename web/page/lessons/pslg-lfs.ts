// Lesson "Local feature size of a PSLG": lfs(x) is the radius of the smallest disk centred at x that
// meets two non-incident features of the PSLG. Computed in the page by brute force: a disk at the
// pointer, a heat map on a grid, and the refined mesh whose edge lengths follow it.

import { refine, palette, fade, type Mesh2D, type Pslg } from 'crustmesh';
import { WORLD_HEIGHT, WORLD_WIDTH, type Lesson, type LessonHost } from '../lesson.js';
import { PslgFeatures, STEINER_BUDGET, slottedPlate as slotted, offerMesh, drawMesh, insideLoops, viridis, type Feature } from '../pslg.js';

/** Grid cell size of the heat map, world units. */
const CELL = 12;

export const pslgLfsLesson: Lesson = {
  id: 'pslg-lfs',
  title: 'Local feature size of a PSLG',
  chapter: 'meshing',
  idea:
    'For a PSLG, <b>lfs(x)</b> is the radius of the smallest disk centred at x that meets two <b>non-incident</b> ' +
    'features: two vertices, a vertex and a segment not ending there, or two segments without a common end. It is ' +
    'small in the narrow slot and near the hole, large in open space, and 1-Lipschitz: lfs(y) &le; lfs(x) + |xy|. ' +
    'Ruppert\'s output is graded by it: every edge at a vertex p is longer than lfs(p) / (C<sub>S</sub> + 1), and ' +
    'the number of vertices is O(&int; 1 / lfs&sup2;), optimal up to a constant. Move the pointer; compare the ' +
    'heat map with the refined mesh.',

  mount(host: LessonHost) {
    const colors = palette();
    const pslg = slotted();
    const features = new PslgFeatures(pslg);
    let show = 'heat';
    let minAngle = 25;
    let mesh: Mesh2D;
    let meshColors: number[] = [];
    let [px, py] = [250, 300];
    let probe = features.at(px, py);
    const scene = host.scene.order('heat', 'fill', 'edges', 'segments', 'input', 'disk', 'features', 'marks');

    // The heat map: two triangles per grid cell, coloured by lfs at the cell's centre (log scale),
    // faint outside the domain.
    const cols = Math.ceil(WORLD_WIDTH / CELL);
    const rows = Math.ceil(WORLD_HEIGHT / CELL);
    const gridPoints: number[] = [];
    for (let j = 0; j <= rows; j++) for (let i = 0; i <= cols; i++) gridPoints.push(i * CELL, j * CELL);
    const gridTriangles: number[] = [];
    const heat: number[] = [];
    {
      const values: number[] = [];
      let [lo, hi] = [Infinity, 0];
      for (let j = 0; j < rows; j++) {
        for (let i = 0; i < cols; i++) {
          const [x, y] = [(i + 0.5) * CELL, (j + 0.5) * CELL];
          const value = features.at(x, y).lfs;
          values.push(value);
          if (insideLoops(pslg, x, y)) [lo, hi] = [Math.min(lo, value), Math.max(hi, value)];
        }
      }
      for (let j = 0; j < rows; j++) {
        for (let i = 0; i < cols; i++) {
          const k = j * (cols + 1) + i;
          gridTriangles.push(k, k + 1, k + cols + 2, k, k + cols + 2, k + cols + 1);
          const inside = insideLoops(pslg, (i + 0.5) * CELL, (j + 0.5) * CELL);
          const t = Math.log(values[j * cols + i] / lo) / Math.log(hi / lo);
          const color = viridis(t, inside ? 0.8 : 0.2);
          heat.push(color, color);
        }
      }
      host.setStat('lfs-range', 'lfs in the domain', `${lo.toFixed(1)} to ${hi.toFixed(1)}`);
    }

    function remesh() {
      mesh = refine(pslg, { minAngle, maxSteiner: STEINER_BUDGET });
      const v = mesh.vertices;
      const n = v.length / 2;
      const lfs = Array.from({ length: n }, (_, i) => features.at(v[2 * i], v[2 * i + 1]).lfs);
      const shortest = new Float64Array(n).fill(Infinity);
      const longest = new Float64Array(n);
      const t = mesh.triangles;
      for (let k = 0; k < t.length; k++) {
        const [a, b] = [t[k], t[k - (k % 3) + ((k + 1) % 3)]];
        const d = Math.hypot(v[2 * b] - v[2 * a], v[2 * b + 1] - v[2 * a + 1]);
        for (const x of [a, b]) [shortest[x], longest[x]] = [Math.min(shortest[x], d), Math.max(longest[x], d)];
      }
      let [lo, hi] = [Infinity, 0];
      for (let i = 0; i < n; i++) {
        if (!Number.isFinite(shortest[i])) continue;
        [lo, hi] = [Math.min(lo, shortest[i] / lfs[i]), Math.max(hi, longest[i] / lfs[i])];
      }
      // Each triangle coloured by its longest edge over lfs at its centroid: an even colour means
      // the size follows lfs.
      const ratios: number[] = [];
      for (let k = 0; k < t.length; k += 3) {
        const [a, b, c] = [t[k], t[k + 1], t[k + 2]];
        const edge = Math.max(...[[a, b], [b, c], [c, a]].map(([p, q]) => Math.hypot(v[2 * q] - v[2 * p], v[2 * q + 1] - v[2 * p + 1])));
        ratios.push(edge / features.at((v[2 * a] + v[2 * b] + v[2 * c]) / 3, (v[2 * a + 1] + v[2 * b + 1] + v[2 * c + 1]) / 3).lfs);
      }
      meshColors = ratios.map((r) => viridis(Math.log(r / 0.25) / Math.log(64), 0.8));
      host.setStat('mesh-vertices', 'refined mesh vertices', n);
      host.setStat('edge-lfs-min', 'shortest edge / lfs, min over vertices', lo.toFixed(3));
      host.setStat('edge-lfs-max', 'longest edge / lfs, max over vertices', hi.toFixed(3));
      host.redraw();
    }

    function probeAt(x: number, y: number) {
      [px, py] = [x, y];
      probe = features.at(x, y);
      host.setStat('lfs', 'lfs at the pointer', probe.lfs.toFixed(1));
      host.redraw();
    }

    host.onFrame = () => {
      for (const l of ['heat', 'input', 'disk', 'features', 'marks']) scene.clear(l);
      if (show === 'heat') {
        scene.triangles('heat', gridPoints, Uint32Array.from(gridTriangles), heat);
        scene.clear('fill').clear('edges').clear('segments');
      } else {
        drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, meshColors);
      }
      scene.segments('input', pslg.vertices, pslg.segments, { color: colors.ink, width: 2 });
      scene.points('input', pslg.vertices, { color: colors.ink, radius: 3 });
      scene.circles('disk', [px, py, probe.lfs], { color: colors.highlight, width: 2.5 });
      const v = pslg.vertices;
      const drawFeature = (f: Feature) => {
        if (f.b < 0) scene.points('features', [v[2 * f.a], v[2 * f.a + 1]], { color: colors.highlight, radius: 6 });
        else scene.segments('features', v, [f.a, f.b], { color: colors.highlight, width: 5 });
      };
      probe.features.forEach(drawFeature);
      scene.points('marks', [px, py], { color: fade(colors.point, 1), radius: 4 });
    };

    host.listen(host.canvas, 'pointermove', (e) => probeAt(...host.worldOf(e)));
    host.select('show', 'show', [['heat', 'lfs heat map (log scale)'], ['mesh', 'refined mesh: edge / lfs']], show, (s) => {
      show = s;
      host.redraw();
    });
    host.slider('min-angle', 'angle bound (degrees)', 10, 33, 1, minAngle, (a) => {
      minAngle = a;
      remesh();
    });
    offerMesh(host, () => ({ ...mesh, holes: pslg.holes }));
    remesh();
    probeAt(px, py);
    return { unmount: () => {} };
  },
};
