// What the Meshing lessons share: example PSLGs drawn in the lessons' world (900 x 600, y down),
// triangle angles and a colour map for "how good is this triangle" (the package's), drawing a mesh into the scene, and
// the local feature size of a PSLG by brute force over its features, and what meshing lessons offer
// the toolbar (their mesh for download, PSLGs from files and links).

import { colormap, fade, minAngles, palette, triangleAngles, type Mesh2D, type Pslg, type Scene } from 'crustmesh';
import type { LessonHost } from './lesson.js';

/** Every refine call of the lessons stops after this many Steiner points, so nothing can hang. */
export const STEINER_BUDGET = 20000;

/** A PSLG being put together from loops and chains of points (flat x, y lists). */
export class PslgBuilder {
  readonly vertices: number[] = [];
  readonly segments: number[] = [];
  readonly holes: number[] = [];

  /** Adds a closed loop: each point joined to the next, the last to the first. */
  ring(coords: number[]): this {
    const first = this.vertices.length / 2;
    const n = coords.length / 2;
    this.vertices.push(...coords);
    for (let i = 0; i < n; i++) this.segments.push(first + i, first + ((i + 1) % n));
    return this;
  }

  /** Adds an open chain: each point joined to the next. */
  chain(coords: number[]): this {
    const first = this.vertices.length / 2;
    this.vertices.push(...coords);
    for (let i = 0; i + 1 < coords.length / 2; i++) this.segments.push(first + i, first + i + 1);
    return this;
  }

  /** A hole seed: the region around (x, y) bounded by segments is left out. */
  hole(x: number, y: number): this {
    this.holes.push(x, y);
    return this;
  }

  build(): Pslg {
    return { vertices: Float64Array.from(this.vertices), segments: Uint32Array.from(this.segments), holes: Float64Array.from(this.holes) };
  }
}

/** n points on a circle (a polygon standing for it). */
export function circlePoints(cx: number, cy: number, r: number, n: number, from = 0, to = 2 * Math.PI, closed = true): number[] {
  const out: number[] = [];
  const count = closed ? n : n + 1;
  for (let i = 0; i < count; i++) {
    const t = from + ((to - from) * i) / n;
    out.push(cx + r * Math.cos(t), cy + r * Math.sin(t));
  }
  return out;
}

/** A plate with a narrow slot (a small feature between two far-reaching walls) and a square hole. */
export function slottedPlate(): Pslg {
  return new PslgBuilder()
    .ring([100, 100, 440, 100, 440, 380, 460, 380, 460, 100, 800, 100, 800, 500, 100, 500])
    .ring([620, 270, 680, 270, 680, 330, 620, 330])
    .hole(650, 300)
    .build();
}

/** Input angles all at least 90 degrees, small features in open space: a tiny octagonal hole, a
 * short crack, two close points and a thin rectangular hole. */
export function smallFeatures(): Pslg {
  const b = new PslgBuilder()
    .ring([100, 60, 800, 60, 800, 540, 100, 540])
    .ring(circlePoints(300, 200, 10, 8))
    .hole(300, 200)
    .chain([560, 400, 580, 408])
    .ring([600, 150, 700, 150, 700, 158, 600, 158])
    .hole(650, 154);
  b.vertices.push(240, 430, 246, 436);
  return b.build();
}

/** A plate with two round holes and a slot, shifted by (dx, dy) and scaled by s about the origin. */
export function plate(s = 1, dx = 0, dy = 0): Pslg {
  const f = (c: number[]) => c.map((v, i) => v * s + (i % 2 ? dy : dx));
  return new PslgBuilder()
    .ring(f([100, 100, 800, 100, 800, 500, 470, 500, 470, 430, 400, 430, 400, 500, 100, 500]))
    .ring(f(circlePoints(270, 290, 90, 20)))
    .hole(...(f([270, 290]) as [number, number]))
    .ring(f(circlePoints(640, 230, 55, 14)))
    .hole(...(f([640, 230]) as [number, number]))
    .ring(f([560, 350, 730, 350, 730, 400, 560, 400]))
    .hole(...(f([645, 375]) as [number, number]))
    .build();
}

/** A key: a round bow with a hole, a shaft with teeth. */
export function key(): Pslg {
  const [cx, cy, r, half] = [220, 300, 120, 25];
  const t0 = Math.asin(half / r);
  // The bow's arc from the shaft's lower edge round the back to its upper edge (y down).
  const bow = circlePoints(cx, cy, r, 28, t0, 2 * Math.PI - t0, false);
  const shaft = [
    800, cy - half, 830, cy, 800, cy + half,
    // Teeth hanging below the shaft, from the tip back to the bow.
    760, cy + half, 760, cy + 70, 720, cy + 70, 700, cy + half,
    650, cy + half, 650, cy + 55, 610, cy + 55, 590, cy + half,
    540, cy + half, 540, cy + 80, 500, cy + 80, 480, cy + half,
  ];
  // The arc ends on the shaft's upper edge, which runs to the tip; the ring closes along the lower
  // edge with its teeth back to where the arc starts.
  return new PslgBuilder().ring([...bow, ...shaft]).ring(circlePoints(cx - 30, cy, 45, 16)).hole(cx - 30, cy).build();
}

