// Lessons "3D constraints and encroachment", "Refinement in 3D" and "Slivers after refinement"
// (curriculum idea 30): tetrahedral meshing of polyhedral domains by `mesh3d` (boundary recovery,
// Delaunay refinement, sliver removal by ODT, perturbation and exudation), seen through its report,
// a clipping plane and the dihedral angles of the tetrahedra (the package's, for colouring). The
// meshing runs in the page's worker (host.compute, web/page/jobs.ts); drawing stays here.

import {
  FEATURE_KINDS, circumcenters3d, fade, minDihedrals, palette, polyhedron,
  type FeatureKind, type Mesh3dOptions, type Mesh3dResult, type Polyhedron, type Surface, type View3d,
} from 'crustmesh';
import type { Lesson, LessonHost } from '../lesson.js';
import type { ExportedMesh } from '../files.js';
import { Stage3d, viewControls } from '../stage3d.js';

/** A mesh for the toolbar's "Save mesh": its tetrahedra (Medit `.mesh`, TetGen `.node` / `.ele`)
 * and its boundary as a surface (`.off`, `.ply`, `.obj`). */
function exported(m: Mesh3dResult | null | undefined): ExportedMesh | null {
  return m ? { dimension: 3, vertices: m.vertices, triangles: m.boundary, tetrahedra: m.tetrahedra } : null;
}

type V = [number, number, number];
const at = (c: ArrayLike<number>, i: number): V => [c[3 * i], c[3 * i + 1], c[3 * i + 2]];

// ---- The test domains: the package's polyhedra -------------------------------------------------------

export interface Domain {
  text: string;
  surface: Surface;
  volume: number;
}

function domain(text: string, p: Polyhedron): Domain {
  return { text, surface: { vertices: p.vertices, triangles: p.triangles }, volume: p.volume };
}

let domainCache: Record<string, Domain> | null = null;
/** The solids of the 3D lessons (also the gallery's), built once. */
export function domains(): Record<string, Domain> {
  domainCache ??= {
    cube: domain('cube', polyhedron('cube')),
    wedge: domain('wedge (a 30\u00b0 edge)', polyhedron('wedge', { angle: 30 })),
    icosphere: domain('icosphere (80 triangles)', polyhedron('icosphere', { subdivisions: 1 })),
    torus: domain('torus (144 triangles)', polyhedron('torus', { majorRadius: 1, minorRadius: 0.4, majorSegments: 12, minorSegments: 6 })),
  };
  return domainCache;
}

const DOMAIN_OPTIONS = (): [string, string][] => Object.entries(domains()).map(([k, d]) => [k, d.text]);

/** The volume bound for slider value e: the domain's volume / 10^e (0: no bound). */
function volumeBound(d: Domain, e: number): Mesh3dOptions {
  return e > 0 ? { maxVolume: d.volume / 10 ** e } : {};
}

/** A starting volume bound per domain (slider exponent): a few hundred to two thousand tetrahedra. */
const START_BOUND: Record<string, number> = { cube: 2.5, wedge: 3, icosphere: 2.5, torus: 0 };

// ---- Boundary recovery, from the mesh's own account of its vertices --------------------------------

interface Recovery {
  /** Steiner points on input edges, inside facets, inside the domain (flat x, y, z). */
  edgePoints: number[];
  facePoints: number[];
  interiorPoints: number[];
}

/** The Steiner points by the input feature `mesh3d` put each on (`featureKinds`). */
function recovery(m: Mesh3dResult): Recovery {
  const out: Recovery = { edgePoints: [], facePoints: [], interiorPoints: [] };
  const lists: Record<FeatureKind, number[] | null> = { corner: null, edge: out.edgePoints, facet: out.facePoints, interior: out.interiorPoints };
  for (let v = 0; v < m.featureKinds.length; v++) lists[FEATURE_KINDS[m.featureKinds[v]]]?.push(...at(m.vertices, v));
  return out;
}

// ---- Spheres drawn as dots: constructions for the picture only (every decision is the mesher's) ----

const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V, b: V) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: V) => Math.sqrt(dot(a, a));
/** The vector product, to span the plane of a drawn circle. */
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** Dots on a circle of centre c, radius r, in the plane spanned by the unit vectors e1, e2. */
function circleDots(out: number[], c: V, r: number, e1: V, e2: V, n = 28): void {
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    const [x, y] = [r * Math.cos(a), r * Math.sin(a)];
    out.push(c[0] + x * e1[0] + y * e2[0], c[1] + x * e1[1] + y * e2[1], c[2] + x * e1[2] + y * e2[2]);
  }
}

