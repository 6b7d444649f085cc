// No trap for any argument (docs/BAD_INPUT.md, "Any argument"): every export of the package, every
// static method and every method and accessor of its classes, called a few hundred times with
// fast-check's garbage and with valid calls spoilt in one place, throws at most a plain Error with
// a message (or the caller's own marker), never a WebAssembly.RuntimeError or an internal error
// that restarted the module. The table gives one valid call per export (small inputs: no case
// allocates more than a few MB); tests/no-trap-harness.mjs derives the arguments from it.

import assert from 'node:assert/strict';
import init, * as crustmesh from 'crustmesh';
import { noTrapSuite } from './no-trap-harness.mjs';

await init();
const cm = crustmesh;

const SQ = () => [0, 0, 1, 0, 1, 1, 0, 1];
const square = () => ({ vertices: Float64Array.from(SQ()), segments: Uint32Array.of(0, 1, 1, 2, 2, 3, 3, 0) });
const squareMesh = () => {
  const m = cm.constrained(square());
  return { vertices: m.vertices, triangles: m.triangles, segments: m.segments };
};
const circle = (n = 16) => Float64Array.from({ length: 2 * n }, (_, k) => (k % 2 ? Math.sin : Math.cos)(Math.PI * 2 * Math.floor(k / 2) / n));
const curve = () => ({ points: circle(), closed: true });
const CUBE = cm.polyhedron('cube');
const cube = () => ({ vertices: CUBE.vertices.slice(), triangles: CUBE.triangles.slice() });
const CLOUD = cm.surfaceSamples({ kind: 'sphere', radius: 1 }, 40, 1);
const cloud = () => CLOUD.slice();
const TET = () => [Float64Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1), Uint32Array.of(0, 1, 2, 3)];
const style = () => ({ color: '#336699', width: 1, radius: 2, state: 'normal' });
const fns = { f: 1, g: 0 };

