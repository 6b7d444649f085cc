// The curves the Reconstruction lessons work on: the course's parametric families fitted to the
// lessons' world, and freehand strokes the student draws (smoothed and resampled densely).

import { parametricCurve, freehandCurve, FeatureSize, type Curve, type ShapeSpec } from 'crustmesh';
import { WORLD_HEIGHT, WORLD_WIDTH, type LessonHost } from './lesson.js';

/** Vertices of the dense polyline that stands for the smooth curve. */
export const DENSE = 2000;

interface Preset {
  label: string;
  shape: ShapeSpec;
  /** World units per curve unit. */
  scale: number;
}

export const PRESETS: Record<string, Preset> = {
  ellipse: { label: 'ellipse', shape: { kind: 'ellipse', a: 2, b: 1 }, scale: 190 },
  rose: { label: 'rose (5 petals)', shape: { kind: 'rose', a: 0.4, k: 5 }, scale: 200 },
  neck: { label: 'narrow neck', shape: { kind: 'neck', neck: 0.22 }, scale: 250 },
  spiral: { label: 'spiral band', shape: { kind: 'spiralBand', turns: 2, width: 0.4 }, scale: 82 },
  superellipse: { label: 'rounded square', shape: { kind: 'superellipse', a: 1, b: 1, p: 4 }, scale: 230 },
};

/** A preset drawn in the world (centred, y up on screen). */
export function presetCurve(name: string): Curve {
  const preset = PRESETS[name] ?? PRESETS.ellipse;
  const c = parametricCurve(preset.shape, DENSE);
  const points = new Float64Array(c.points.length);
  for (let i = 0; i < c.points.length; i += 2) {
    points[i] = WORLD_WIDTH / 2 + preset.scale * c.points[i];
    points[i + 1] = WORLD_HEIGHT / 2 - preset.scale * c.points[i + 1];
  }
  return { points, closed: true };
}

/** The curve a lesson works on, with its lfs, replaced when the student picks or draws another. */
export class CurveState {
  curve: Curve;
  features: FeatureSize;
  name: string;
  private listeners: (() => void)[] = [];

  constructor(name = 'ellipse') {
    this.name = name;
    this.curve = presetCurve(name);
    this.features = new FeatureSize(this.curve);
  }

  set(curve: Curve, name: string): void {
    const features = new FeatureSize(curve); // may throw for a self-crossing stroke: keep the old one then
    this.features.free();
    this.curve = curve;
    this.features = features;
    this.name = name;
    this.listeners.forEach((f) => f());
  }

  onChange(f: () => void): void {
    this.listeners.push(f);
  }

  free(): void {
    this.features.free();
  }

  /** The index of the curve vertex nearest to (x, y). */
  nearestVertex(x: number, y: number): number {
    const p = this.curve.points;
    let best = 0;
    let bestD = Infinity;
    for (let i = 0; i < p.length; i += 2) {
      const d = (p[i] - x) ** 2 + (p[i + 1] - y) ** 2;
      if (d < bestD) [best, bestD] = [i / 2, d];
    }
    return best;
  }
}

/** What a lesson needs to know of the picker: whether the pointer draws, and the stroke so far. */
export interface Picker {
  drawing(): boolean;
  stroke(): readonly number[];
}

/**
 * The shape picker of a curve lesson: a drop-down of presets and a "draw" mode where dragging on the
 * canvas traces a closed curve (smoothed and resampled densely when the pointer is released).
 */