/** Two unit vectors orthogonal to the unit vector u and to each other. */
function frame(u: V): [V, V] {
  const t: V = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const e1 = cross(u, t);
  const l1 = norm(e1);
  const a: V = [e1[0] / l1, e1[1] / l1, e1[2] / l1];
  return [a, cross(u, a)];
}

/** Three great circles of the diametral sphere of each subsegment. */
function diametralDots(V: ArrayLike<number>, subsegments: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let i = 0; i < subsegments.length; i += 2) {
    const a = at(V, subsegments[i]), b = at(V, subsegments[i + 1]);
    const d = sub(b, a);
    const l = norm(d);
    const u: V = [d[0] / l, d[1] / l, d[2] / l];
    const c: V = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
    const [e1, e2] = frame(u);
    circleDots(out, c, l / 2, e1, e2);
    circleDots(out, c, l / 2, u, e1);
    circleDots(out, c, l / 2, u, e2);
  }
  return out;
}

/** The equator (circumcircle) of the equatorial sphere of each boundary face: around the face's
 * circumcentre (the package's), in the face's plane. */
function equatorDots(V: ArrayLike<number>, faces: ArrayLike<number>): number[] {
  const out: number[] = [];
  const centres = circumcenters3d(V, faces, 3);
  for (let k = 0; k < faces.length; k += 3) {
    const o = at(centres, k / 3);
    if (!o.every(Number.isFinite)) continue;
    const a = at(V, faces[k]), b = at(V, faces[k + 1]), c = at(V, faces[k + 2]);
    const n = cross(sub(b, a), sub(c, a));
    const ln = norm(n);
    const [e1, e2] = frame([n[0] / ln, n[1] / ln, n[2] / ln]);
    circleDots(out, o, norm(sub(a, o)), e1, e2, 20);
  }
  return out;
}

/** Which side of the plane x = c each tetrahedron is on: -1 all vertices at or below, 1 all above,
 * 0 cut by the plane. */
function sides(V: ArrayLike<number>, tets: ArrayLike<number>, c: number): Int8Array {
  const out = new Int8Array(tets.length / 4);
  for (let t = 0; t < out.length; t++) {
    let below = 0;
    for (let k = 0; k < 4; k++) if (V[3 * tets[4 * t + k]] <= c) below++;
    out[t] = below === 4 ? -1 : below === 0 ? 1 : 0;
  }
  return out;
}

/** The x range of a mesh's vertices. */
function xRange(V: ArrayLike<number>): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < V.length; i += 3) {
    lo = Math.min(lo, V[i]);
    hi = Math.max(hi, V[i]);
  }
  return [lo, hi];
}

const NEUTRAL = 0xd4d4d4ff;

// ---- Lesson 1 ---------------------------------------------------------------------------------------

