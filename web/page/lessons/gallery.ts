// Lesson "A gallery of meshes" (curriculum idea 17): one domain meshed by each method of the
// chapter (a structured grid, the advancing front, Ruppert with circumcentres, the small-angle
// protection at a small input angle, off-centres, refinement alternated with ODT smoothing) and two 3D
// meshes (a torus, a wedge with a sharp 30-degree edge) through the 3D view. Each shows its vertex
// and element counts and its smallest angle, and links to the lesson that explains it.

import { advancingFront, fade, mesh3d, optimize, palette, refine, structuredMesh, type Mesh2D, type Mesh3dResult, type Pslg, type View3d } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { Stage3d } from '../stage3d.js';
import { PslgBuilder, STEINER_BUDGET, angleColors, circlePoints, deg, meshEdges, minAngles } from '../pslg.js';
import { domains as solids } from './mesh3d.js';

/** The apex of the V inside the domain: two segments at an input angle of about 12.5 degrees. */
const APEX: [number, number] = [780, 300];

/** A plate with a round hole, a square hole and (`withV`) a V of two segments meeting at a small
 * angle inside: the structured meshes take closed rings only, so they get the plate without it. */
function plate(withV: boolean): Pslg {
  const b = new PslgBuilder().ring([80, 80, 820, 80, 820, 520, 80, 520]);
  if (withV) b.chain([620, 150, APEX[0], APEX[1], 620, 205]);
  return b.ring(circlePoints(270, 300, 100, 24)).hole(270, 300).ring([440, 380, 510, 380, 510, 450, 440, 450]).hole(475, 415).build();
}

interface Method {
  label: string;
  /** The lesson that explains it: its id and title. */
  lesson: [string, string];
  text: string;
  /** 2D methods: the mesh at angle bound `alpha`; 3D: null (see SOLIDS). */
  mesh: ((pslg: Pslg, alpha: number) => Mesh2D) | null;
  /** Whether it meshes the plate with the V (only closed rings otherwise). */
  withV?: boolean;
}

/** Edge length of the structured meshes, world units. */
const SIZE = 24;

const METHODS: Record<string, Method> = {
  grid: {
    label: 'structured: a regular grid',
    lesson: ['structured-meshes', 'Structured meshes'],
    text:
      'A regular grid of whole cells inside the domain: perfect triangles, a staircase boundary that misses the shape. ' +
      'Structured meshes take closed rings only: no V here.',
    mesh: (p) => structuredMesh(p, 'grid', { size: SIZE }),
  },
  front: {
    label: 'structured: advancing front',
    lesson: ['structured-meshes', 'Structured meshes'],
    text: 'Triangles grown inward from the boundary: near-equilateral along it, worse where the fronts meet; no guarantee. Closed rings only: no V here.',
    mesh: (p) => advancingFront(p, { size: SIZE }).mesh,
  },
  ruppert: {
    label: 'Ruppert (circumcentres)',
    lesson: ['ruppert-steps', 'Ruppert, step by step'],
    text: 'Delaunay refinement with circumcentres and diametral circles, as in Ruppert\'s paper: every angle at least the bound, except next to the V\'s small input angle.',
    mesh: (p, a) => refine(p, { minAngle: a, offCenters: false, encroachment: 'circle', maxSteiner: STEINER_BUDGET }),
    withV: true,
  },
  small: {
    label: 'small-angle protection (zoom on the V)',
    lesson: ['small-angles', 'Small input angles'],
    text:
      'Zoomed twice on the apex of the V (an input angle of 12.5°), Steiner points in vermilion: the sides are split on concentric shells ' +
      'around the apex, and the skinny triangles between them (purple) are left on purpose and reported as unfixed, so the refinement ends.',
    mesh: (p, a) => refine(p, { minAngle: a, maxSteiner: STEINER_BUDGET }),
    withV: true,
  },
  off: {
    label: 'off-centres',
    lesson: ['off-centers', 'Off-centres against circumcentres'],
    text: 'Ungor\'s off-centres instead of circumcentres (the library\'s default): the same guarantees with fewer points.',
    mesh: (p, a) => refine(p, { minAngle: a, maxSteiner: STEINER_BUDGET }),
    withV: true,
  },
  optimized: {
    label: 'optimization: refinement + ODT',
    lesson: ['refine-smooth', 'Refine, smooth, repeat'],
    text: 'Refinement alternated with ODT smoothing: the angles gather towards 60°, the bound is restored after each smoothing round.',
    mesh: (p, a) => optimize(p, { refine: { minAngle: a, maxSteiner: STEINER_BUDGET }, smoothing: 'odt', steps: 5, rounds: 3 }),
    withV: true,
  },
  solid: {
    label: '3D: tetrahedra of a torus',
    lesson: ['mesh3d-refine', 'Refinement in 3D'],
    text: 'Delaunay refinement of a torus into tetrahedra, then ODT and sliver perturbation; the tetrahedra of one half are drawn. Drag to turn it.',
    mesh: null,
  },
  sharp: {
    label: '3D: sharp features (a 30° edge)',
    lesson: ['mesh3d-boundary', '3D constraints and encroachment'],
    text:
      'A wedge whose edge has a 30° dihedral angle: a sharp feature, protected (faces meeting there do not encroach each ' +
      'other) so that refinement ends; the tetrahedra near it may keep worse shapes. One half drawn; drag to turn it.',
    mesh: null,
  },
};