/** Triangle's classic "lake": an irregular shoreline with an island and a pier. */
export function lake(): Pslg {
  return new PslgBuilder()
    .ring([120, 180, 260, 90, 420, 130, 560, 80, 760, 150, 800, 300, 720, 420, 760, 510, 520, 520, 380, 470, 220, 520, 110, 390])
    .ring([380, 260, 470, 230, 520, 300, 440, 350])
    .hole(450, 290)
    .chain([640, 330, 720, 300])
    .build();
}

/** A bracket with a slot, a small round hole and a crack inside: the step-by-step example. */
export function bracket(): Pslg {
  return new PslgBuilder()
    .ring([100, 120, 820, 80, 800, 520, 520, 520, 500, 300, 470, 300, 450, 520, 120, 480])
    .ring(circlePoints(280, 280, 30, 8))
    .hole(280, 280)
    .chain([620, 260, 700, 330])
    .build();
}

/** Angles of triangle abc at a, b and c, degrees (the package's `triangleAngles`). */
export function angles(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): [number, number, number] {
  const a = triangleAngles([ax, ay, bx, by, cx, cy], [0, 1, 2]);
  return [a[0], a[1], a[2]];
}

/** The smallest angle of each triangle of a mesh, degrees. */
export { minAngles };

/** The viridis colour map (crustmesh-render's) at t in [0, 1], as 0xRRGGBBAA. */
export function viridis(t: number, alpha = 1): number {
  return colormap('viridis', t, alpha);
}

/** Colours by smallest angle: dark for slivers, bright for angles near 60 degrees. */
export function angleColors(mins: Float64Array, alpha = 0.85): number[] {
  return Array.from(colormap('viridis', mins.map((a) => a / 60), alpha));
}

/** Every edge of a triangle list once, as pairs of vertex ids. */
export function meshEdges(triangles: ArrayLike<number>): number[] {
  const seen = new Set<number>();
  const out: number[] = [];
  for (let t = 0; t < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const [a, b] = [triangles[t + k], triangles[t + ((k + 1) % 3)]];
      const key = Math.min(a, b) * 0x100000 + Math.max(a, b);
      if (!seen.has(key)) {
        seen.add(key);
        out.push(a, b);
      }
    }
  }
  return out;
}

/** Draws a mesh: triangles filled (one colour each, or none), their edges, its segments thick. */
export function drawMesh(scene: Scene, layers: { fill: string; edges: string; segments: string }, mesh: Mesh2D, fills: number | number[] | null): void {
  const colors = palette();
  scene.clear(layers.fill).clear(layers.edges).clear(layers.segments);
  if (mesh.triangles.length === 0) return;
  if (fills !== null) scene.triangles(layers.fill, mesh.vertices, mesh.triangles, fills);
  scene.segments(layers.edges, mesh.vertices, meshEdges(mesh.triangles), { color: fade(colors.ink, 0.55), width: 0.75 });
  scene.segments(layers.segments, mesh.vertices, mesh.segments, { color: colors.ink, width: 2 });
}

/** Draws the input PSLG itself: its segments and vertices. */
export function drawPslg(scene: Scene, layer: string, pslg: Pslg, color?: number): void {
  const colors = palette();
  scene.clear(layer);
  scene.segments(layer, pslg.vertices, pslg.segments, { color: color ?? colors.ink, width: 2 });
  scene.points(layer, pslg.vertices, { color: color ?? colors.ink, radius: 2.5 });
}

/** The distance from p to segment ab. */
export function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const [dx, dy] = [bx - ax, by - ay];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/** A feature of a PSLG: a vertex (b = -1) or a segment a-b. */
export interface Feature {
  a: number;
  b: number;
}

/**
 * The local feature size of a PSLG: lfs(x) is the radius of the smallest disk centred at x that
 * meets two non-incident features (two vertices; a vertex and a segment not ending at it; two
 * segments without a common end). Brute force over the features, for inputs of a few hundred.
 */
export class PslgFeatures {
  readonly features: Feature[] = [];
  private readonly v: ArrayLike<number>;

  constructor(pslg: Pslg) {
    this.v = pslg.vertices;
    for (let i = 0; i < pslg.vertices.length / 2; i++) this.features.push({ a: i, b: -1 });
    for (let s = 0; s < pslg.segments.length; s += 2) this.features.push({ a: pslg.segments[s], b: pslg.segments[s + 1] });
  }

  private distance(f: Feature, x: number, y: number): number {
    const v = this.v;
    if (f.b < 0) return Math.hypot(x - v[2 * f.a], y - v[2 * f.a + 1]);
    return segmentDistance(x, y, v[2 * f.a], v[2 * f.a + 1], v[2 * f.b], v[2 * f.b + 1]);
  }