export const boundaryRecoveryLesson: Lesson = {
  id: 'mesh3d-boundary',
  title: '3D constraints and encroachment',
  chapter: 'meshing',
  idea:
    'In 3D the input is a polyhedron: its constraints are <b>edges</b> and <b>faces</b>, and the Delaunay ' +
    'tetrahedralization of its vertices need not contain them. <b>Boundary recovery</b> adds Steiner points until ' +
    'every input edge is a chain of Delaunay edges (<b>subsegments</b>) and every input face a union of Delaunay ' +
    'triangles (<b>subfaces</b>). A subsegment is <b>encroached</b> by a vertex inside its <b>diametral sphere</b>: split ' +
    'it at its midpoint (red points). A subface is encroached by a vertex inside its <b>equatorial sphere</b> (the ' +
    'smallest sphere through its corners, centred on it): split it at its circumcentre (blue points), unless that ' +
    'point encroaches a subsegment, which is split instead. A circumcentre that refinement wants to insert inside ' +
    'may encroach edges or faces too: it yields to them. Tighten the volume bound to see the cascade.',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape = 'cube';
    let exponent = 2.5;
    let spheres = true;
    let equators = false;
    let mesh: Mesh3dResult | null = null;
    /** The domain of `mesh` (the drop-down may have moved on while the next one is computed). */
    let meshDomain: Domain | null = null;
    let rec: Recovery | null = null;
    let dia: number[] = [];
    let eq: number[] = [];

    function compute() {
      const d = domains()[shape];
      host.compute('mesh3d', { surface: d.surface, options: { ...volumeBound(d, exponent), odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 } }, (r) => show(d, r.mesh, r.ms));
    }

    function show(d: Domain, m: Mesh3dResult, ms: number) {
      mesh = m;
      meshDomain = d;
      rec = recovery(m);
      dia = diametralDots(m.vertices, m.subsegments);
      eq = equatorDots(m.vertices, m.boundary);
      const r = m.report;
      host.setStat('input', 'input vertices / triangles', `${d.surface.vertices.length / 3} / ${d.surface.triangles.length / 3}`);
      host.setStat('edge-points', 'points on edges', r.conform.edgePoints);
      host.setStat('face-points', 'points on faces', r.conform.facePoints);
      host.setStat('interior-points', 'points inside', r.refine.interiorPoints);
      host.setStat('yielded', 'circumcentres that yielded', r.refine.yielded);
      host.setStat('subsegments', 'subsegments', m.subsegments.length / 2);
      host.setStat('subfaces', 'subfaces', m.boundary.length / 3);
      host.setStat('tetrahedra', 'tetrahedra', m.tetrahedra.length / 4);
      host.setStat('complete', 'recovered', r.conform.complete ? 'yes' : 'no');
      host.setStat('drawn-edge-points', 'drawn: vermillion / blue', `${rec.edgePoints.length / 3} / ${rec.facePoints.length / 3}`);
      host.setStat('mesh-ms', 'mesh3d (ms)', ms.toFixed(0));
      stage.changed(true);
    }

    stage.onFill = (view: View3d) => {
      if (!mesh || !rec || !meshDomain) return;
      const d = meshDomain;
      view.surface(mesh.vertices, mesh.boundary, { color: NEUTRAL, back: 'hidden', wireframe: fade(colors.ink, 0.3) });
      view.segments(mesh.vertices, mesh.edges, { color: colors.ink, width: 2.5 });
      if (spheres) view.points(dia, { color: fade(colors.point, 0.55), radius: 1 });
      if (equators) view.points(eq, { color: fade(colors.edge, 0.5), radius: 1 });
      view.points(d.surface.vertices, { color: colors.ink, radius: 4 });
      view.points(rec.edgePoints, { color: colors.point, radius: 3.5 });
      view.points(rec.facePoints, { color: colors.edge, radius: 3 });
    };

    host.select('shape', 'domain', DOMAIN_OPTIONS(), shape, (v) => {
      shape = v;
      compute();
    });
    host.slider('volume', 'volume bound: domain volume / 10^', 0, 3, 0.25, exponent, (v) => {
      exponent = v;
      compute();
    });
    host.toggle('spheres', 'diametral spheres of the subsegments', spheres, (on) => {
      spheres = on;
      stage.changed();
    });
    host.toggle('equators', 'equators of the subfaces\u2019 equatorial spheres', equators, (on) => {
      equators = on;
      stage.changed();
    });
    host.offer({ mesh: () => exported(mesh), tetrahedral: true });
    viewControls(host, stage);
    compute();
    return { unmount: () => stage.free() };
  },
};

// ---- Lesson 2 ---------------------------------------------------------------------------------------