export function curvePicker(host: LessonHost, state: CurveState, allowDrawing = true): Picker {
  const onStatus = (m: string) => host.message(m);
  let drawing = false;
  let stroke: number[] = [];
  /** The stroke the drawn curve was made from, for the share link (the curve is recomputed from it). */
  let drawn: number[] | null = null;
  const fromStroke = (points: number[]) => freehandCurve(points, { closed: true, passes: 30, n: DENSE });
  const options: [string, string][] = Object.entries(PRESETS).map(([k, p]) => [k, p.label]);
  if (allowDrawing) options.push(['drawn', 'your own (draw it)']);
  const select = host.select('shape', 'curve', options, state.name, (v) => {
    if (v === 'drawn') {
      drawing = true;
      onStatus('drag on the canvas to draw a closed curve');
      return;
    }
    drawing = false;
    state.set(presetCurve(v), v);
  });
  host.listen(host.canvas, 'pointerdown', (e) => {
    if (!drawing || e.button !== 0) return;
    stroke = [...host.worldOf(e)];
    host.canvas.setPointerCapture(e.pointerId);
  });
  host.listen(host.canvas, 'pointermove', (e) => {
    if (!drawing || stroke.length === 0) return;
    stroke.push(...host.worldOf(e));
    host.redraw();
  });
  // A cancelled stroke (the keyboard's Escape, a touch taken over by the browser) is dropped.
  host.listen(host.canvas, 'pointercancel', () => {
    if (!drawing || stroke.length === 0) return;
    stroke = [];
    host.redraw();
  });
  host.listen(host.canvas, 'pointerup', () => {
    if (!drawing || stroke.length === 0) return;
    const points = stroke;
    stroke = [];
    if (points.length < 20) {
      onStatus('draw a longer stroke');
      return;
    }
    try {
      state.set(fromStroke(points), 'drawn');
      drawn = points;
      drawing = false;
      select.value = 'drawn';
      onStatus('');
    } catch (err) {
      onStatus(`that stroke crosses itself or is too tight (${err instanceof Error ? err.message : err}); draw it again`);
    }
  });
  host.sharePart(
    'curve',
    () => (state.name === 'drawn' && drawn ? drawn : undefined),
    (value) => {
      if (!Array.isArray(value) || value.length < 20 || value.length % 2 !== 0 || !value.every((v) => typeof v === 'number' && Number.isFinite(v))) {
        throw new Error('the drawn curve is not a list of x, y numbers');
      }
      state.set(fromStroke(value), 'drawn');
      drawn = value;
      drawing = false;
      select.value = 'drawn';
      onStatus('');
    },
  );
  return { drawing: () => drawing, stroke: () => stroke };
}

/** Draws the curve (and the stroke being drawn) into the scene's `curve` layer. */
export function drawCurve(host: LessonHost, state: CurveState, picker: Picker, color: number): void {
  host.scene.clear('curve');
  host.scene.polyline('curve', state.curve.points, true, { color, width: 2 });
  const stroke = picker.stroke();
  if (stroke.length >= 4) host.scene.polyline('curve', stroke, false, { color, width: 1.5, state: 'highlight' });
}

/** The polygon a reconstruction should find: each sample joined to its neighbours along its curve.
 * `pairs` lists its edges (a, b per edge); `next` holds, per sample, its two neighbours and the
 * edge to each (-1 for none), so that looking an edge up is two comparisons (a drag compares
 * thousands of edges per move). */
export interface TruthEdges {
  pairs: Uint32Array;
  /** Per sample i: neighbour, edge, neighbour, edge at 4i .. 4i + 3. */
  next: Int32Array;
}

/** The truth of samples given by the curve each lies on (`sampleCurve`, in order along each). */
export function truthEdges(sampleCurve: Uint32Array): TruthEdges {
  const n = sampleCurve.length;
  const pairs: number[] = [];
  const next = new Int32Array(4 * n).fill(-1);
  const link = (i: number, j: number, e: number) => {
    const slot = next[4 * i] < 0 ? 0 : 2;
    next[4 * i + slot] = j;
    next[4 * i + slot + 1] = e;
  };
  let start = 0;
  while (start < n) {
    let end = start;
    while (end < n && sampleCurve[end] === sampleCurve[start]) end++;
    // A component of two samples has one edge, not two.
    const count = end - start === 2 ? 1 : end - start;
    for (let i = start; i < start + count && end - start > 1; i++) {
      const j = i + 1 < end ? i + 1 : start;
      const e = pairs.length / 2;
      pairs.push(Math.min(i, j), Math.max(i, j));
      link(i, j, e);
      link(j, i, e);
    }
    start = end;
  }
  return { pairs: Uint32Array.from(pairs), next };
}