  /** Whether two features touch by construction: the same, a segment and its end, two segments with a common end. */
  static incident(f: Feature, g: Feature): boolean {
    const ends = (h: Feature) => (h.b < 0 ? [h.a] : [h.a, h.b]);
    if (f.a === g.a && f.b === g.b) return true;
    if (f.b < 0 && g.b < 0) return false;
    return ends(f).some((e) => ends(g).includes(e));
  }

  /** lfs at (x, y), and the two features the disk meets. Grows the disk feature by feature (nearest
   * first) until a feature not incident to an earlier one is reached. */
  at(x: number, y: number): { lfs: number; features: [Feature, Feature] } {
    const order = this.features.map((f) => ({ f, d: this.distance(f, x, y) })).sort((p, q) => p.d - q.d);
    for (let j = 1; j < order.length; j++) {
      for (let i = 0; i < j; i++) {
        if (!PslgFeatures.incident(order[i].f, order[j].f)) return { lfs: order[j].d, features: [order[i].f, order[j].f] };
      }
    }
    return { lfs: Infinity, features: [order[0]?.f, order[0]?.f] as [Feature, Feature] };
  }
}

/** Whether (x, y) is inside the domain a PSLG of closed loops bounds (even-odd rule over all its
 * segments: holes are loops inside loops). */
export function insideLoops(pslg: Pslg, x: number, y: number): boolean {
  const v = pslg.vertices;
  let inside = false;
  for (let s = 0; s < pslg.segments.length; s += 2) {
    const [a, b] = [pslg.segments[s], pslg.segments[s + 1]];
    const [ax, ay, bx, by] = [v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1]];
    if (ay > y !== by > y && x < ax + ((y - ay) * (bx - ax)) / (by - ay)) inside = !inside;
  }
  return inside;
}

/** The corners of triangle t of a mesh, as a flat list (for a closed polyline). */
export function triangleCorners(vertices: ArrayLike<number>, tri: ArrayLike<number>): number[] {
  return Array.from(tri, (v) => [vertices[2 * v], vertices[2 * v + 1]]).flat();
}

/** Degrees with a fixed number of decimals, for the statistics line. */
export function deg(value: number, digits = 2): string {
  return Number.isFinite(value) ? value.toFixed(digits) : '-';
}

/** Offers the toolbar a lesson's mesh for download (Triangle's .node/.ele/.poly, .off). */
export function offerMesh(host: LessonHost, mesh: () => Pslg & { triangles: ArrayLike<number> } | null): void {
  host.offer({
    mesh: () => {
      const m = mesh();
      return m ? { dimension: 2, vertices: m.vertices, triangles: m.triangles, segments: m.segments, holes: m.holes ?? [] } : null;
    },
  });
}

/** A PSLG of plain number arrays (JSON for a link), or null when `value` is not one. */
export function plainPslg(value: unknown): { vertices: number[]; segments: number[]; holes: number[]; regions: number[] } | null {
  const p = (value ?? {}) as Record<string, unknown>;
  const numbers = (a: unknown) => a === undefined || (Array.isArray(a) && a.every((x) => typeof x === 'number' && Number.isFinite(x)));
  if (!Array.isArray(p.vertices) || !Array.isArray(p.segments) || ![p.vertices, p.segments, p.holes, p.regions].every(numbers)) return null;
  return { vertices: p.vertices, segments: p.segments, holes: (p.holes as number[]) ?? [], regions: (p.regions as number[]) ?? [] };
}

/**
 * Offers the toolbar PSLGs from files (.poly) and keeps a loaded one in the share link. `use`
 * meshes a PSLG instead of the lesson's own and returns the library's message when it cannot (the
 * lesson then keeps what it had); `loaded` is the PSLG from a file in use, or null.
 */
export function offerPslgFiles(host: LessonHost, use: (pslg: Pslg) => string | null, loaded: () => Pslg | null): void {
  const take = (pslg: Pslg, name: string) => {
    const problem = use(pslg);
    host.message(problem === null
      ? `${name}: ${pslg.vertices.length / 2} vertices, ${pslg.segments.length / 2} segments, ${(pslg.holes ?? []).length / 2} hole seeds (pick a domain to go back)`
      : `${name}: this PSLG cannot be meshed: ${problem}`);
  };
  host.offer({
    accepts: ['pslg'],
    load(data, name) {
      if (data.kind === 'pslg') take(data.pslg, name);
    },
    getState() {
      const p = loaded();
      return p ? { pslg: plainPslg({ vertices: Array.from(p.vertices), segments: Array.from(p.segments), holes: Array.from(p.holes ?? []), regions: Array.from(p.regions ?? []) }) } : undefined;
    },
    setState(state) {
      const p = plainPslg((state as { pslg?: unknown } | null)?.pslg);
      if (p) take(p, 'the link\u2019s PSLG');
      else host.message('the link\u2019s PSLG is not lists of numbers');
    },
  });
}
