// Lesson "Lloyd's iteration": a refined mesh smoothed one Lloyd step at a time. Each vertex's Voronoi
// cell clipped by the domain (cvtCells) is filled lightly, its centroid marked with an arrow from the
// vertex: the next step moves every free vertex to its centroid and re-triangulates. The CVT energy
// (uniform density) falls at every step; the angles are reported.

import { constrained, cvtCells, lloyd, palette, fade, refine, type CvtCells, type Mesh2D, type Pslg } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { random } from '../random.js';
import { Player } from '../player.js';
import { STEINER_BUDGET, deg, offerMesh, insideLoops, meshEdges, segmentDistance } from '../pslg.js';
import { SMOOTH_DOMAINS, cellPalette, vertexColoring } from '../quality.js';

/** The domain with its segments cut into pieces of about `h` and random points inside (about one per
 * equilateral triangle of side `h`, none closer than 0.4 h to the boundary): a rough start. */
function randomPoints(pslg: Pslg, h: number, seed: number): Pslg {
  const v = pslg.vertices;
  const vertices: number[] = Array.from(v);
  const segments: number[] = [];
  for (let s = 0; s < pslg.segments.length; s += 2) {
    const [a, b] = [pslg.segments[s], pslg.segments[s + 1]];
    const n = Math.max(1, Math.round(Math.hypot(v[2 * b] - v[2 * a], v[2 * b + 1] - v[2 * a + 1]) / h));
    let prev = a;
    for (let k = 1; k < n; k++) {
      vertices.push(v[2 * a] + ((v[2 * b] - v[2 * a]) * k) / n, v[2 * a + 1] + ((v[2 * b + 1] - v[2 * a + 1]) * k) / n);
      segments.push(prev, vertices.length / 2 - 1);
      prev = vertices.length / 2 - 1;
    }
    segments.push(prev, b);
  }
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < v.length; i += 2) [x0, y0, x1, y1] = [Math.min(x0, v[i]), Math.min(y0, v[i + 1]), Math.max(x1, v[i]), Math.max(y1, v[i + 1])];
  const rand = random(seed);
  const clear = (x: number, y: number) => {
    for (let s = 0; s < pslg.segments.length; s += 2) {
      const [a, b] = [pslg.segments[s], pslg.segments[s + 1]];
      if (segmentDistance(x, y, v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1]) < 0.4 * h) return false;
    }
    return true;
  };
  // The domain's area, by sampling; then that many points, each at least 0.3 h from the others.
  let inside = 0;
  const probes = 4000;
  for (let k = 0; k < probes; k++) if (insideLoops(pslg, x0 + rand() * (x1 - x0), y0 + rand() * (y1 - y0))) inside++;
  const target = Math.round(((inside / probes) * (x1 - x0) * (y1 - y0)) / (0.866 * h * h));
  const points: number[] = [];
  for (let tries = 0; points.length / 2 < target && tries < 50 * target; tries++) {
    const [x, y] = [x0 + rand() * (x1 - x0), y0 + rand() * (y1 - y0)];
    if (!insideLoops(pslg, x, y) || !clear(x, y)) continue;
    let near = false;
    for (let i = 0; i < points.length && !near; i += 2) near = Math.hypot(points[i] - x, points[i + 1] - y) < 0.3 * h;
    if (!near) points.push(x, y);
  }
  return { vertices: Float64Array.from([...vertices, ...points]), segments: Uint32Array.from(segments), holes: pslg.holes };
}

/** Steps per second when playing, and where playing stops. */
const SPEED = 4;
const MAX_ITERATIONS = 200;

