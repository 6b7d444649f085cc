// What the 3D lessons share: a View3d drawing into the lesson's canvas, an orbit camera on the
// pointer (drag to rotate, shift-drag or two fingers to pan, wheel or pinch to zoom) and on the
// keyboard (arrows rotate, + and - zoom, 0 re-frames, with the canvas focused), and the frame time
// reported as a number.

import { View3d } from 'crustmesh';
import type { LessonHost } from './lesson.js';
import { keyboardOptions } from './keyboard.js';

export class Stage3d {
  readonly view: View3d;
  private readonly host: LessonHost;
  /** Called before each frame to refill the view (after `clear()`); return nothing. */
  onFill: ((view: View3d) => void) | null = null;
  private dirty = true;
  private framed = false;

  constructor(host: LessonHost) {
    this.host = host;
    const canvas = host.canvas;
    this.view = new View3d(Math.max(1, canvas.width), Math.max(1, canvas.height));
    this.view.pixelRatio = host.dpr;
    canvas.style.touchAction = 'none';
    keyboardOptions(canvas, { cursor: false, hint: 'Keyboard: Tab to the view, then the arrow keys turn it (Shift: faster), + and \u2212 zoom, 0 re-frames.' });
    canvas.setAttribute('aria-label', `${canvas.getAttribute('aria-label') ?? '3D view'}; drag or use the arrow keys to rotate, + and - to zoom, 0 to re-frame`);
    host.drawFrame = (context) => {
      if (this.dirty) {
        this.view.clear();
        this.onFill?.(this.view);
        this.dirty = false;
        if (!this.framed) this.framed = this.view.fit();
      }
      const t0 = performance.now();
      this.view.draw(context);
      host.setStat('frame-ms', 'frame (ms)', (performance.now() - t0).toFixed(1));
    };
    host.onResize(() => {
      this.view.resize(Math.max(1, canvas.width), Math.max(1, canvas.height));
      if (this.view.pixelRatio !== host.dpr) {
        this.view.pixelRatio = host.dpr;
        this.dirty = true;
      }
    });

    const pointers = new Map<number, { x: number; y: number }>();
    let pinch = 0;
    host.listen(canvas, 'pointerdown', (e) => {
      canvas.setPointerCapture(e.pointerId);
      pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (pointers.size === 2) pinch = spread(pointers);
    });
    host.listen(canvas, 'pointermove', (e) => {
      const last = pointers.get(e.pointerId);
      if (!last) return;
      const dx = e.clientX - last.x;
      const dy = e.clientY - last.y;
      pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (pointers.size >= 2) {
        const now = spread(pointers);
        if (pinch > 0 && now > 0) this.view.zoom(-1000 * Math.log(now / pinch));
        pinch = now;
        this.view.pan((dx * host.dpr) / 2, (dy * host.dpr) / 2);
      } else if (e.shiftKey) {
        this.view.pan(dx * host.dpr, dy * host.dpr);
      } else {
        this.view.orbit(dx, dy);
      }
      host.redraw();
    });
    const up = (e: PointerEvent) => {
      pointers.delete(e.pointerId);
      pinch = 0;
    };
    host.listen(canvas, 'pointerup', up);
    host.listen(canvas, 'pointercancel', up);
    host.listen(canvas, 'wheel', (e) => {
      e.preventDefault();
      this.view.zoom(e.deltaY);
      host.redraw();
    }, { passive: false });
    host.listen(canvas, 'keydown', (e) => {
      const step = e.shiftKey ? 60 : 15;
      const keys: Record<string, () => void> = {
        ArrowLeft: () => this.view.orbit(-step, 0),
        ArrowRight: () => this.view.orbit(step, 0),
        ArrowUp: () => this.view.orbit(0, -step),
        ArrowDown: () => this.view.orbit(0, step),
        '+': () => this.view.zoom(-150),
        '=': () => this.view.zoom(-150),
        '-': () => this.view.zoom(150),
        '0': () => this.view.fit(),
      };
      const action = keys[e.key];
      if (!action) return;
      e.preventDefault();
      action();
      host.redraw();
    });
  }

  /** The items changed: refill before the next frame. `reframe` also fits the camera again. */
  changed(reframe = false): void {
    this.dirty = true;
    if (reframe) this.framed = false;
    this.host.redraw();
  }

  /** A perspective or an orthographic lens. */
  setOrthographic(orthographic: boolean): void {
    const c = this.view.camera;
    this.view.camera = { ...c, fov: orthographic ? 0 : Math.PI / 4 };
    this.host.redraw();
  }

  free(): void {
    this.view.free();
  }
}

function spread(pointers: Map<number, { x: number; y: number }>): number {
  const [a, b] = [...pointers.values()];
  return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
}

/** Adds the usual view controls: a perspective/orthographic switch. */
export function viewControls(host: LessonHost, stage: Stage3d): void {
  host.toggle('orthographic', 'orthographic', false, (on) => stage.setOrthographic(on));
}

/** Unit normal of triangle a, b, c (x, y, z each in `coords`). */
export function triangleNormal(coords: ArrayLike<number>, a: number, b: number, c: number): [number, number, number] {
  const u = [coords[3 * b] - coords[3 * a], coords[3 * b + 1] - coords[3 * a + 1], coords[3 * b + 2] - coords[3 * a + 2]];
  const v = [coords[3 * c] - coords[3 * a], coords[3 * c + 1] - coords[3 * a + 1], coords[3 * c + 2] - coords[3 * a + 2]];
  const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const l = Math.hypot(n[0], n[1], n[2]) || 1;
  return [n[0] / l, n[1] / l, n[2] / l];
}