export const refinement3dLesson: Lesson = {
  id: 'mesh3d-refine',
  title: 'Refinement in 3D',
  chapter: 'meshing',
  idea:
    '<b>Delaunay refinement in 3D</b> (Shewchuk): after boundary recovery, insert the circumcentre of every ' +
    'tetrahedron whose <b>radius-edge ratio</b> (circumradius over shortest edge) exceeds the bound B, or whose volume ' +
    'exceeds the size bound; a circumcentre that encroaches a subsegment or a subface is not inserted, the encroached ' +
    'piece is split instead. For B &ge; 2 refinement provably terminates with a mesh of size O(optimal); in practice ' +
    'much smaller bounds work. The plane x = c cuts the mesh: the tetrahedra entirely on its near side are drawn, ' +
    'those it cuts in yellow. A radius-edge bound does not rule out <b>slivers</b> (next lesson).',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape = 'torus';
    let ratio = 2;
    let exponent = 0;
    let clip = 0.5;
    let mesh: Mesh3dResult | null = null;

    function compute() {
      const d = domains()[shape];
      host.compute('mesh3d', { surface: d.surface, options: { ...volumeBound(d, exponent), radiusEdge: ratio, odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 } }, (r) => show(r.mesh, r.ms));
    }

    function show(m: Mesh3dResult, ms: number) {
      mesh = m;
      const q = m.report.quality;
      host.setStat('tetrahedra', 'tetrahedra', q.tetrahedra);
      host.setStat('vertices', 'vertices', m.vertices.length / 3);
      host.setStat('max-radius-edge', 'max radius-edge', q.maxRadiusEdge.toFixed(3));
      host.setStat('min-dihedral', 'smallest dihedral (deg)', q.minDihedral.toFixed(1));
      host.setStat('complete', 'bounds met', m.report.complete ? 'yes' : 'no');
      host.setStat('mesh-ms', 'mesh3d (ms)', ms.toFixed(0));
      stage.changed(true);
    }

    stage.onFill = (view: View3d) => {
      if (!mesh) return;
      const [lo, hi] = xRange(mesh.vertices);
      const c = lo + clip * (hi - lo);
      const side = sides(mesh.vertices, mesh.tetrahedra, c);
      const cols: number[] = [];
      let shown = 0, cut = 0;
      for (let t = 0; t < side.length; t++) {
        if (side[t] < 0) shown++;
        else if (side[t] === 0) cut++;
        cols.push(side[t] < 0 ? NEUTRAL : side[t] === 0 ? colors.yellow : 0);
      }
      host.setStat('shown', 'drawn (near side / cut)', `${shown} / ${cut}`);
      view.tetrahedra(mesh.vertices, mesh.tetrahedra, { colors: cols, explode: 0.08, wireframe: fade(colors.ink, 0.6) });
    };

    host.select('shape', 'domain', DOMAIN_OPTIONS(), shape, (v) => {
      shape = v;
      // Each domain's own starting size bound (the torus's input triangles are already small).
      exponent = START_BOUND[shape];
      volume.value = String(exponent);
      (host.controls.querySelector('#volume-value') as HTMLOutputElement).value = String(exponent);
      compute();
    });
    host.slider('radius-edge', 'radius-edge bound B', 1.6, 4, 0.1, ratio, (v) => {
      ratio = v;
      compute();
    });
    const volume = host.slider('volume', 'volume bound: domain volume / 10^', 0, 3, 0.25, exponent, (v) => {
      exponent = v;
      compute();
    });
    host.slider('clip', 'clipping plane x = c (fraction of the width)', 0, 1, 0.02, clip, (v) => {
      clip = v;
      stage.changed();
    });
    host.offer({ mesh: () => exported(mesh), tetrahedral: true });
    viewControls(host, stage);
    compute();
    return { unmount: () => stage.free() };
  },
};

// ---- Lesson 3 ---------------------------------------------------------------------------------------

const STAGES: [string, string][] = [
  ['dr', 'Delaunay refinement (DR)'],
  ['odt', 'DR + optimization (ODT)'],
  ['perturbation', 'DR + ODT + sliver perturbation'],
  ['exudation', 'DR + ODT + perturbation + exudation'],
  ['exudation-only', 'DR + exudation alone'],
];
const STAGE_OPTIONS: Record<string, Mesh3dOptions> = {
  dr: { odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 },
  odt: { perturbationRounds: 0, exudationRounds: 0 },
  perturbation: { exudationRounds: 0 },
  exudation: {},
  'exudation-only': { odtIterations: 0, perturbationRounds: 0 },
};

