// The 3D view drawn in Rust by crustmesh-render (flat Lambert shading, a z-buffer): items added
// from whole typed arrays, an orbit camera (drag to rotate, wheel to zoom), frames copied into a
// canvas with putImageData. World: right-handed, z up; surfaces face where their right-hand-rule
// normal points (outward for crust3d / cocone output), back faces in their own colour.

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { assertReady, wasmMemory } from './init.js';
import { asFloat64, convertible, show, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';
import { COLOR, palette, rgba, type Color } from './render.js';

/** The orbit camera: the point looked at, the eye's direction (radians, z up) and distance, the
 * lens (`fov` radians across the shorter side; 0: orthographic, showing `orthoSize` world units). */
export interface Camera3d {
  target: [number, number, number];
  yaw: number;
  pitch: number;
  distance: number;
  fov: number;
  orthoSize: number;
}

/** How a surface is drawn. */
export interface SurfaceStyle {
  /** Front colour (when no per-triangle colours are given). */
  color?: Color;
  /** Back-face colour (the course's orange by default); `null`: lit like the front; `'hidden'`:
   * back faces culled (a closed surface seen from outside looks the same, faster). */
  back?: Color | null | 'hidden';
  /** Per-triangle colours (alpha 0 hides a triangle). */
  colors?: ArrayLike<number>;
  /** Edges drawn on top in this colour. */
  wireframe?: Color;
  /** Edge width in pixels (1). */
  width?: number;
}

/** How tetrahedra are drawn. */
export interface TetStyle {
  color?: Color;
  /** Per-tetrahedron colours (alpha 0 hides one: show the slivers only). */
  colors?: ArrayLike<number>;
  /** Each tetrahedron shrunk by this fraction about its centroid (0..1; 0.2 by default). */
  explode?: number;
  /** Edges in this colour (the ink colour by default; `null`: none). */
  wireframe?: Color | null;
  width?: number;
}

function size(value: number, argument: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value) || value < 0 || value > 0xffffffff) {
    throw new Error(`${argument}: ${show(value)}: expected a number of device pixels`);
  }
  return Math.round(value);
}

function colorList(colors: ArrayLike<number> | undefined): Uint32Array {
  return colors === undefined ? new Uint32Array(0) : asIds(colors, 'style.colors', COLOR);
}

/**
 * A 3D picture: add items (each call returns an id for `setVisible`), move the camera, `draw` into
 * a canvas. Every frame is drawn in full. Holds wasm memory: call `free()` when done.
 */
export class View3d {
  #raw: wb.RawView3d | null;
  /** Device pixels per CSS pixel: point radii and line widths are given in CSS pixels and
   * multiplied by it (set it to `devicePixelRatio`). */
  pixelRatio = 1;

  /** A view for a canvas of `width` x `height` device pixels. */
  constructor(width: number, height: number) {
    assertReady();
    this.#raw = new raw.RawView3d(size(width, 'width'), size(height, 'height'));
  }

  get width(): number {
    return this.#live().width;
  }

  get height(): number {
    return this.#live().height;
  }

  /** Changes the size in device pixels. */
  resize(width: number, height: number): void {
    this.#live().resize(size(width, 'width'), size(height, 'height'));
  }

  /** Removes every item. */
  clear(): this {
    this.#live().clear();
    return this;
  }

  setVisible(item: number, visible: boolean): this {
    convertible(['item', 'visible'], [item, visible]);
    this.#live().setVisible(item, visible);
    return this;
  }

  /** Points (x, y, z each) as discs of `radius` pixels. */
  points(coords: Coords, style: { color?: Color; radius?: number } = {}): number {
    return this.#live().points(asFloat64(coords, 'coords'), rgba(style.color ?? palette().point), (style.radius ?? 3) * this.pixelRatio);
  }

  /** Segments between points, pairs of ids. */
  segments(coords: Coords, ids: ArrayLike<number>, style: { color?: Color; width?: number } = {}): number {
    return this.#live().segments(asFloat64(coords, 'coords'), asIds(ids, 'ids'), rgba(style.color ?? palette().edge), (style.width ?? 1) * this.pixelRatio);
  }

