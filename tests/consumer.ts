// Type-checked against the packed package's declarations (tests/types.test.mjs): the public API as a
// TypeScript user writes it.
import init, {
  Delaunator, Delaunay, triangulate, orient2d, polyhedron, mesh3d, minDihedrals, colormap, FEATURE_KINDS,
  type Triangulation, type Bounds, type Polyhedron, type FeatureKind,
} from 'crustmesh';
import initDelaunay, {
  init as initDelaunayNamed, Delaunator as SmallDelaunator, Delaunay as SmallDelaunay, Voronoi, triangulate as smallTriangulate,
  orient2d as smallOrient2d, incircle, type Triangulation as SmallTriangulation, type InitInput,
} from 'crustmesh/delaunay';

export async function main(): Promise<number> {
  await init();
  const points: [number, number][] = [[0, 0], [1, 0], [0, 1]];
  const d: Delaunator<Float64Array> = Delaunator.from(points);
  const triangles: Uint32Array = d.triangles;
  const halfedges: Int32Array = d.halfedges;
  const t: Triangulation = triangulate(d.coords);
  const delaunay = Delaunay.from([{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 0, y: 1 }], (p) => p.x, (p) => p.y);
  const bounds: Bounds = [0, 0, 1, 1];
  const cell: [number, number][] | null = delaunay.voronoi(bounds).cellPolygon(0);
  const nearest: number = delaunay.find(0.2, 0.2);
  const scaled = Delaunay.from([{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 0, y: 1 }], function (this: { k: number }, p) { return p.x * this.k; }, function (this: { k: number }, p) { return p.y * this.k; }, { k: 2 });
  const circles: string | null | undefined = scaled.renderPoints(3);
  const rays: Float64Array = scaled.voronoi(bounds).vectors;
  const kept: number[] = new Delaunay([0, 0, 1, 0, 0, 1]).points;
  const cube: Polyhedron = polyhedron('cube', { size: 2 });
  const m = mesh3d(cube);
  const kind: FeatureKind = FEATURE_KINDS[m.featureKinds[0]];
  const one: number = colormap('viridis', 0.5);
  const many: Uint32Array = colormap('viridis', minDihedrals(m.vertices, m.tetrahedra), 0.8);
  return triangles.length + halfedges.length + t.hull.length + (cell?.length ?? 0) + nearest + orient2d(0, 0, 1, 0, 0, 1)
    + cube.volume + kind.length + one + many.length + (circles?.length ?? 0) + rays.length + kept.length;
}

/** The small entry 'crustmesh/delaunay': the same names and types as the full entry's. */
export async function small(input?: InitInput): Promise<number> {
  await initDelaunay(input);
  await initDelaunayNamed();
  const d: SmallDelaunator<Float64Array> = SmallDelaunator.from([[0, 0], [1, 0], [0, 1]]);
  const t: SmallTriangulation = smallTriangulate(d.coords);
  const same: Triangulation = t;
  const delaunay = SmallDelaunay.from([{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 0, y: 1 }], (p) => p.x, (p) => p.y);
  const v: Voronoi = delaunay.voronoi([0, 0, 1, 1]);
  const big: Delaunay = delaunay;
  return d.trianglesLen + same.hull.length + v.circumcenters.length + big.points.length + smallOrient2d(0, 0, 1, 0, 0, 1)
    + incircle(0, 0, 1, 0, 0, 1, 0.5, 0.5);
}