export const lloydLesson: Lesson = {
  id: 'lloyd-iterations',
  title: 'Lloyd\'s iteration',
  chapter: 'meshing',
  idea:
    'A <b>centroidal Voronoi tessellation</b> (CVT) is one where every vertex sits at the centroid of its own ' +
    'Voronoi cell. <b>Lloyd\'s algorithm</b> gets there by repeating: clip each vertex\'s Voronoi cell by the ' +
    'domain (the coloured cells), move the vertex to the cell\'s centroid (the arrows), re-triangulate. Each step ' +
    'lowers the <b>CVT energy</b> E = &Sigma;<sub>i</sub> &int;<sub>V<sub>i</sub></sub> |x &minus; x<sub>i</sub>|&sup2; dx ' +
    '(with the <b>uniform density</b> used here it falls monotonically: moving a vertex to its centroid lowers its ' +
    'cell\'s term, and re-assigning points to their nearest vertex lowers it again). Cells become regular ' +
    'hexagons, triangles close to equilateral: watch random points (or a refined mesh) settle. Vertices on the boundary stay (or slide along their segment); a move ' +
    'that would widen the range of angles is taken back, so the largest angle never grows.',

  mount(host: LessonHost) {
    const colors = palette();
    let [domain, boundary, start, seed] = ['rectangle', 'fixed' as 'fixed' | 'slide', 'random', 1];
    let mesh: Mesh2D;
    let cells: CvtCells;
    let [iteration, energy, energy0, minAngle, maxAngle, converged] = [0, 0, 0, 0, 0, false];
    let onSegment = new Uint8Array(0);
    const player = new Player({ rate: () => SPEED, advance: (n) => step(n), canPlay: () => !converged && iteration < MAX_ITERATIONS, immediate: true });
    const scene = host.scene.order('cells', 'cell-edges', 'edges', 'segments', 'arrows', 'vertices');

    function restart() {
      const pslg = SMOOTH_DOMAINS[domain].pslg();
      mesh = start === 'random' ? constrained(randomPoints(pslg, 48, seed)) : refine(pslg, { minAngle: 20, maxArea: 2600, maxSteiner: STEINER_BUDGET });
      // iterations: 0 measures the input (its energy, its angles) without moving anything.
      const h = lloyd(mesh, { iterations: 0, density: 'uniform' }).history;
      [iteration, energy, energy0, converged] = [0, h.energy[0], h.energy[0], false];
      [minAngle, maxAngle] = [h.minAngle[0], h.maxAngle[0]];
      onSegment = new Uint8Array(mesh.vertices.length / 2);
      for (const v of mesh.segments) onSegment[v] = 1;
      refresh();
      host.message(
        start === 'random'
          ? 'Random points inside, the boundary cut evenly, their constrained Delaunay triangulation and its clipped Voronoi cells: press step or play.'
          : 'The refined mesh (angle bound 20 degrees) with its clipped Voronoi cells: press step or play.',
      );
    }

    function step(n: number) {
      for (let k = 0; k < n && !converged && iteration < MAX_ITERATIONS; k++) {
        const out = lloyd(mesh, { iterations: 1, tolerance: 0, density: 'uniform', boundary });
        const h = out.history;
        mesh = out;
        iteration++;
        [energy, minAngle, maxAngle] = [h.energy[h.energy.length - 1], h.minAngle[h.minAngle.length - 1], h.maxAngle[h.maxAngle.length - 1]];
        converged = h.iterations === 0 || h.converged;
      }
      refresh();
      host.message(
        converged
          ? `Step ${iteration}: nothing moves any more, a centroidal Voronoi tessellation (up to the angle guard).`
          : `Step ${iteration}: every free vertex moved to its cell's centroid, then the mesh was re-triangulated.`,
      );
    }

    function refresh() {
      cells = cvtCells(mesh, 'uniform');
      host.setStat('iteration', 'iteration', iteration);
      host.setStat('energy', 'CVT energy', energy.toPrecision(7));
      host.setStat('energy-ratio', 'energy / start', (energy / energy0).toFixed(5));
      host.setStat('min-angle', 'smallest angle', deg(minAngle));
      host.setStat('max-angle', 'largest angle', deg(maxAngle));
      host.setStat('vertices', 'vertices', mesh.vertices.length / 2);
      host.redraw();
    }

    host.onFrame = () => {
      scene.clear('cells').clear('cell-edges').clear('edges').clear('segments').clear('arrows').clear('vertices');
      // Cells by colour (a vertex colouring, so neighbouring cells differ), one polygons item per colour.
      const fills = cellPalette();
      const colour = vertexColoring(mesh.vertices.length / 2, mesh.triangles, fills.length);
      const groups = fills.map(() => ({ coords: [] as number[], offsets: [0] }));
      // Cell outlines: the piece edges not shared by two pieces of the same cell (pieces are cut along
      // the mesh edges, which are inside a cell).
      const seen = new Map<string, number>();
      const edges: number[] = [];
      const key = (x: number, y: number) => `${x.toFixed(3)},${y.toFixed(3)}`;
      const c = cells;
      for (let k = 0; k < c.owners.length; k++) {
        const g = groups[colour[c.owners[k]]];
        const [a, b] = [c.offsets[k], c.offsets[k + 1]];
        for (let i = a; i < b; i++) {
          g.coords.push(c.coords[2 * i], c.coords[2 * i + 1]);
          const j = i + 1 < b ? i + 1 : a;
          const [p, q] = [key(c.coords[2 * i], c.coords[2 * i + 1]), key(c.coords[2 * j], c.coords[2 * j + 1])];
          const e = p < q ? `${p} ${q}` : `${q} ${p}`;
          const owner = seen.get(e);
          if (owner === c.owners[k]) seen.delete(e);
          else if (owner === undefined) seen.set(e, c.owners[k]);
          else seen.set(e, -1);
        }
        g.offsets.push(g.coords.length / 2);
      }
      groups.forEach((g, i) => {
        if (g.offsets.length > 1) scene.polygons('cells', g.coords, Uint32Array.from(g.offsets), { fill: fills[i] });
      });
      for (const e of seen.keys()) for (const p of e.split(' ')) edges.push(...p.split(',').map(Number));
      scene.segments('cell-edges', edges, Array.from({ length: edges.length / 2 }, (_, i) => i), { color: fade(colors.voronoi, 0.9), width: 1.25 });
      scene.segments('edges', mesh.vertices, meshEdges(mesh.triangles), { color: fade(colors.ink, 0.25), width: 0.75 });
      scene.segments('segments', mesh.vertices, mesh.segments, { color: colors.ink, width: 2 });
      // Arrows from the interior vertices to their centroids (where the next step takes them).
      const arrows: number[] = [];
      const centroids: number[] = [];
      const v = mesh.vertices;
      for (let i = 0; i < v.length / 2; i++) {
        if (onSegment[i]) continue;
        const [x, y, cx, cy] = [v[2 * i], v[2 * i + 1], c.centroids[2 * i], c.centroids[2 * i + 1]];
        centroids.push(cx, cy);
        if (Math.hypot(cx - x, cy - y) > 2) arrows.push(x, y, cx, cy);
      }
      if (arrows.length) scene.arrows('arrows', arrows, { color: colors.highlight, width: 2 });
      scene.points('vertices', v, { color: colors.ink, radius: 2.5 });
      if (centroids.length) scene.points('vertices', centroids, { color: colors.highlight, radius: 2 });
    };

    host.select('domain', 'domain', Object.entries(SMOOTH_DOMAINS).map(([k, d]) => [k, d.label]), domain, (v) => {
      domain = v;
      player.set(false);
      restart();
    });
    host.select('start', 'start from', [['random', 'random points'], ['refined', 'a refined mesh']], start, (v) => {
      start = v;
      player.set(false);
      restart();
    });
    host.select('boundary', 'boundary vertices', [['fixed', 'stay'], ['slide', 'slide along their segment']], boundary, (v) => {
      boundary = v as 'fixed' | 'slide';
      player.set(false);
      restart();
    });
    player.attach(host.button('play', 'play', () => player.toggle()));
    host.button('step', 'step', () => {
      player.set(false);
      step(1);
    });
    host.button('restart', 'restart', () => {
      player.set(false);
      restart();
    });
    host.button('reseed', 'new random points', () => {
      seed++;
      player.set(false);
      restart();
    });
    offerMesh(host, () => ({ ...mesh, holes: SMOOTH_DOMAINS[domain].pslg().holes }));
    restart();
    return {
      unmount: () => {
        player.stop();
      },
    };
  },
};
