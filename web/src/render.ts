// Pictures drawn in Rust by crustmesh-render (tiny-skia): a Scene of named layers, filled from whole
// typed arrays, drawn into a canvas with putImageData of the changed rectangle only.

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { assertReady, wasmMemory } from './init.js';
import { asFloat64, asInt32, asString, convertible, show, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';
import type { Triangulation } from './triangulate.js';

/** A colour: 0xRRGGBBAA, or a CSS hex string '#rgb', '#rrggbb', '#rrggbbaa'. */
export type Color = number | string;

/** How an element is emphasised. */
export type HighlightState = 'normal' | 'highlight' | 'muted' | 'selected';

/** Colour and sizes, in CSS pixels. */
export interface Style {
  color?: Color;
  /** Line width (default 1). */
  width?: number;
  /** Point radius (default 3). */
  radius?: number;
  state?: HighlightState;
}

/** A rectangle in device pixels. */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The view: world to CSS pixels is `(x * scale + tx, ±y * scale + ty)`, then times `dpr`. */
export interface ViewTransform {
  scale: number;
  tx: number;
  ty: number;
  /** World y points up (flipped on screen). Default false: the world is in screen orientation. */
  yUp?: boolean;
  /** Device pixels per CSS pixel. */
  dpr: number;
}

const STATES: Record<HighlightState, number> = { normal: 0, highlight: 1, muted: 2, selected: 3 };
const PALETTE_NAMES = ['background', 'ink', 'point', 'edge', 'voronoi', 'circle', 'highlight', 'muted', 'accent', 'yellow'] as const;

/** The course palette (Okabe-Ito, colour-blind safe), as 0xRRGGBBAA. */
export type Palette = Record<(typeof PALETTE_NAMES)[number], number>;

let paletteCache: Palette | null = null;

/** The course's named colours, shared with the Rust renderer. */
export function palette(): Palette {
  assertReady();
  if (!paletteCache) {
    const values = raw.palette();
    paletteCache = Object.fromEntries(PALETTE_NAMES.map((name, i) => [name, values[i]])) as Palette;
  }
  return paletteCache;
}

/** The colour maps of crustmesh-render (sequential, for values in [0, 1]). */
export type ColormapName = 'viridis';

/**
 * The colour map `name` at `t` (clamped to [0, 1]; NaN as 0), as 0xRRGGBBAA with the alpha
 * `round(255 alpha)` (`alpha` in [0, 1], default 1): the colours the Rust renderer uses. `t` may be
 * an array of values: one colour each, as a Uint32Array. 'viridis' is colour-blind safe, dark
 * purple at 0 to yellow at 1.
 */
export function colormap(name: ColormapName, t: number, alpha?: number): number;
export function colormap(name: ColormapName, t: ArrayLike<number>, alpha?: number): Uint32Array;
export function colormap(name: ColormapName, t: number | ArrayLike<number>, alpha = 1): number | Uint32Array {
  assertReady();
  if (typeof alpha !== 'number') throw new Error(`alpha: ${show(alpha)}: expected a number in [0, 1]`);
  asString(name, 'name');
  if (typeof t === 'number') return raw.colormap(name, Float64Array.of(t), alpha)[0];
  return raw.colormap(name, asFloat64(t, 't'), alpha);
}

/** 0xRRGGBBAA from a colour. */
export function rgba(color: Color): number {
  if (typeof color === 'number') {
    if (!Number.isInteger(color) || color < 0 || color > 0xffffffff) throw new Error(`color: ${color} is not 0xRRGGBBAA`);
    return color >>> 0;
  }
  const m = typeof color === 'string' ? /^#([0-9a-f]{3}|[0-9a-f]{6}|[0-9a-f]{8})$/i.exec(color) : null;
  if (!m) throw new Error(`color: ${show(color)} is not '#rgb', '#rrggbb' or '#rrggbbaa'`);
  let hex = m[1];
  if (hex.length === 3) hex = [...hex].map((c) => c + c).join('');
  if (hex.length === 6) hex += 'ff';
  return parseInt(hex, 16) >>> 0;
}

/** With a fraction of the alpha. */
export function fade(color: Color, alpha: number): number {
  const c = rgba(color);
  convertible(['color', 'alpha'], [0, alpha]);
  return ((c & 0xffffff00) | Math.round((c & 0xff) * Math.min(1, Math.max(0, alpha)))) >>> 0;
}

/** What a colour list holds, and polygon offsets. */
export const COLOR = 'a colour 0xRRGGBBAA (an integer in [0, 2^32))';
const OFFSET = 'an offset (a non-negative integer)';

/** A triangulation's `triangles` and `halfedges`, checked. */
function edgeArrays(t: Pick<Triangulation, 'triangles' | 'halfedges'>): [Uint32Array, Int32Array] {
  if (t == null || typeof t !== 'object') throw new Error('t: expected { triangles, halfedges }');
  return [asIds(t.triangles, 't.triangles'), asInt32(t.halfedges, 't.halfedges')];
}

function state(s: HighlightState | undefined): number {
  if (s === undefined) return 0;
  const v = STATES[s];
  if (v === undefined) throw new Error(`state: ${show(s)} is not one of ${Object.keys(STATES).join(', ')}`);
  return v;
}

/**
 * A picture in layers, drawn by crustmesh-render. Fill layers with whole arrays (`clear` then add),
 * then `draw(context)`: only the rectangle that changed since the last frame is redrawn and copied.
 * Holds wasm memory: call `free()` when done (a FinalizationRegistry frees it otherwise).
 */
/** A side in device pixels, rounded: wasm-bindgen would turn NaN into 0 and -1 into 4294967295
 * (the range itself is checked in Rust). */
function pixels(value: number, argument: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value) || value < 0 || value > 0xffffffff) {
    throw new Error(`${argument}: ${show(value)}: expected a number of device pixels`);
  }
  return Math.round(value);
}

