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
  host.listen(host.canvas, 'pointerup', () => {
    if (!drawing || stroke.length === 0) return;
    const points = stroke;
    stroke = [];
    if (points.length < 20) {
      onStatus('draw a longer stroke');
      return;
    }
    try {
      state.set(freehandCurve(points, { closed: true, passes: 30, n: DENSE }), 'drawn');
      drawing = false;
      select.value = 'drawn';
      onStatus('');
    } catch (err) {
      onStatus(`that stroke crosses itself or is too tight (${err instanceof Error ? err.message : err}); draw it again`);
    }
  });
  return { drawing: () => drawing, stroke: () => stroke };
}

/** Draws the curve (and the stroke being drawn) into the scene's `curve` layer. */
export function drawCurve(host: LessonHost, state: CurveState, picker: Picker, color: number): void {
  host.scene.clear('curve');
  host.scene.polyline('curve', state.curve.points, true, { color, width: 2 });
  const stroke = picker.stroke();
  if (stroke.length >= 4) host.scene.polyline('curve', stroke, false, { color, width: 1.5, state: 'highlight' });
}

/** Each sample joined to its neighbours along its curve: the polygon a reconstruction should find,
 * as a set of "a,b" keys (a < b). */
export function truthEdges(sampleCurve: Uint32Array): Set<string> {
  const truth = new Set<string>();
  const n = sampleCurve.length;
  let start = 0;
  while (start < n) {
    let end = start;
    while (end < n && sampleCurve[end] === sampleCurve[start]) end++;
    for (let i = start; i < end; i++) {
      const j = i + 1 < end ? i + 1 : start;
      if (i !== j) truth.add(`${Math.min(i, j)},${Math.max(i, j)}`);
    }
    start = end;
  }
  return truth;
}

/** Compares an edge list (pairs) with the truth: the edges found that are wrong, and those missed. */
export function compareEdges(edges: ArrayLike<number>, truth: Set<string>): { extra: number[]; missing: number[]; right: number[] } {
  const found = new Set<string>();
  const extra: number[] = [];
  const right: number[] = [];
  for (let e = 0; e < edges.length; e += 2) {
    const [a, b] = [Math.min(edges[e], edges[e + 1]), Math.max(edges[e], edges[e + 1])];
    found.add(`${a},${b}`);
    (truth.has(`${a},${b}`) ? right : extra).push(a, b);
  }
  const missing: number[] = [];
  for (const key of truth) if (!found.has(key)) missing.push(...key.split(',').map(Number));
  return { extra, missing, right };
}
