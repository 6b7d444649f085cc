// The app every bundler builds (tests/bundlers.test.mjs): it initialises the package, triangulates
// points with many cocircular quadruples, asks for the Voronoi diagram and a quality mesh, checks
// the triangles with the package's own exact predicates, and leaves everything in `window.result`
// for the test to check against crustmesh in Node. With the small entry (`small`), the same points
// through `crustmesh/delaunay` must give the same arrays, bit for bit.
//
// `wasm` holds the .wasm URLs for bundlers that do not follow `new URL(..., import.meta.url)`
// (esbuild: src/esbuild-main.js); the others call `init()` with no argument.

/** 120 random points in the unit square and a 6 x 6 grid (cocircular quadruples). */
export function points() {
  let s = 12345;
  const random = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
  const coords = [];
  for (let i = 0; i < 120; i++) coords.push(random(), random());
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) coords.push(0.1 + 0.16 * i, 0.1 + 0.16 * j);
  return Float64Array.from(coords);
}

/** A square with a square hole, for `refine`. */
export const domain = {
  vertices: [0, 0, 1, 0, 1, 1, 0, 1, 0.4, 0.4, 0.6, 0.4, 0.6, 0.6, 0.4, 0.6],
  segments: [0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4],
  holes: [0.5, 0.5],
};
export const refineOptions = { minAngle: 25, maxArea: 0.005 };
export const bounds = [0, 0, 1, 1];

const same = (a, b) => a.length === b.length && a.every((v, i) => Object.is(v, b[i]));

export async function run(crustmesh, small = null, wasm = {}) {
  const status = document.getElementById('status');
  try {
    const { default: init, triangulate, Delaunay, orient2d, incircle, refine } = crustmesh;
    await init(wasm.full);
    const coords = points();
    const t = triangulate(coords);
    const { triangles, halfedges } = t;
    const x = (i) => coords[2 * i];
    const y = (i) => coords[2 * i + 1];
    // The package's exact predicates, as bundled: every triangle in the JS order, every edge
    // locally Delaunay (the opposite point not strictly inside).
    let wrongTurn = 0;
    let notDelaunay = 0;
    for (let e = 0; e < triangles.length; e++) {
      const f = e - (e % 3);
      const [a, b, c] = [triangles[f], triangles[f + 1], triangles[f + 2]];
      if (e % 3 === 0 && !(orient2d(x(a), y(a), x(b), y(b), x(c), y(c)) > 0)) wrongTurn++;
      const o = halfedges[e];
      if (o > e) {
        const d = triangles[o - (o % 3) + ((o % 3) + 2) % 3];
        if (incircle(x(a), y(a), x(b), y(b), x(c), y(c), x(d), y(d)) < 0) notDelaunay++;
      }
    }
    const voronoi = new Delaunay(coords).voronoi(bounds);
    const mesh = refine(domain, refineOptions);
    const result = {
      coords: [...coords],
      triangles: [...triangles],
      halfedges: [...halfedges],
      hull: [...t.hull],
      wrongTurn,
      notDelaunay,
      cellCoords: [...voronoi.cellCoords],
      offsets: [...voronoi.offsets],
      mesh: { vertices: [...mesh.vertices], triangles: [...mesh.triangles], minAngle: mesh.stats.minAngle, complete: mesh.stats.complete },
      small: null,
    };
    if (small) {
      await small.default(wasm.small);
      const s = small.triangulate(coords);
      const d = new small.Delaunator(coords);
      // Against the full entry's Delaunator: its hull starts where Delaunator's does, not where
      // triangulate()'s does.
      const fd = new crustmesh.Delaunator(coords);
      const v = new small.Delaunay(coords).voronoi(bounds);
      const probes = [[0, 0, 1, 1, 2, 2.0000000000000004], [0.1, 0.1, 0.26, 0.1, 0.26, 0.26, 0.1, 0.26]];
      result.small = {
        triangulate: same(s.triangles, triangles) && same(s.halfedges, halfedges) && same(s.hull, t.hull),
        delaunator: same(d.triangles, fd.triangles) && same(d.halfedges, fd.halfedges) && same(d.hull, fd.hull),
        voronoi: same(v.cellCoords, voronoi.cellCoords) && same(v.offsets, voronoi.offsets),
        orient2d: small.orient2d(...probes[0]) === orient2d(...probes[0]),
        incircle: small.incircle(...probes[1]) === incircle(...probes[1]),
      };
    }
    window.result = result;
    status.textContent = 'done';
  } catch (e) {
    window.result = { error: String(e?.stack ?? e) };
    status.textContent = 'failed';
  }
}