export class Scene {
  #raw: wb.RawScene | null;
  private readonly layers = new Map<string, number>();
  private pal: Palette;

  /** A scene for a canvas of `width` x `height` device pixels. */
  constructor(width: number, height: number) {
    assertReady();
    this.#raw = new raw.RawScene(pixels(width, 'width'), pixels(height, 'height'));
    this.pal = palette();
  }

  /** Width in device pixels. */
  get width(): number {
    return this.#live().width;
  }

  /** Height in device pixels. */
  get height(): number {
    return this.#live().height;
  }

  /** Changes the size in device pixels (the next frame is drawn in full). */
  resize(width: number, height: number): void {
    this.#live().resize(pixels(width, 'width'), pixels(height, 'height'));
  }

  /** Sets the world-to-device transform. */
  setView(view: ViewTransform): void {
    if (view == null || typeof view !== 'object') throw new Error('view: expected { scale, tx, ty, yUp?, dpr }');
    const { scale, tx, ty, dpr } = view;
    const yUp = view.yUp ?? false;
    convertible(['view.scale', 'view.tx', 'view.ty', 'view.yUp', 'view.dpr'], [scale, tx, ty, yUp, dpr]);
    this.#live().setView(scale, tx, ty, yUp, dpr);
  }

  /** Sets the background colour. */
  setBackground(color: Color): void {
    this.#live().setBackground(rgba(color));
  }

  private id(name: string): number {
    let id = this.layers.get(name);
    if (id === undefined) {
      id = this.#live().layer(asString(name, 'name'));
      this.layers.set(name, id);
    }
    return id;
  }

  /** Creates the named layers in this order (bottom first), so drawing order does not depend on
   * which layer happens to be filled first. */
  order(...names: string[]): this {
    for (const name of names) this.id(name);
    return this;
  }

  /** Empties a layer. */
  clear(name: string): this {
    this.#live().clear(this.id(name));
    return this;
  }

  /** Shows or hides a layer. */
  setVisible(name: string, visible: boolean): this {
    convertible(['name', 'visible'], ['', visible]);
    this.#live().setVisible(this.id(name), visible);
    return this;
  }

  /** Points as discs. */
  points(name: string, coords: Coords, style: Style = {}): this {
    this.#live().points(this.id(name), asFloat64(coords, 'coords'), rgba(style.color ?? this.pal.point), style.radius ?? 3, state(style.state));
    return this;
  }

  /** Segments between points, `ids` holding pairs of point indices. */
  segments(name: string, coords: Coords, ids: ArrayLike<number>, style: Style = {}): this {
    this.#live().segments(this.id(name), asFloat64(coords, 'coords'), asIds(ids, 'ids'), rgba(style.color ?? this.pal.edge), style.width ?? 1, state(style.state));
    return this;
  }

  /** Every edge of a triangulation once. */
  edges(name: string, coords: Coords, t: Pick<Triangulation, 'triangles' | 'halfedges'>, style: Style = {}): this {
    this.#live().triangulationEdges(this.id(name), asFloat64(coords, 'coords'), ...edgeArrays(t), rgba(style.color ?? this.pal.edge), style.width ?? 1, state(style.state));
    return this;
  }