/** The 3D meshes: which solid of the 3D lessons, with which options. */
const SOLIDS: Record<string, { domain: string; volume: number }> = {
  solid: { domain: 'torus', volume: 0 },
  sharp: { domain: 'wedge', volume: 2.5 },
};

export const galleryLesson: Lesson = {
  id: 'gallery',
  title: 'A gallery of meshes',
  chapter: 'meshing',
  idea:
    'The chapter in one domain: <b>structured</b> meshes (a regular grid, the advancing front), <b>Delaunay refinement</b> ' +
    '(Ruppert), the <b>protection of small angles</b>, <b>off-centres</b>, <b>optimization</b> (refinement alternated ' +
    'with smoothing), and <b>3D</b> tetrahedral meshes, where <b>sharp features</b> (edges with a small dihedral ' +
    'angle) need the same care as small angles in 2D. Pick a method and compare the counts and the smallest angle; ' +
    'the link below the controls goes to the lesson that explains it. Colour is each triangle\'s smallest angle, ' +
    'dark for slivers, yellow near 60&deg;.',

  mount(host: LessonHost) {
    const colors = palette();
    const plates = { withV: plate(true), rings: plate(false) };
    let pslg = plates.withV;
    let [method, alpha] = ['off', 28];
    let mesh: Mesh2D | null = null;
    let solid: Mesh3dResult | null = null;
    let fills: number[] = [];
    let zoom = 1;
    let stage: Stage3d | null = null;
    let draw3d: ((context: CanvasRenderingContext2D) => void) | null = null;
    let shown3d = false;
    const scene = host.scene.order('fill', 'edges', 'segments', 'input', 'splits');
    const is3d = () => METHODS[method].mesh === null;

    // The link to the lesson of the method shown.
    const where = document.createElement('p');
    where.className = 'gallery-link';
    const link = document.createElement('a');
    link.id = 'gallery-link';
    where.append('Explained in: ', link);

    /** The 3D view, made the first time a 3D method is picked; the canvas then shows the view or
     * the scene, whichever the method needs (the scene in full after the view drew over it). */
    function ensureStage(): Stage3d {
      if (stage) return stage;
      stage = new Stage3d(host);
      draw3d = host.drawFrame;
      host.drawFrame = (context) => {
        if (is3d()) {
          draw3d?.(context);
          shown3d = true;
        } else {
          host.scene.draw(context, shown3d);
          shown3d = false;
        }
      };
      stage.onFill = (view: View3d) => {
        if (!solid) return;
        const V = solid.vertices;
        const T = solid.tetrahedra;
        // The half y <= the middle (across the wedge's sharp edge, which runs along y).
        let [lo, hi] = [Infinity, -Infinity];
        for (let i = 1; i < V.length; i += 3) [lo, hi] = [Math.min(lo, V[i]), Math.max(hi, V[i])];
        const cut = (lo + hi) / 2;
        const cols: number[] = [];
        for (let t = 0; t < T.length; t += 4) {
          const y = (V[3 * T[t] + 1] + V[3 * T[t + 1] + 1] + V[3 * T[t + 2] + 1] + V[3 * T[t + 3] + 1]) / 4;
          cols.push(y <= cut ? 0xd4d4d4ff : 0);
        }
        view.tetrahedra(V, T, { colors: cols, explode: 0.08, wireframe: fade(colors.ink, 0.6) });
      };
      return stage;
    }

    function update() {
      const m = METHODS[method];
      [mesh, solid] = [null, null];
      link.href = `#${m.lesson[0]}`;
      link.textContent = m.lesson[1];
      if (m.mesh) {
        pslg = m.withV ? plates.withV : plates.rings;
        try {
          mesh = m.mesh(pslg, alpha);
          host.message(m.text);
        } catch (e) {
          host.message(`No mesh: ${e instanceof Error ? e.message : String(e)}`);
        }
        zoom = method === 'small' ? 2 : 1;
        const mins = mesh ? minAngles(mesh.vertices, mesh.triangles) : new Float64Array(0);
        fills = angleColors(mins, 0.75);
        const unfixed = new Set(mesh?.stats.unfixed ?? []);
        if (method === 'small') unfixed.forEach((t) => (fills[t] = fade(colors.highlight, 0.95)));
        host.setStat('vertices', 'vertices', mesh ? mesh.vertices.length / 2 : '-');
        host.setStat('triangles', 'triangles', mesh ? mesh.triangles.length / 3 : '-');
        host.setStat('tetrahedra', 'tetrahedra', '-');
        let rest = Infinity;
        mins.forEach((a, t) => {
          if (!unfixed.has(t)) rest = Math.min(rest, a);
        });
        host.setStat('min-angle', 'smallest angle (dihedral in 3D)', mins.length ? deg(Math.min(...mins)) : '-');
        host.setStat('unfixed', 'triangles left below the bound', mesh ? mesh.stats.unfixed.length : '-');
        host.setStat('min-angle-rest', 'smallest angle of the others', mins.length ? deg(rest) : '-');
      } else {
        const s = ensureStage();
        const d = solids()[SOLIDS[method].domain];
        const e = SOLIDS[method].volume;
        solid = mesh3d(d.surface, e > 0 ? { maxVolume: d.volume / 10 ** e } : {});
        const q = solid.report.quality;
        host.setStat('vertices', 'vertices', solid.vertices.length / 3);
        host.setStat('triangles', 'triangles', '-');
        host.setStat('tetrahedra', 'tetrahedra', q.tetrahedra);
        host.setStat('min-angle', 'smallest angle (dihedral in 3D)', deg(q.minDihedral));
        host.setStat('unfixed', 'triangles left below the bound', '-');
        host.setStat('min-angle-rest', 'smallest angle of the others', '-');
        host.message(m.text);
        s.changed(true);
      }
      host.redraw();
    }

    /** The world magnified `zoom` times about the apex of the V, which moves to the centre. */
    const magnify = (coords: ArrayLike<number>) =>
      zoom === 1 ? Array.from(coords) : Array.from(coords, (c, i) => (i % 2 ? 300 : 450) + (c - APEX[i % 2]) * zoom);

    host.onFrame = () => {
      for (const l of ['fill', 'edges', 'segments', 'input', 'splits']) scene.clear(l);
      if (is3d()) return;
      const input = magnify(pslg.vertices);
      scene.segments('input', input, pslg.segments, { color: fade(colors.highlight, 0.8), width: 1.5 });
      if (!mesh || mesh.triangles.length === 0) return;
      const v = magnify(mesh.vertices);
      scene.triangles('fill', v, mesh.triangles, fills);
      scene.segments('edges', v, meshEdges(mesh.triangles), { color: fade(colors.ink, 0.55), width: 0.75 });
      scene.segments('segments', v, mesh.segments, { color: colors.ink, width: 2 });
      if (method === 'small') scene.points('splits', v.slice(pslg.vertices.length), { color: colors.point, radius: 2.5 });
    };

    host.select('method', 'method', Object.entries(METHODS).map(([k, m]) => [k, m.label]), method, (v) => {
      method = v;
      update();
    });
    host.slider('min-angle-bound', 'angle bound for refinement (degrees)', 20, 33, 1, alpha, (v) => {
      alpha = v;
      if (!is3d() && method !== 'grid' && method !== 'front') update();
    });
    host.controls.append(where);
    update();
    return { unmount: () => stage?.free() };
  },
};
