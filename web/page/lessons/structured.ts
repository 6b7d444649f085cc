// Lesson "Structured meshes": the alternatives to Delaunay refinement on a few shapes. A plain grid
// (a staircase boundary), a grid deformed onto the shape (transfinite interpolation), the advancing
// front (replayed triangle by triangle, the front highlighted) and a balanced quadtree (its cells
// overlaid), with Delaunay refinement on the same shape for comparison; quality reported for each.

import { advancingFront, palette, fade, quadtreeCells, quality, refine, structuredMesh, type Mesh2D, type Pslg } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { Player } from '../player.js';
import { PslgBuilder, STEINER_BUDGET, offerMesh, angleColors, circlePoints, deg, drawPslg, meshEdges, minAngles, triangleCorners } from '../pslg.js';

type Front = ReturnType<typeof advancingFront>;

/** A smooth blob: a polar curve with three lobes. */
function blob(): Pslg {
  const n = 80;
  const ring: number[] = [];
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const r = 230 * (1 + 0.25 * Math.cos(3 * t) + 0.1 * Math.sin(5 * t));
    ring.push(450 + 1.3 * r * Math.cos(t), 300 + 0.95 * r * Math.sin(t));
  }
  return new PslgBuilder().ring(ring).build();
}

const SHAPES: Record<string, { label: string; pslg: () => Pslg }> = {
  disk: { label: 'disk', pslg: () => new PslgBuilder().ring(circlePoints(450, 300, 250, 64)).build() },
  L: { label: 'L-shape', pslg: () => new PslgBuilder().ring([150, 60, 450, 60, 450, 300, 750, 300, 750, 540, 150, 540]).build() },
  blob: { label: 'blob', pslg: blob },
  holed: {
    label: 'square with a hole',
    pslg: () => new PslgBuilder().ring([120, 80, 780, 80, 780, 520, 120, 520]).ring(circlePoints(450, 300, 120, 32)).hole(450, 300).build(),
  },
};

const KINDS: [string, string][] = [
  ['grid', 'grid'],
  ['deformed', 'deformed grid'],
  ['advancingFront', 'advancing front'],
  ['quadtree', 'adaptive quadtree'],
  ['ruppert', 'Delaunay refinement (for comparison)'],
];

const WHY: Record<string, string> = {
  grid: 'A regular grid: perfect right triangles (45 and 90 degrees), but it does not fit the shape: its boundary is a staircase.',
  deformed:
    'A grid mapped onto the shape by transfinite interpolation of four boundary arcs: it fits the boundary, but cells are squeezed ' +
    'where the shape is far from a square (the corners of a disk), and a shape with a hole or a re-entrant corner cannot be mapped.',
  advancingFront:
    'Triangles grown inward from the boundary, one at a time, each on a front edge (highlighted): near-equilateral at the ' +
    'boundary, worst where the fronts meet. Step or play to watch it.',
  quadtree:
    'A quadtree refined to the given size at the boundary, balanced (neighbours differ by a factor 2 at most), its corners ' +
    'triangulated: sizes grade towards the inside, but the boundary cuts the cells anywhere, leaving small angles.',
  ruppert: 'Delaunay refinement at 25 degrees with the area of an equilateral triangle of the chosen size as the largest area.',
};

/** Front triangles added per second when playing. */
const SPEED = 60;