  /** Filled triangles: one colour for all, or one per triangle. */
  triangles(name: string, coords: Coords, triangles: Uint32Array, colors: Color | ArrayLike<number>): this {
    const list = typeof colors === 'number' || typeof colors === 'string' ? Uint32Array.of(rgba(colors)) : asIds(colors, 'colors', COLOR);
    this.#live().triangles(this.id(name), asFloat64(coords, 'coords'), asIds(triangles, 'triangles'), list);
    return this;
  }

  /** Circles: x, y, radius (world units) per circle. */
  circles(name: string, circles: Coords, style: Style = {}): this {
    this.#live().circles(this.id(name), asFloat64(circles, 'circles'), rgba(style.color ?? fade(this.pal.circle, 0.6)), style.width ?? 1, state(style.state));
    return this;
  }

  /** Polygons (Voronoi cells): corners `coords`, polygon i is corners offsets[i] .. offsets[i + 1]. */
  polygons(name: string, coords: Coords, offsets: Uint32Array, style: { fill?: Color; stroke?: Color; width?: number } = {}): this {
    const fill = style.fill === undefined ? 0 : rgba(style.fill);
    const stroke = style.stroke === undefined ? 0 : rgba(style.stroke);
    this.#live().polygons(this.id(name), asFloat64(coords, 'coords'), asIds(offsets, 'offsets', OFFSET), fill, stroke, style.width ?? 1);
    return this;
  }

  /** A polyline through the points, closed back to the start if `closed`. */
  polyline(name: string, coords: Coords, closed: boolean, style: Style = {}): this {
    this.#live().polyline(this.id(name), asFloat64(coords, 'coords'), closed, rgba(style.color ?? this.pal.ink), style.width ?? 1, state(style.state));
    return this;
  }

  /** Arrows: x0, y0, x1, y1 per arrow. */
  arrows(name: string, coords: Coords, style: Style = {}): this {
    this.#live().arrows(this.id(name), asFloat64(coords, 'coords'), rgba(style.color ?? this.pal.ink), style.width ?? 1.5, state(style.state));
    return this;
  }

  /** Draws what changed since the last frame; returns the redrawn rectangle (width 0: nothing). */
  render(full = false): Rect {
    const r = full ? this.#live().renderFull() : this.#live().render();
    return { x: r[0], y: r[1], width: r[2], height: r[3] };
  }

  /** The disjoint rectangles the last `render` redrew (it returns their bounding rectangle). */
  regions(): Rect[] {
    const r = this.#live().regions();
    const out: Rect[] = [];
    for (let k = 0; k + 3 < r.length; k += 4) out.push({ x: r[k], y: r[k + 1], width: r[k + 2], height: r[k + 3] });
    return out;
  }

  /** Straight RGBA of a rectangle (the whole canvas by default), as ImageData takes it. */
  rgba(rect: Rect = { x: 0, y: 0, width: this.width, height: this.height }): Uint8ClampedArray {
    return this.#live().rgba(rect.x, rect.y, rect.width, rect.height);
  }

  /**
   * Renders and copies the changed rectangle into a 2D canvas context (of the scene's size in device
   * pixels). Returns the rectangle copied.
   */
  draw(context: CanvasRenderingContext2D, full = false): Rect {
    const rect = this.render(full);
    if (rect.width > 0 && rect.height > 0) {
      if (this.#live().opaque()) {
        // Zero copy: an ImageData viewing the pixmap in wasm memory (made after rendering, since
        // memory may have grown), of which putImageData copies the dirty rectangle only.
        const { width, height } = this;
        // Each redrawn region is copied on its own: two small regions far apart are not the
        // rectangle spanning them.
        const view = new Uint8ClampedArray(wasmMemory().buffer, this.#live().pixelsPtr(), width * height * 4);
        const image = new ImageData(view, width, height);
        const r = this.#live().regions();
        for (let k = 0; k + 3 < r.length; k += 4) context.putImageData(image, 0, 0, r[k], r[k + 1], r[k + 2], r[k + 3]);
      } else {
        const image = new ImageData(this.rgba(rect) as Uint8ClampedArray<ArrayBuffer>, rect.width, rect.height);
        context.putImageData(image, rect.x, rect.y);
      }
    }
    return rect;
  }

  /** The whole picture as a PNG file. */
  png(): Uint8Array {
    return this.#live().png();
  }

  #live(): wb.RawScene {
    if (this.#raw == null) throw new Error('Scene: used after free()');
    return this.#raw;
  }

  /** Frees the wasm memory now (a FinalizationRegistry does otherwise); later calls throw. */
  free(): void {
    this.#raw?.free();
    this.#raw = null;
  }
}
