// Type-checked against the packed package's declarations (tests/types.test.mjs): the public API as a
// TypeScript user writes it.
import init, { Delaunator, Delaunay, triangulate, orient2d, type Triangulation, type Bounds } from 'crustmesh';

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
  return triangles.length + halfedges.length + t.hull.length + (cell?.length ?? 0) + nearest + orient2d(0, 0, 1, 0, 0, 1);
}