export const structuredLesson: Lesson = {
  id: 'structured-meshes',
  title: 'Structured meshes',
  chapter: 'meshing',
  idea:
    'Before Delaunay refinement, the older ways to mesh a shape. A <b>grid</b> is perfect inside and wrong at the ' +
    'boundary (a staircase). A <b>deformed grid</b> stretches a square grid onto the shape: it fits, but squeezes its ' +
    'cells where the shape is not square-like, and cannot have holes. The <b>advancing front</b> grows triangles ' +
    'inward from the boundary, one per front edge: fine along the boundary, poorer where the fronts collide. An ' +
    '<b>adaptive quadtree</b> refines square cells towards the boundary and triangulates them: graded sizes, but ' +
    'the boundary cuts the cells into small angles. None of them <b>guarantees</b> an angle bound, which Delaunay ' +
    'refinement does (last choice). Compare the smallest and largest angles; colour is each triangle\'s smallest angle.',

  mount(host: LessonHost) {
    const colors = palette();
    let [shape, kind, size, showCells] = ['disk', 'advancingFront', 35, true];
    let pslg: Pslg;
    let mesh: Mesh2D | null = null;
    let front: Front | null = null;
    let cells: Float64Array = new Float64Array(0);
    let fills: number[] = [];
    let [step, total] = [0, 0];
    let frontEdges: number[] = [];
    const player = new Player({ rate: () => SPEED, advance: (n) => show(step + n), canPlay: () => front !== null && step < total });
    const scene = host.scene.order('fill', 'edges', 'segments', 'cells', 'shape', 'front', 'latest');

    function update() {
      player.set(false);
      pslg = SHAPES[shape].pslg();
      [mesh, front, cells] = [null, null, new Float64Array(0) as Float64Array];
      try {
        if (kind === 'ruppert') mesh = refine(pslg, { minAngle: 25, maxArea: (Math.sqrt(3) / 4) * size * size, maxSteiner: STEINER_BUDGET });
        else if (kind === 'advancingFront') {
          front = advancingFront(pslg, { size });
          mesh = front.mesh;
        } else mesh = structuredMesh(pslg, kind as 'grid' | 'deformed' | 'quadtree', { size });
        if (kind === 'quadtree') cells = quadtreeCells(pslg, { size });
        host.message(WHY[kind]);
      } catch (e) {
        host.message(`No mesh: ${e instanceof Error ? e.message : String(e)}`);
      }
      total = mesh ? mesh.triangles.length / 3 : 0;
      fills = mesh ? angleColors(minAngles(mesh.vertices, mesh.triangles), 0.7) : [];
      const q = mesh && total > 0 ? quality(mesh) : null;
      host.setStat('triangles', 'triangles', total);
      host.setStat('vertices', 'vertices', mesh ? mesh.vertices.length / 2 : 0);
      host.setStat('min-angle', 'smallest angle', q ? deg(q.minAngle) : '-');
      host.setStat('max-angle', 'largest angle', q ? deg(q.maxAngle) : '-');
      host.setStat('below20', 'triangles with an angle below 20', q ? q.below20 : '-');
      for (const b of [play, stepButton, finishButton]) b.disabled = !front;
      show(total);
    }

    /** Shows the mesh after `k` advancing-front steps (the whole mesh for the other kinds). */
    function show(k: number) {
      step = Math.max(0, Math.min(total, k));
      frontEdges = [];
      if (front) {
        // The front before step 0 is the boundary (directed edges); each triangle removes the front
        // edges it covers (their reverses) and adds its other edges.
        const n = front.mesh.vertices.length / 2;
        const edges = new Set<number>();
        for (let s = 0; s < front.mesh.segments.length; s += 2) edges.add(front.mesh.segments[s] * n + front.mesh.segments[s + 1]);
        const t = front.triangles;
        for (let j = 0; j < step; j++) {
          for (let e = 0; e < 3; e++) {
            const [u, v] = [t[3 * j + e], t[3 * j + ((e + 1) % 3)]];
            if (!edges.delete(v * n + u)) edges.add(u * n + v);
          }
        }
        for (const key of edges) frontEdges.push(Math.floor(key / n), key % n);
        host.setStat('front-step', 'front steps', step);
        host.setStat('front-edges', 'front edges', edges.size);
        if (step > 0 && step < total) {
          const apex = front.apex[step - 1];
          host.message(
            `Step ${step}: ${apex === 'existing' ? 'a front vertex close enough closed the triangle' : apex === 'new' ? 'a new vertex was placed, near-equilateral on the front edge' : 'the last bits of the front were closed by a constrained Delaunay triangulation'}.`,
          );
        } else host.message(WHY.advancingFront);
      } else {
        host.setStat('front-step', 'front steps', '-');
        host.setStat('front-edges', 'front edges', '-');
      }
      host.redraw();
    }

    host.onFrame = () => {
      scene.clear('fill').clear('edges').clear('segments').clear('cells').clear('shape').clear('front').clear('latest');
      drawPslg(scene, 'shape', pslg, fade(colors.highlight, 0.8));
      if (showCells && cells.length) {
        const coords: number[] = [];
        const offsets = [0];
        for (let i = 0; i < cells.length; i += 4) {
          const [x0, y0, x1, y1] = [cells[i], cells[i + 1], cells[i + 2], cells[i + 3]];
          coords.push(x0, y0, x1, y0, x1, y1, x0, y1);
          offsets.push(coords.length / 2);
        }
        scene.polygons('cells', coords, Uint32Array.from(offsets), { stroke: fade(colors.edge, 0.7), width: 1 });
      }
      if (!mesh || step === 0) {
        if (front) scene.segments('front', front.mesh.vertices, frontEdges, { color: colors.point, width: 3 });
        return;
      }
      const tris = mesh.triangles.subarray(0, 3 * step);
      scene.triangles('fill', mesh.vertices, tris, fills.slice(0, step));
      scene.segments('edges', mesh.vertices, meshEdges(tris), { color: fade(colors.ink, 0.55), width: 0.75 });
      scene.segments('segments', mesh.vertices, mesh.segments, { color: colors.ink, width: 1.5 });
      if (front && step < total) {
        scene.segments('front', mesh.vertices, frontEdges, { color: colors.point, width: 3 });
        scene.polyline('latest', triangleCorners(mesh.vertices, mesh.triangles.subarray(3 * step - 3, 3 * step)), true, { color: colors.highlight, width: 3 });
      }
    };

    host.select('shape', 'shape', Object.entries(SHAPES).map(([k, s]) => [k, s.label]), shape, (v) => {
      shape = v;
      update();
    });
    host.select('kind', 'mesh', KINDS, kind, (v) => {
      kind = v;
      update();
    });
    host.slider('size', 'size', 15, 60, 5, size, (v) => {
      size = v;
      update();
    });
    host.toggle('cells', 'quadtree cells', showCells, (on) => {
      showCells = on;
      host.redraw();
    });
    const play = player.attach(
      host.button('play', 'play the front', () => {
        if (!player.playing && step >= total) show(0);
        player.toggle();
      }),
    );
    const stepButton = host.button('step', 'step', () => {
      player.set(false);
      show(step >= total ? 1 : step + 1);
    });
    const finishButton = host.button('finish', 'to the end', () => {
      player.set(false);
      show(total);
    });
    offerMesh(host, () => (mesh ? { ...mesh, holes: pslg.holes } : null));
    update();
    return {
      unmount: () => {
        player.stop();
      },
    };
  },
};