  /** Segments from each origin along its direction times `scale` (pole vectors, normals). */
  vectors(origins: Coords, directions: Coords, scale: number, style: { color?: Color; width?: number } = {}): number {
    convertible(['origins', 'directions', 'scale'], [0, 0, scale]);
    return this.#live().vectors(asFloat64(origins, 'origins'), asFloat64(directions, 'directions'), scale, rgba(style.color ?? palette().ink), (style.width ?? 1) * this.pixelRatio);
  }

  /** A shaded triangle surface. */
  surface(vertices: Coords, triangles: ArrayLike<number>, style: SurfaceStyle = {}): number {
    const pal = palette();
    const mode = style.back === null ? 0 : style.back === 'hidden' ? 2 : 1;
    const back = mode === 1 ? rgba((style.back as Color | undefined) ?? pal.circle) : 0;
    const wire = style.wireframe === undefined ? 0 : rgba(style.wireframe);
    return this.#live().surface(asFloat64(vertices, 'vertices'), asIds(triangles, 'triangles'), colorList(style.colors), rgba(style.color ?? pal.accent), mode, back, wire, (style.width ?? 1) * this.pixelRatio);
  }

  /** Tetrahedra, exploded. */
  tetrahedra(vertices: Coords, tetrahedra: ArrayLike<number>, style: TetStyle = {}): number {
    const pal = palette();
    const wire = style.wireframe === null ? 0 : rgba(style.wireframe ?? pal.ink);
    return this.#live().tetrahedra(asFloat64(vertices, 'vertices'), asIds(tetrahedra, 'tetrahedra'), colorList(style.colors), rgba(style.color ?? 0xc8c8c8ff), style.explode ?? 0.2, wire, (style.width ?? 1) * this.pixelRatio);
  }

  /** Frames the visible items; false when there is nothing to frame. */
  fit(): boolean {
    return this.#live().fit();
  }

  /** Rotates for a pointer drag of (dx, dy) pixels. */
  orbit(dx: number, dy: number): this {
    convertible(['dx', 'dy'], [dx, dy]);
    this.#live().orbit(dx, dy);
    return this;
  }

  /** Zooms for a wheel event's deltaY (positive: away). */
  zoom(delta: number): this {
    convertible(['delta'], [delta]);
    this.#live().zoom(delta);
    return this;
  }

  /** Moves the target with a drag of (dx, dy) device pixels. */
  pan(dx: number, dy: number): this {
    convertible(['dx', 'dy'], [dx, dy]);
    this.#live().pan(dx, dy);
    return this;
  }

  get camera(): Camera3d {
    const c = this.#live().getCamera();
    return { target: [c[0], c[1], c[2]], yaw: c[3], pitch: c[4], distance: c[5], fov: c[6], orthoSize: c[7] };
  }

  set camera(c: Camera3d) {
    if (c == null || typeof c !== 'object' || c.target == null) throw new Error('camera: expected { target: [x, y, z], yaw, pitch, distance, fov, orthoSize }');
    const values = [c.target[0], c.target[1], c.target[2], c.yaw, c.pitch, c.distance, c.fov, c.orthoSize];
    convertible(['camera.target[0]', 'camera.target[1]', 'camera.target[2]', 'camera.yaw', 'camera.pitch', 'camera.distance', 'camera.fov', 'camera.orthoSize'], values);
    this.#live().setCamera(Float64Array.from(values as number[]));
  }

  setBackground(color: Color): this {
    this.#live().setBackground(rgba(color));
    return this;
  }

  /** Renders a frame; returns its straight RGBA (a copy). */
  rgba(): Uint8ClampedArray {
    const r = this.#live();
    r.render();
    return new Uint8ClampedArray(wasmMemory().buffer, r.pixelsPtr(), r.width * r.height * 4).slice();
  }

  /** Renders a frame into a 2D canvas context of the view's size (no copy through JS). */
  draw(context: CanvasRenderingContext2D): void {
    const r = this.#live();
    r.render();
    const view = new Uint8ClampedArray(wasmMemory().buffer, r.pixelsPtr(), r.width * r.height * 4);
    context.putImageData(new ImageData(view, r.width, r.height), 0, 0);
  }

  /** The last frame as a PNG file (render or draw first). */
  png(): Uint8Array {
    return this.#live().png();
  }

  #live(): wb.RawView3d {
    if (this.#raw == null) throw new Error('View3d: used after free()');
    return this.#raw;
  }

  /** Frees the wasm memory now; later calls throw. */
  free(): void {
    this.#raw?.free();
    this.#raw = null;
  }
}
