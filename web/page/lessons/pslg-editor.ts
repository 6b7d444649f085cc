// Lesson "A PSLG": the input of Ruppert's algorithm, edited by hand. Points, segments joining them,
// hole seeds; the constrained Delaunay triangulation of the domain is recomputed at every change,
// and the library's own message is shown when the graph is not a valid PSLG.

import { constrained, orient2d, palette, fade, type Mesh2D } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { drawMesh, lake } from '../pslg.js';

type Mode = 'points' | 'segments' | 'holes';

const HINTS: Record<Mode, string> = {
  points: 'click to add a vertex',
  segments: 'click two vertices to join them by a segment (empty space adds a vertex there)',
  holes: 'click inside a closed loop of segments to make it a hole',
};

/** "1 hole", "2 holes". */
function count(n: number, one: string, many = `${one}s`): string {
  return `${n} ${n === 1 ? one : many}`;
}

/** Whether segments ab and cd cross at a point inside both (the conflict the library rejects),
 * by the package's exact orientation test. */
function properlyCross(v: number[], a: number, b: number, c: number, d: number): boolean {
  const orient = (p: number, q: number, r: number) => Math.sign(orient2d(v[2 * p], v[2 * p + 1], v[2 * q], v[2 * q + 1], v[2 * r], v[2 * r + 1]));
  if (a === c || a === d || b === c || b === d) return false;
  return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

export const pslgEditorLesson: Lesson = {
  id: 'pslg-editor',
  title: 'A PSLG',
  chapter: 'meshing',
  idea:
    'Ruppert\'s algorithm meshes a <b>planar straight-line graph</b> (PSLG): vertices, and <b>segments</b> joining ' +
    'them that must appear in the mesh and may meet only at their ends. Closed loops of segments bound the ' +
    '<b>domain</b>; a <b>hole seed</b> removes the region around it up to the segments. Build one: the ' +
    '<b>constrained Delaunay triangulation</b> of the domain (Delaunay except where a segment forbids it, no new ' +
    'points) follows every change. Cross two segments to see what the library says; right-click (or Delete) removes a vertex or a seed.',

  mount(host: LessonHost) {
    const colors = palette();
    let vertices: number[] = [];
    let segments: number[] = [];
    let holes: number[] = [];
    let mode: Mode = 'points';
    let pending = -1;
    let mesh: Mesh2D | null = null;
    let crossing: number[] = [];
    /** The library's message when the graph is not a valid PSLG. */
    let problem: string | null = null;
    const history: string[] = [];
    const scene = host.scene.order('fill', 'edges', 'segments', 'input', 'crossing', 'vertices', 'holes', 'pending');

    function save() {
      history.push(JSON.stringify({ vertices, segments, holes }));
    }

    function update() {
      pending = Math.min(pending, vertices.length / 2 - 1);
      host.setStat('vertices', 'vertices', vertices.length / 2);
      host.setStat('segments', 'segments', segments.length / 2);
      host.setStat('holes', 'holes', holes.length / 2);
      crossing = [];
      for (let i = 0; i < segments.length; i += 2) {
        for (let j = i + 2; j < segments.length; j += 2) {
          if (properlyCross(vertices, segments[i], segments[i + 1], segments[j], segments[j + 1])) {
            crossing.push(segments[i], segments[i + 1], segments[j], segments[j + 1]);
          }
        }
      }
      problem = null;
      try {
        // No segment, no domain: nothing to ask the library yet.
        mesh = segments.length ? constrained({ vertices, segments, holes }) : null;
        host.message(segments.length ? HINTS[mode] : `${HINTS[mode]}; join vertices by segments into a closed loop to bound a domain`);
      } catch (e) {
        // The library names the problem (crossing segments, a seed outside the domain, no area...).
        mesh = null;
        problem = e instanceof Error ? e.message : String(e);
        host.message(problem);
      }
      host.setStat('triangles', 'triangles', mesh ? mesh.triangles.length / 3 : 0);
      host.redraw();
    }

    host.onFrame = () => {
      if (mesh) drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, fade(colors.accent, 0.3));
      else scene.clear('fill').clear('edges').clear('segments');
      scene.clear('input').clear('crossing').clear('vertices').clear('holes').clear('pending');
      scene.segments('input', vertices, segments, { color: colors.ink, width: 2 });
      scene.segments('crossing', vertices, crossing, { color: colors.highlight, width: 3.5 });
      scene.points('vertices', vertices, { color: colors.ink, radius: 4 });
      const r = 7;
      const marks: number[] = [];
      for (let h = 0; h < holes.length; h += 2) {
        const [x, y] = [holes[h], holes[h + 1]];
        marks.push(x - r, y - r, x + r, y + r, x - r, y + r, x + r, y - r);
      }
      scene.segments('holes', marks, Array.from({ length: marks.length / 2 }, (_, i) => i), { color: colors.point, width: 2.5 });
      if (pending >= 0) scene.points('pending', [vertices[2 * pending], vertices[2 * pending + 1]], { color: colors.highlight, radius: 5, state: 'selected' });
    };

    /** The vertex within a few pixels of (x, y), or -1. */
    function vertexAt(x: number, y: number): number {
      const reach = 12 * host.worldPerPixel;
      let [best, bestD] = [-1, reach];
      for (let i = 0; i < vertices.length; i += 2) {
        const d = Math.hypot(vertices[i] - x, vertices[i + 1] - y);
        if (d <= bestD) [best, bestD] = [i / 2, d];
      }
      return best;
    }

    host.listen(host.canvas, 'pointerdown', (e) => {
      if (e.button !== 0) return;
      const [x, y] = host.worldOf(e);
      if (mode === 'holes') {
        save();
        holes.push(x, y);
      } else if (mode === 'points') {
        if (vertexAt(x, y) >= 0) return;
        save();
        vertices.push(x, y);
      } else {
        let v = vertexAt(x, y);
        if (v < 0) {
          save();
          vertices.push(x, y);
          v = vertices.length / 2 - 1;
        }
        if (pending < 0) pending = v;
        else if (pending === v) pending = -1;
        else {
          const [a, b] = [Math.min(pending, v), Math.max(pending, v)];
          const known = segments.some((_, s) => s % 2 === 0 && Math.min(segments[s], segments[s + 1]) === a && Math.max(segments[s], segments[s + 1]) === b);
          if (!known) {
            save();
            segments.push(pending, v);
          }
          pending = -1;
        }
      }
      update();
    });

    // Right-click (or Delete at the keyboard cursor) removes the hole seed or the vertex under the
    // pointer, with the vertex's segments.
    host.listen(host.canvas, 'contextmenu', (e) => {
      e.preventDefault();
      const [x, y] = host.worldOf(e);
      const reach = 12 * host.worldPerPixel;
      for (let h = 0; h < holes.length; h += 2) {
        if (Math.hypot(holes[h] - x, holes[h + 1] - y) <= reach) {
          save();
          holes.splice(h, 2);
          update();
          return;
        }
      }
      const v = vertexAt(x, y);
      if (v < 0) return;
      save();
      vertices.splice(2 * v, 2);
      const kept: number[] = [];
      for (let s = 0; s < segments.length; s += 2) {
        const [a, b] = [segments[s], segments[s + 1]];
        if (a !== v && b !== v) kept.push(a > v ? a - 1 : a, b > v ? b - 1 : b);
      }
      segments = kept;
      pending = -1;
      update();
    });

    host.select('mode', 'click adds', [['points', 'points'], ['segments', 'segments'], ['holes', 'hole seeds']], mode, (v) => {
      mode = v as Mode;
      pending = -1;
      update();
    });
    host.button('undo', 'undo', () => {
      const last = history.pop();
      if (!last) return;
      ({ vertices, segments, holes } = JSON.parse(last) as { vertices: number[]; segments: number[]; holes: number[] });
      pending = -1;
      update();
    });
    host.button('clear', 'clear', () => {
      save();
      [vertices, segments, holes, pending] = [[], [], [], -1];
      update();
    });
    host.button('example', 'example', () => {
      save();
      const p = lake();
      [vertices, segments, holes, pending] = [Array.from(p.vertices), Array.from(p.segments), Array.from(p.holes ?? []), -1];
      update();
    });
    /** Replaces the graph (from a file or a link), undoable. */
    function replace(v: ArrayLike<number>, s: ArrayLike<number>, h: ArrayLike<number>) {
      save();
      [vertices, segments, holes, pending] = [Array.from(v), Array.from(s), Array.from(h), -1];
      update();
    }
    host.offer({
      accepts: ['pslg'],
      load(data, name) {
        if (data.kind !== 'pslg') return;
        replace(data.pslg.vertices, data.pslg.segments, data.pslg.holes);
        host.message(`${name}: ${problem ?? `${count(vertices.length / 2, 'vertex', 'vertices')}, ${count(segments.length / 2, 'segment')}, ${count(holes.length / 2, 'hole')}; ${HINTS[mode]}`}`);
      },
      mesh: () => (mesh ? { dimension: 2, vertices: mesh.vertices, triangles: mesh.triangles, segments: mesh.segments, holes } : { dimension: 2, vertices, triangles: [], segments, holes }),
      getState: () => ({ vertices, segments, holes }),
      setState(state) {
        const st = (state ?? {}) as Record<string, unknown>;
        const numbers = (a: unknown, ints: boolean) =>
          Array.isArray(a) && a.every((x) => typeof x === 'number' && (ints ? Number.isInteger(x) && x >= 0 : Number.isFinite(x)));
        if (!numbers(st.vertices, false) || !numbers(st.segments, true) || !numbers(st.holes, false)) {
          host.message('the link\u2019s PSLG is not lists of numbers (vertices, segments, holes)');
          return;
        }
        replace(st.vertices as number[], st.segments as number[], st.holes as number[]);
      },
    });
    update();
    return { unmount: () => {} };
  },
};