// One line per export: a valid call (a function returning fresh arguments), and for classes a
// valid instance's method arguments.
const table = {
  init: { valid: () => [] },
  default: { valid: () => [] },
  triangulate: { valid: () => [SQ()] },
  Delaunator: {
    valid: () => [Float64Array.from(SQ())],
    statics: { from: () => [[[0, 0], [1, 0], [0, 1]], (p) => p[0], (p) => p[1]] },
  },
  Delaunay: {
    valid: () => [SQ()],
    statics: { from: () => [[[0, 0], [1, 0], [0, 1]], (p) => p[0], (p) => p[1]] },
    methods: {
      neighbors: () => [0], find: () => [0.2, 0.2, 0], renderPoints: () => [undefined, 2], renderTriangle: () => [0],
      trianglePolygon: () => [0], voronoi: () => [[-1, -1, 2, 2]],
    },
  },
  Voronoi: {
    valid: () => [new cm.Delaunay(SQ()), [-1, -1, 2, 2]],
    methods: { cellPolygon: () => [0], renderCell: () => [0], contains: () => [0, 0.1, 0.1] },
  },
  orient2d: { valid: () => [0, 0, 1, 0, 0, 1] },
  incircle: { valid: () => [0, 0, 1, 0, 0, 1, 0.2, 0.2] },
  dotSign: { valid: () => [0, 0, 1, 0, 0.5, 0.1] },
  circumcircle: { valid: () => [0, 0, 1, 0, 0, 1] },
  Path: { valid: () => [], methods: { moveTo: () => [0, 0], lineTo: () => [1, 1], arc: () => [0, 0, 1], rect: () => [0, 0, 1, 1] } },
  Polygon: { valid: () => [], methods: { moveTo: () => [0, 0], lineTo: () => [1, 1] } },
  Scene: {
    valid: () => [32, 24],
    methods: {
      resize: () => [16, 16], setView: () => [{ scale: 10, tx: 1, ty: 1, yUp: false, dpr: 1 }], setBackground: () => ['#ffffff'],
      order: () => ['a', 'b'], clear: () => ['a'], setVisible: () => ['a', true], points: () => ['a', SQ(), style()],
      segments: () => ['a', SQ(), [0, 1, 1, 2], style()],
      edges: () => { const t = cm.triangulate(SQ()); return ['a', SQ(), { triangles: t.triangles, halfedges: t.halfedges }, style()]; },
      triangles: () => ['a', SQ(), Uint32Array.of(0, 1, 2), '#ff0000'], circles: () => ['a', [0.5, 0.5, 0.3], style()],
      polygons: () => ['a', SQ(), Uint32Array.of(0, 4), { fill: '#00ff00', stroke: '#000000', width: 1 }],
      polyline: () => ['a', SQ(), true, style()], arrows: () => ['a', SQ(), style()], render: () => [true],
      rgba: () => [{ x: 0, y: 0, width: 4, height: 4 }], id: () => ['a'],
    },
  },
  palette: { valid: () => [] },
  rgba: { valid: () => ['#123456'] },
  fade: { valid: () => ['#123456', 0.5] },
  colormap: { valid: () => ['viridis', [0, 0.5, 1], 1] },
  View3d: {
    valid: () => [32, 24],
    instance: () => {
      const v = new cm.View3d(32, 24);
      v.points(cloud());
      return v;
    },
    methods: {
      resize: () => [16, 16], setVisible: () => [0, false], points: () => [cloud(), { color: '#ff0000', radius: 2 }],
      segments: () => [cloud(), [0, 1, 1, 2], { color: '#000000', width: 1 }],
      vectors: () => [Float64Array.of(0, 0, 0), Float64Array.of(1, 0, 0), 0.5, { color: '#000000', width: 1 }],
      surface: () => [...Object.values(cube()), { color: '#ff0000', back: 'hidden', colors: undefined, wireframe: '#000000', width: 1 }],
      tetrahedra: () => [...TET(), { color: '#ff0000', explode: 0.1, wireframe: null, width: 1 }],
      orbit: () => [0.1, 0.1], zoom: () => [1.1], pan: () => [1, 1], setBackground: () => ['#ffffff'],
      camera: () => [{ target: [0, 0, 0], yaw: 0.3, pitch: 0.2, distance: 4, fov: 0.8, orthoSize: 1 }],
    },
  },
  crust: { valid: () => [circle(), { stages: true, delaunay: true }] },
  nnCrust: { valid: () => [circle(), {}] },
  medialAxis: { valid: () => [curve()] },
  lfs: { valid: () => [[curve()], Float64Array.of(0, 0, 0.5, 0)] },
  epsilonSample: { valid: () => [curve(), 0.4, { minSpacing: 0.05, safety: 0.9 }] },
  samplingEpsilon: { valid: () => [circle(), curve()] },
  parametricCurve: { valid: () => [{ kind: 'ellipse', a: 1, b: 0.5 }, 64] },
  freehandCurve: { valid: () => [circle(), { closed: true, passes: 2, n: 32 }] },
  FeatureSize: {
    valid: () => [[curve()]],
    methods: { at: () => [Float64Array.of(0, 0)], sample: () => [0.4, { minSpacing: 0.05 }], samplingEpsilon: () => [circle()] },
  },
  refine: { valid: () => [square(), { minAngle: 25, maxArea: 0.05, maxSteiner: 200, encroachment: 'lens', order: 'shortestEdge' }] },
  constrained: { valid: () => [square()] },
  conforming: { valid: () => [square(), { maxSteiner: 50 }] },
  triangulatePolygon: { valid: () => [[0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2], [4]] },
  Refiner: { valid: () => [square(), { minAngle: 25, maxArea: 0.05, maxSteiner: 200 }], methods: { run: () => [5] } },
  lloyd: { valid: () => [squareMesh(), { iterations: 3, boundary: 'slide', density: 'uniform' }] },
  odt: { valid: () => [squareMesh(), { iterations: 3, boundary: 'fixed' }] },
  optimize: {
    valid: () => [square(), { refine: { minAngle: 25, maxArea: 0.05, maxSteiner: 200 }, smoothing: 'odt', steps: 2, rounds: 1, smooth: { iterations: 2 } }],
  },
  quality: { valid: () => [squareMesh(), 0.1] },
  cvtCells: { valid: () => [squareMesh(), 'uniform'] },
  solvePoisson: { valid: () => [cm.refine(square(), { maxArea: 0.05 }), { ...fns, exact: (x) => x }, { maxIterations: 50, preconditioner: 'jacobi' }] },
  structuredMesh: { valid: () => [square(), 'quadtree', { size: 0.25, maxTriangles: 2000 }] },
  advancingFront: { valid: () => [square(), { size: 0.25, maxTriangles: 2000 }] },
  quadtreeCells: { valid: () => [square(), { size: 0.25, maxTriangles: 2000 }] },
  delaunay3d: { valid: () => [cloud()] },
  poles: { valid: () => [cloud()] },
  crust3d: { valid: () => [cloud(), { normalAngle: 0.4, stages: true }] },
  cocone: { valid: () => [cloud(), { theta: 0.4, closeHoles: 2 }] },
  surfaceSamples: { valid: () => [{ kind: 'torus', major: 1, minor: 0.3 }, 30, 2] },
  readSurface: { valid: () => ['OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n', 'off'] },
  writeSurface: { valid: () => [cube(), 'obj'] },
  readTriangle: { valid: () => ['4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n', 'node'] },
  writeTriangle: { valid: () => [{ ...squareMesh(), holes: [] }, 'poly'] },
  writeTetMesh: { valid: () => { const [vertices, tetrahedra] = TET(); return [{ vertices, tetrahedra, boundary: Uint32Array.of(0, 2, 1) }, 'mesh']; } },
  mesh3d: { valid: () => [cube(), { radiusEdge: 2, maxSteiner: 30, maxPasses: 2, odtIterations: 1, exudationRounds: 1 }] },
  polyhedron: { valid: () => ['torus', { majorRadius: 1, minorRadius: 0.3, majorSegments: 6, minorSegments: 4 }] },
  sharpEdges: { valid: () => [cube(), 30] },
  dihedralAngles: { valid: () => TET() },
  minDihedrals: { valid: () => TET() },
  radiusEdgeRatios: { valid: () => TET() },
  tetQuality: { valid: () => [...TET(), 15] },
  circumcenters3d: { valid: () => [...TET(), 4] },
  triangleAngles: { valid: () => [SQ(), [0, 1, 2]] },
  minAngles: { valid: () => [SQ(), [0, 1, 2]] },
};

const expected = cm.triangulate(SQ());
const canary = () => assert.deepEqual(cm.triangulate(SQ()), expected, 'the next valid call');

noTrapSuite('crustmesh', crustmesh, table, { canary });

// Another entry of the package (a namespace of the same exports) is one more line, with the
// entries of its exports taken from this table, e.g.:
// noTrapSuite('crustmesh/delaunay', small, Object.fromEntries(Object.keys(small).map((k) => [k, table[k]])), { canary });
