// What the mesh-optimisation lessons share: placing a PSLG in a box of the lessons' world, an angle
// histogram drawn with Scene items (bars as polygons, ticks as segments), a few-colour vertex
// colouring for Voronoi cells, and the domains the smoothing lessons mesh.

import { palette, fade, type Color, type Pslg, type Scene } from 'crustmesh';
import { PslgBuilder, circlePoints, lake, plate } from './pslg.js';

/** A rectangle of the world: left, top, width, height. */
export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** The PSLG scaled (aspect kept) and moved to sit centred in `box`, with a margin of `pad`. */
export function fitPslg(pslg: Pslg, box: Box, pad = 0): Pslg {
  const v = pslg.vertices;
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < v.length; i += 2) {
    [x0, x1] = [Math.min(x0, v[i]), Math.max(x1, v[i])];
    [y0, y1] = [Math.min(y0, v[i + 1]), Math.max(y1, v[i + 1])];
  }
  const s = Math.min((box.w - 2 * pad) / (x1 - x0 || 1), (box.h - 2 * pad) / (y1 - y0 || 1));
  const dx = box.x + (box.w - s * (x1 - x0)) / 2 - s * x0;
  const dy = box.y + (box.h - s * (y1 - y0)) / 2 - s * y0;
  const map = (c: ArrayLike<number>) => Float64Array.from(c, (t, i) => t * s + (i % 2 ? dy : dx));
  return {
    vertices: map(pslg.vertices),
    segments: Uint32Array.from(pslg.segments),
    holes: pslg.holes ? map(pslg.holes) : new Float64Array(0),
  };
}

/** The domains of the smoothing lessons, in the world's coordinates (y down). */
export const SMOOTH_DOMAINS: Record<string, { label: string; pslg: () => Pslg }> = {
  rectangle: { label: 'rectangle', pslg: () => new PslgBuilder().ring([100, 100, 800, 100, 800, 500, 100, 500]).build() },
  annulus: {
    label: 'annulus',
    pslg: () => new PslgBuilder().ring(circlePoints(450, 300, 260, 48)).ring(circlePoints(450, 300, 90, 20)).hole(450, 300).build(),
  },
  plate: { label: 'plate with holes', pslg: () => plate() },
  lake: { label: 'lake with an island', pslg: lake },
};

/** Angles per one-degree bin (180 bins) regrouped into bins of `width` degrees. */
export function regroup(histogram: ArrayLike<number>, width: number): number[] {
  const out = new Array<number>(Math.ceil(180 / width)).fill(0);
  for (let d = 0; d < 180 && d < histogram.length; d++) out[Math.floor(d / width)] += histogram[d];
  return out;
}

/** Draws an angle histogram in `box`: one bar per `width` degrees (height: the bin's share of all
 * angles over `scale`, the share that fills the box), a base line, ticks every 30 degrees (a longer
 * one at 60) and optional marks (vertical lines at given angles, e.g. the bound). */
export function drawHistogram(
  scene: Scene,
  layer: string,
  histogram: ArrayLike<number>,
  box: Box,
  options: { width?: number; scale?: number; fill?: Color; marks?: { angle: number; color: Color }[] } = {},
): void {
  const colors = palette();
  const width = options.width ?? 5;
  const bins = regroup(histogram, width);
  const total = bins.reduce((a, b) => a + b, 0) || 1;
  const scale = options.scale ?? Math.max(...bins.map((b) => b / total), 1e-9);
  const coords: number[] = [];
  const offsets: number[] = [0];
  const px = (angle: number) => box.x + (box.w * angle) / 180;
  const base = box.y + box.h;
  bins.forEach((b, k) => {
    if (b === 0) return;
    const h = Math.min(1, b / total / scale) * box.h;
    const [l, r] = [px(k * width) + 0.5, px(Math.min(180, (k + 1) * width)) - 0.5];
    coords.push(l, base, r, base, r, base - h, l, base - h);
    offsets.push(coords.length / 2);
  });
  if (offsets.length > 1) scene.polygons(layer, coords, Uint32Array.from(offsets), { fill: options.fill ?? fade(colors.point, 0.8), stroke: colors.ink, width: 0.5 });
  const ticks: number[] = [box.x, base, box.x + box.w, base];
  for (let a = 0; a <= 180; a += 30) ticks.push(px(a), base, px(a), base + (a === 60 ? 10 : 5));
  // Consecutive points pair up into segments: (0, 1), (2, 3), ...
  scene.segments(layer, ticks, Array.from({ length: ticks.length / 2 }, (_, i) => i), { color: colors.ink, width: 1 });
  for (const m of options.marks ?? []) {
    if (!Number.isFinite(m.angle)) continue;
    scene.segments(layer, [px(m.angle), base + 2, px(m.angle), box.y - 4], [0, 1], { color: m.color, width: 2 });
  }
}

/** Colours the vertices of a mesh so that neighbours mostly differ (greedy, highest degree first,
 * with `k` colours; a vertex whose neighbours use all of them takes the least used among them). */
export function vertexColoring(vertexCount: number, triangles: ArrayLike<number>, k = 6): Uint8Array {
  const adjacent: Set<number>[] = Array.from({ length: vertexCount }, () => new Set());
  for (let t = 0; t < triangles.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const [a, b] = [triangles[t + e], triangles[t + ((e + 1) % 3)]];
      adjacent[a].add(b);
      adjacent[b].add(a);
    }
  }
  const order = Array.from({ length: vertexCount }, (_, i) => i).sort((p, q) => adjacent[q].size - adjacent[p].size);
  const colour = new Int16Array(vertexCount).fill(-1);
  for (const v of order) {
    const used = new Array<number>(k).fill(0);
    for (const w of adjacent[v]) if (colour[w] >= 0) used[colour[w]]++;
    let c = used.indexOf(0);
    if (c < 0) c = used.indexOf(Math.min(...used));
    colour[v] = c;
  }
  return Uint8Array.from(colour, (c) => Math.max(0, c));
}

/** Light fills for cells, from the course palette. */
export function cellPalette(alpha = 0.28): number[] {
  const c = palette();
  return [c.point, c.edge, c.voronoi, c.circle, c.highlight, c.yellow].map((x) => fade(x, alpha));
}