/** Compares an edge list (pairs) with the truth: the edges found that are wrong, and those missed. */
export function compareEdges(edges: ArrayLike<number>, truth: TruthEdges): { extra: number[]; missing: number[]; right: number[] } {
  const found = new Uint8Array(truth.pairs.length / 2);
  const { next } = truth;
  const extra: number[] = [];
  const right: number[] = [];
  for (let e = 0; e < edges.length; e += 2) {
    const [a, b] = [Math.min(edges[e], edges[e + 1]), Math.max(edges[e], edges[e + 1])];
    const k = 4 * a < next.length ? (next[4 * a] === b ? next[4 * a + 1] : next[4 * a + 2] === b ? next[4 * a + 3] : -1) : -1;
    if (k >= 0) {
      found[k] = 1;
      right.push(a, b);
    } else {
      extra.push(a, b);
    }
  }
  const missing: number[] = [];
  for (let k = 0; k < found.length; k++) if (!found[k]) missing.push(truth.pairs[2 * k], truth.pairs[2 * k + 1]);
  return { extra, missing, right };
}

/**
 * Edges (pairs of point ids into `coords`) cut into dashes `dash` long with `gap` between them (world
 * units), as new coordinates and id pairs for `scene.segments`: a cue besides colour (missing edges
 * dashed, for readers who cannot tell the colours apart). An edge shorter than two dashes (a chain of
 * tiny edges, like the medial axis) is cut by a checkerboard of cells `(dash + gap) / 2` wide instead,
 * so that the dashes run on along the chain.
 */
export function dashed(coords: ArrayLike<number>, edges: ArrayLike<number>, dash: number, gap: number): { coords: Float64Array; ids: Uint32Array } {
  const out: number[] = [];
  const period = dash + gap;
  const cell = period / 2;
  for (let e = 0; e < edges.length; e += 2) {
    const [ax, ay, bx, by] = [coords[2 * edges[e]], coords[2 * edges[e] + 1], coords[2 * edges[e + 1]], coords[2 * edges[e + 1] + 1]];
    // The part of the edge near the world (a Voronoi edge may run far out): parameters [lo, hi].
    const [lo, hi] = clip(ax, ay, bx, by);
    const full = Math.hypot(bx - ax, by - ay);
    const length = (hi - lo) * full;
    if (!(length > 0)) continue;
    const piece = (s: number, t: number) => {
      const [u, v] = [lo + s * (hi - lo), lo + t * (hi - lo)];
      out.push(ax + u * (bx - ax), ay + u * (by - ay), ax + v * (bx - ax), ay + v * (by - ay));
    };
    if (length >= 2 * period) {
      // Whole dashes centred on the edge.
      const count = Math.floor((length + gap) / period);
      const start = (length - (count * period - gap)) / 2;
      for (let k = 0; k < count; k++) piece((start + k * period) / length, (start + k * period + dash) / length);
      continue;
    }
    const n = Math.max(1, Math.ceil((4 * length) / cell));
    for (let k = 0; k < n; k++) {
      const m = lo + ((k + 0.5) / n) * (hi - lo);
      const on = (Math.floor((ax + m * (bx - ax)) / cell) + Math.floor((ay + m * (by - ay)) / cell)) % 2 === 0;
      if (on) piece(k / n, (k + 1) / n);
    }
  }
  return { coords: Float64Array.from(out), ids: Uint32Array.from({ length: out.length / 2 }, (_, i) => i) };
}

/** The parameters [lo, hi] of the part of segment a-b inside the world grown by itself on every side
 * (Liang-Barsky); lo >= hi when none is. */
function clip(ax: number, ay: number, bx: number, by: number): [number, number] {
  let [lo, hi] = [0, 1];
  const [dx, dy] = [bx - ax, by - ay];
  const sides: [number, number][] = [
    [-dx, ax + WORLD_WIDTH],
    [dx, 2 * WORLD_WIDTH - ax],
    [-dy, ay + WORLD_HEIGHT],
    [dy, 2 * WORLD_HEIGHT - ay],
  ];
  for (const [p, q] of sides) {
    if (p === 0) {
      if (q < 0) return [1, 0];
    } else if (p < 0) lo = Math.max(lo, q / p);
    else hi = Math.min(hi, q / p);
  }
  return [lo, hi];
}