export const sliverRemovalLesson: Lesson = {
  id: 'mesh3d-slivers',
  title: 'Slivers after refinement',
  chapter: 'meshing',
  idea:
    'Delaunay refinement leaves <b>slivers</b>: flat tetrahedra with a good radius-edge ratio but a tiny ' +
    '<b>dihedral angle</b> (red: smallest dihedral below the sliver angle, drawn whole; the others grey, shrunk; the ' +
    'plane x = c cuts the mesh open). <b>Optimization</b> (ODT, Chen: move each interior vertex to the volume-weighted ' +
    'mean of its tetrahedra\u2019s circumcentres, and re-tetrahedralize) removes many of them; <b>sliver ' +
    'perturbation</b> (Tournois, Srinivasan, Alliez) tries small moves of the vertices of each remaining sliver, worst ' +
    'first, and keeps a move when the Delaunay tetrahedra it gives are better; <b>sliver exudation</b> (Cheng, Dey, ' +
    'Edelsbrunner, Facello, Teng) moves nothing: it gives vertices weights, below (0.45 N)<sup>2</sup> with N the ' +
    'nearest-neighbour distance, and the mesh becomes the <b>weighted</b> (regular) Delaunay tetrahedralization, where a ' +
    'heavier vertex\u2019s star grows over its neighbours and the sliver is flipped away. As on the slides (a real model: 1256 ' +
    'slivers under 15&deg; after DR, 55 after NODT, 0 after perturbation), compare the three stages and the smallest ' +
    'dihedral angles they reach.',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let shape = 'torus';
    let which = 'dr';
    let angle = 15;
    let clip = 0.5;
    let onlySlivers = false;
    const meshes = new Map<string, { mesh: Mesh3dResult; angles: Float64Array; ms: number }>();

    /** The five stages' meshes, one mesh3d call each, in the worker (progress: stage by stage). */
    function compute() {
      const d = domains()[shape];
      const variants = STAGES.map(([key]): [string, Mesh3dOptions] => [key, { ...volumeBound(d, START_BOUND[shape]), ...STAGE_OPTIONS[key], sliverAngle: 15 }]);
      host.compute('mesh3dVariants', { surface: d.surface, variants }, (results) => {
        meshes.clear();
        for (const { key, mesh, ms } of results) meshes.set(key, { mesh, angles: minDihedrals(mesh.vertices, mesh.tetrahedra), ms });
        report();
      }, { label: 'sliver removal stages' });
    }

    /** The numbers of all four stages, from the full run's report (at the slides' 15 degrees). */
    function report() {
      const full = meshes.get('exudation')!;
      const [dr, odt, pert, exud] = ['delaunay refinement', 'odt', 'perturbation', 'exudation'].map((s) => full.mesh.report.stages.find((x) => x.stage === s));
      host.setStat('slivers-dr', 'slivers < 15\u00b0 after DR', dr?.slivers ?? '-');
      host.setStat('slivers-odt', 'after ODT', odt?.slivers ?? '-');
      host.setStat('slivers-perturbation', 'after perturbation', pert?.slivers ?? '-');
      host.setStat('slivers-exudation', 'after exudation', exud?.slivers ?? '-');
      host.setStat('min-dr', 'smallest dihedral DR / ODT / perturbation / exudation (deg)',
        [dr, odt, pert, exud].map((s) => (s ? s.minDihedral.toFixed(1) : '-')).join(' / '));
      show(true);
    }

    function show(reframe = false) {
      const m = meshes.get(which);
      if (!m) return;
      host.setStat('reported-slivers', 'this mesh: slivers < 15\u00b0 in the report', m.mesh.report.quality.slivers);
      host.setStat('tetrahedra', 'tetrahedra', m.mesh.tetrahedra.length / 4);
      let least = 180;
      for (const a of m.angles) least = Math.min(least, a);
      host.setStat('min-dihedral', 'smallest dihedral (deg)', least.toFixed(2));
      host.setStat('mesh-ms', 'mesh3d (ms)', m.ms.toFixed(0));
      host.setStat('weighted', 'weighted vertices', m.mesh.report.exudation.weighted);
      stage.changed(reframe);
    }

    stage.onFill = (view: View3d) => {
      const m = meshes.get(which);
      if (!m) return;
      const [lo, hi] = xRange(m.mesh.vertices);
      const side = sides(m.mesh.vertices, m.mesh.tetrahedra, lo + clip * (hi - lo) + (clip >= 1 ? 1 : 0));
      // Two items: the slivers at full size, the others shrunk so the red shows between them.
      let red = 0;
      const slivers: number[] = [];
      const others: number[] = [];
      const T = m.mesh.tetrahedra;
      for (let t = 0; t < m.angles.length; t++) {
        const sliver = m.angles[t] < angle;
        if (sliver) red++;
        if (side[t] > 0) continue;
        if (sliver) slivers.push(T[4 * t], T[4 * t + 1], T[4 * t + 2], T[4 * t + 3]);
        else if (!onlySlivers) others.push(T[4 * t], T[4 * t + 1], T[4 * t + 2], T[4 * t + 3]);
      }
      host.setStat('slivers', 'red: slivers below the sliver angle', red);
      if (others.length) view.tetrahedra(m.mesh.vertices, others, { color: NEUTRAL, explode: 0.3, wireframe: fade(colors.ink, 0.4) });
      if (slivers.length) view.tetrahedra(m.mesh.vertices, slivers, { color: colors.point, explode: 0, wireframe: colors.ink });
    };

    host.select('stage', 'stage', STAGES, which, (v) => {
      which = v;
      show();
    });
    host.select('shape', 'domain', DOMAIN_OPTIONS(), shape, (v) => {
      shape = v;
      compute();
    });
    host.slider('sliver-angle', 'sliver angle (deg)', 1, 30, 1, angle, (v) => {
      angle = v;
      stage.changed();
    });
    host.slider('clip', 'clipping plane x = c (fraction of the width)', 0, 1, 0.02, clip, (v) => {
      clip = v;
      stage.changed();
    });
    host.toggle('only-slivers', 'slivers only', onlySlivers, (on) => {
      onlySlivers = on;
      stage.changed();
    });
    host.offer({ mesh: () => exported(meshes.get(which)?.mesh), tetrahedral: true });
    viewControls(host, stage);
    compute();
    return { unmount: () => stage.free() };
  },
};
