// The common interface of the course's lessons, and the host that gives each lesson its canvas,
// its controls and its numbers. One module per lesson implements `Lesson`; later issues only add
// files to lessons/ and a line to lessons/index.ts.

import { Scene, type ViewTransform } from 'crustmesh';
import type { DataKind, ExportedMesh, LoadedData } from './files.js';
import { RecordingScene } from './svg.js';
import { JobCancelled, jobs, runHere, type Progress } from './jobs.js';
import type { JobArgs, JobKind, JobResult } from './job-kinds.js';

/** How a lesson runs a job (`LessonHost.compute`). */
export interface ComputeOptions {
  /** What the job is, for the progress line and messages (default: its kind). */
  label?: string;
  /** The job's error (the library's message); by default shown as the lesson's message. */
  onError?: (error: Error) => void;
  /** Runs it on the main thread instead, synchronously (for comparison; no progress, no Cancel). */
  mainThread?: boolean;
}

/** The progress line is shown only for jobs that last longer than this (ms): no flicker. */
const PROGRESS_DELAY = 150;

/** The two chapters of the course, in the lecture's order. */
export type Chapter = 'reconstruction' | 'meshing';

/** A lesson: an idea of the course, with an interactive canvas. */
export interface Lesson {
  /** Its address: index.html#id. */
  id: string;
  title: string;
  chapter: Chapter;
  /** The lesson's statement, a short HTML paragraph shown beside the canvas. */
  idea: string;
  /** Builds the lesson in the host; returns what tears it down. */
  mount(host: LessonHost): { unmount(): void };
}

/** The world every 2D lesson draws in: WORLD_WIDTH x WORLD_HEIGHT units, y down, scaled to fit. */
export const WORLD_WIDTH = 900;
export const WORLD_HEIGHT = 600;
/** The largest canvas pixel buffer (device pixels): one 4K screen's worth. A canvas whose CSS size
 * times the device pixel ratio would exceed it gets a smaller ratio (each frame costs per pixel). */
export const MAX_CANVAS_PIXELS = 3840 * 2160;

/**
 * What a lesson may offer the page's toolbar (every part optional): data it takes from a file, the
 * mesh it shows for download, and the state its controls do not hold, for the share link. The
 * picture (PNG, and SVG for 2D lessons) and the controls' values need nothing from the lesson.
 */
export interface LessonOffers {
  /** The kinds of file data the lesson takes. */
  accepts?: DataKind[];
  /** Takes data read from a file (2D data already fitted to the world); `name` is the file's. */
  load?(data: LoadedData, name: string): void;
  /** The mesh (or PSLG, or surface) shown now, or null when there is none. */
  mesh?(): ExportedMesh | null;
  /** The mesh is tetrahedral (3D meshing): the tetrahedral formats are offered too. */
  tetrahedral?: boolean;
  /** What the controls do not hold (points edited by hand, a loaded file): JSON-able, or undefined. */
  getState?(): unknown;
  /** Restores what `getState` gave (after the controls are restored). */
  setState?(state: unknown): void;
}

/** An input the host made, whose value the share link keeps. */
type Control = HTMLInputElement | HTMLSelectElement;

/** Everything a lesson needs from the page. */
export class LessonHost {
  readonly canvas: HTMLCanvasElement;
  readonly controls: HTMLElement;
  readonly stats: HTMLElement;
  readonly scene: Scene;
  /** What the lesson offers the toolbar (`offer`). */
  offers: LessonOffers = {};
  /** Parts of the state kept by the page's own components (a drawn curve), by key, for the share
   * link beside the controls and the lesson's own state: `sharePart`. */
  readonly parts = new Map<string, { get(): unknown; set(value: unknown): void }>();
  /** The controls made through `toggle`, `number`, `slider` and `select`, in order, by id. */
  private readonly inputs = new Map<string, Control>();
  private readonly context: CanvasRenderingContext2D;
  private frame = 0;
  private readonly cleanups: (() => void)[] = [];
  private resizeHandlers: (() => void)[] = [];
  /** Called before each frame is drawn, to refill the scene's layers. */
  onFrame: (() => void) | null = null;
  /** The event types listened to on the canvas through `listen` (the keyboard layer looks for pointer events). */
  readonly canvasEvents = new Set<string>();
  /** Draws the frame instead of the 2D scene (the 3D lessons' View3d). */
  drawFrame: ((context: CanvasRenderingContext2D) => void) | null = null;
  /** The job this lesson waits for (`compute`), and its progress line. */
  private job: { id: number; label: string; shown: number } | null = null;
  private readonly progressLine: HTMLElement;
  private readonly progressBar: HTMLProgressElement;
  private readonly progressText: HTMLElement;
  private readonly cancelButton: HTMLButtonElement;
  private disposed = false;

  constructor(canvas: HTMLCanvasElement, controls: HTMLElement, stats: HTMLElement) {
    this.canvas = canvas;
    this.controls = controls;
    this.stats = stats;
    const context = canvas.getContext('2d');
    if (!context) throw new Error('this browser has no 2D canvas');
    this.context = context;
    this.scene = new RecordingScene(1, 1);
    this.fit();
    const observer = new ResizeObserver(() => {
      this.fit();
      this.resizeHandlers.forEach((f) => f());
      this.redraw();
    });
    observer.observe(canvas);
    this.cleanups.push(() => observer.disconnect());

    // The progress of a job in the worker: a bar, "done / total step", Cancel (also Escape).
    this.progressLine = document.createElement('div');
    this.progressLine.className = 'job';
    this.progressLine.hidden = true;
    this.progressBar = document.createElement('progress');
    this.progressBar.id = 'job-progress';
    this.progressText = document.createElement('span');
    this.progressText.id = 'job-status';
    this.progressText.setAttribute('role', 'status');
    this.progressText.setAttribute('aria-live', 'polite');
    this.progressBar.setAttribute('aria-labelledby', this.progressText.id);
    this.cancelButton = document.createElement('button');
    this.cancelButton.type = 'button';
    this.cancelButton.id = 'job-cancel';
    this.cancelButton.textContent = 'Cancel';
    this.cancelButton.addEventListener('click', () => this.cancel());
    this.progressLine.append(this.progressBar, ' ', this.progressText, ' ', this.cancelButton);
    // Over the canvas's top-left corner (index.html's CSS): where the eye is, no layout shift; and
    // before it in the tab order.
    canvas.before(this.progressLine);
    this.listen(window, 'keydown', (e) => {
      if (e.key === 'Escape' && this.job) {
        e.preventDefault();
        this.cancel();
      }
    });
  }

  /**
   * Runs job `kind` in the page's worker (web/page/worker.ts) and hands its result to `onResult`
   * on the main thread, where the lesson draws it. While it runs the figure is `aria-busy` and,
   * after a moment, a progress bar with Cancel shows. A newer `compute` supersedes the one still
   * running (its result is dropped, the worker stopped); Cancel leaves the last result in place
   * and says "cancelled"; leaving the lesson cancels quietly. Errors go to `onError`, or the
   * lesson's message.
   */
  compute<K extends JobKind>(kind: K, args: JobArgs<K>, onResult: (result: JobResult<K>) => void, options: ComputeOptions = {}): void {
    const label = options.label ?? kind;
    const failed = (e: unknown) => {
      const error = e instanceof Error ? e : new Error(String(e));
      if (options.onError) options.onError(error);
      else this.message(`${label}: ${error.message}`);
    };
    if (this.job) jobs.cancel(this.job.id, 'superseded');
    if (options.mainThread) {
      this.endJob();
      let result: JobResult<K>;
      try {
        result = runHere(kind, args);
      } catch (e) {
        failed(e);
        return;
      }
      onResult(result);
      return;
    }
    const promise = jobs.run(kind, args, { onProgress: (p) => this.showProgress(promise.id, p) });
    const job = { id: promise.id, label, shown: 0 };
    this.job = job;
    this.figure.setAttribute('aria-busy', 'true');
    this.progressBar.removeAttribute('value');
    this.progressText.textContent = label;
    job.shown = window.setTimeout(() => {
      if (this.job === job) this.progressLine.hidden = false;
    }, PROGRESS_DELAY);
    promise.then(
      (result) => {
        if (this.job !== job || this.disposed) return;
        try {
          onResult(result);
        } finally {
          this.endJob();
        }
      },
      (e: unknown) => {
        if (e instanceof JobCancelled) {
          // Superseded: the newer job owns the progress line. Left: nothing to say.
          if (e.reason === 'cancelled' && !this.disposed) this.message(`${label}: cancelled`);
          if (e.reason !== 'superseded' && this.job === job) this.endJob();
          return;
        }
        if (this.job !== job || this.disposed) return;
        this.endJob();
        failed(e);
      },
    );
  }

  /** Whether a job of this lesson is running. */
  get computing(): boolean {
    return this.job !== null;
  }

  /** Cancels the lesson's running job (the Cancel button). */
  cancel(): void {
    if (this.job) jobs.cancel(this.job.id, 'cancelled');
  }

  private get figure(): HTMLElement {
    return this.stats.parentElement ?? this.canvas;
  }

  private showProgress(id: number, p: Progress): void {
    if (this.job?.id !== id) return;
    this.progressBar.max = Math.max(1, p.total);
    this.progressBar.value = p.done;
    this.progressText.textContent = `${p.done} / ${p.total} ${p.label}`;
  }

  private endJob(): void {
    if (this.job) clearTimeout(this.job.shown);
    this.job = null;
    const hadFocus = this.progressLine.contains(document.activeElement);
    this.progressLine.hidden = true;
    this.figure.removeAttribute('aria-busy');
    // Cancel had the focus: give it to the canvas rather than to nothing.
    if (hadFocus) this.canvas.focus();
  }

  /** Device pixels per CSS pixel now, capped so that the buffer stays within MAX_CANVAS_PIXELS. */
  get dpr(): number {
    const ratio = window.devicePixelRatio || 1;
    const css = Math.max(1, this.canvas.clientWidth * this.canvas.clientHeight);
    return Math.min(ratio, Math.sqrt(MAX_CANVAS_PIXELS / css));
  }

  /** The world-to-CSS-pixel transform in use. */
  view(): ViewTransform {
    const scale = this.canvas.clientWidth / WORLD_WIDTH || 1;
    return { scale, tx: 0, ty: 0, dpr: this.dpr };
  }

  /** Sizes the canvas's pixel buffer to its CSS size times the device pixel ratio (sharp on HiDPI). */
  private fit(): void {
    const width = Math.max(1, Math.round(this.canvas.clientWidth * this.dpr));
    const height = Math.max(1, Math.round(this.canvas.clientHeight * this.dpr));
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    this.scene.resize(width, height);
    this.scene.setView(this.view());
  }

  /** The world point under a pointer event. */
  worldOf(event: { clientX: number; clientY: number }): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    const s = WORLD_WIDTH / (r.width || 1);
    return [(event.clientX - r.left) * s, (event.clientY - r.top) * s];
  }

  /** World units per CSS pixel (for hit radii given in pixels). */
  get worldPerPixel(): number {
    return WORLD_WIDTH / (this.canvas.clientWidth || WORLD_WIDTH);
  }

  /** Asks for a frame (coalesced to one per animation frame). */
  redraw(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.onFrame?.();
      if (this.drawFrame) this.drawFrame(this.context);
      else this.scene.draw(this.context);
    });
  }

  /** A component's part of the share link: `get` gives a JSON-able value or undefined (nothing to
   * keep), `set` restores one (after the controls, before the lesson's own state) and throws an
   * Error saying what is wrong with a bad one. */
  sharePart(key: string, get: () => unknown, set: (value: unknown) => void): void {
    this.parts.set(key, { get, set });
  }

  /** Offers the toolbar file loading, a mesh to download or a state to share (see `LessonOffers`). */
  offer(offers: LessonOffers): void {
    this.offers = { ...this.offers, ...offers };
  }

  /** The drawing as SVG (2D lessons; null for those that draw their own frame, the 3D ones). */
  svg(): string | null {
    if (this.drawFrame || !(this.scene instanceof RecordingScene)) return null;
    return this.scene.toSvg(this.canvas.clientWidth, this.canvas.clientHeight);
  }

  /** The values of the controls, by id: a number or text for sliders, numbers and drop-downs, a
   * boolean for checkboxes. */
  controlValues(): Record<string, string | boolean> {
    const out: Record<string, string | boolean> = {};
    for (const [id, input] of this.inputs) out[id] = input instanceof HTMLInputElement && input.type === 'checkbox' ? input.checked : input.value;
    return out;
  }

  /**
   * Sets controls to `values` (from `controlValues`), in the order they were made, each firing the
   * event its lesson listens to, as if the student had set it. Unknown ids and values a control
   * cannot take are skipped; returns their ids.
   */
  restoreControls(values: Record<string, unknown>): string[] {
    const skipped: string[] = [];
    for (const [id, input] of this.inputs) {
      if (!(id in values)) continue;
      const v = values[id];
      if (input instanceof HTMLInputElement && input.type === 'checkbox') {
        if (typeof v !== 'boolean') {
          skipped.push(id);
          continue;
        }
        if (input.checked === v) continue;
        input.checked = v;
        input.dispatchEvent(new Event('change'));
        continue;
      }
      if (typeof v !== 'string') {
        skipped.push(id);
        continue;
      }
      if (input.value === v) continue;
      input.value = v;
      // A value the control cannot hold (an option it lacks, a number out of its range) is refused.
      if (input.value !== v) {
        skipped.push(id);
        continue;
      }
      input.dispatchEvent(new Event(input instanceof HTMLInputElement && input.type === 'range' ? 'input' : 'change'));
    }
    for (const id of Object.keys(values)) if (!this.inputs.has(id)) skipped.push(id);
    return skipped;
  }

  /** Shows a number in the lesson's statistics line: `<output id="stat-NAME">`. */
  setStat(name: string, label: string, value: number | string): void {
    let out = this.stats.querySelector<HTMLOutputElement>(`#stat-${name}`);
    if (!out) {
      const span = document.createElement('span');
      span.className = 'stat';
      span.append(`${label}: `);
      out = document.createElement('output');
      out.id = `stat-${name}`;
      span.append(out);
      this.stats.append(span);
    }
    out.value = String(value);
  }

  /** A one-line message under the canvas (empty text hides it). */
  message(text: string): void {
    let p = this.stats.parentElement?.querySelector<HTMLElement>('.note');
    if (!p) {
      p = document.createElement('p');
      p.className = 'note';
      p.setAttribute('role', 'status');
      this.stats.after(p);
    }
    p.textContent = text;
  }

  /** A checkbox control. */
  toggle(id: string, label: string, checked: boolean, onChange: (checked: boolean) => void): HTMLInputElement {
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.id = id;
    input.checked = checked;
    input.addEventListener('change', () => onChange(input.checked));
    this.inputs.set(id, input);
    const wrap = document.createElement('label');
    wrap.append(input, ` ${label}`);
    this.controls.append(wrap);
    return input;
  }

  /** A button control. */
  button(id: string, label: string, onClick: () => void): HTMLButtonElement {
    const button = document.createElement('button');
    button.type = 'button';
    button.id = id;
    button.textContent = label;
    button.addEventListener('click', onClick);
    this.controls.append(button);
    return button;
  }

  /** A number input control. */
  number(id: string, label: string, value: number, min: number, max: number): HTMLInputElement {
    const input = document.createElement('input');
    input.type = 'number';
    input.id = id;
    input.value = String(value);
    input.min = String(min);
    input.max = String(max);
    this.inputs.set(id, input);
    const wrap = document.createElement('label');
    wrap.append(`${label} `, input);
    this.controls.append(wrap);
    return input;
  }

  /** A range slider control; `onInput` runs as it moves. The current value is shown beside it. */
  slider(id: string, label: string, min: number, max: number, step: number, value: number, onInput: (v: number) => void): HTMLInputElement {
    const input = document.createElement('input');
    input.type = 'range';
    input.id = id;
    input.min = String(min);
    input.max = String(max);
    input.step = String(step);
    input.value = String(value);
    const shown = document.createElement('output');
    shown.id = `${id}-value`;
    shown.value = String(value);
    input.addEventListener('input', () => {
      shown.value = input.value;
      onInput(Number(input.value));
    });
    this.inputs.set(id, input);
    const wrap = document.createElement('label');
    wrap.append(`${label} `, input, ' ', shown);
    this.controls.append(wrap);
    return input;
  }

  /** A drop-down control. */
  select(id: string, label: string, options: [value: string, text: string][], value: string, onChange: (v: string) => void): HTMLSelectElement {
    const select = document.createElement('select');
    select.id = id;
    for (const [v, text] of options) {
      const o = document.createElement('option');
      o.value = v;
      o.textContent = text;
      select.append(o);
    }
    select.value = value;
    select.addEventListener('change', () => onChange(select.value));
    this.inputs.set(id, select);
    const wrap = document.createElement('label');
    wrap.append(`${label} `, select);
    this.controls.append(wrap);
    return select;
  }

  /** Adds an event listener that is removed when the lesson is left. */
  listen<K extends keyof HTMLElementEventMap>(target: HTMLElement | Window, type: K, handler: (e: HTMLElementEventMap[K]) => void, options?: AddEventListenerOptions): void {
    target.addEventListener(type, handler as EventListener, options);
    if (target === this.canvas) this.canvasEvents.add(type);
    this.cleanups.push(() => target.removeEventListener(type, handler as EventListener, options));
  }

  /** Runs `f` whenever the canvas changes size. */
  onResize(f: () => void): void {
    this.resizeHandlers.push(f);
  }

  /** Tears everything down (listeners, the scene's wasm memory). */
  dispose(): void {
    this.disposed = true;
    if (this.job) jobs.cancel(this.job.id, 'left');
    this.endJob();
    if (this.frame) cancelAnimationFrame(this.frame);
    this.cleanups.forEach((f) => f());
    this.resizeHandlers = [];
    this.onFrame = null;
    this.drawFrame = null;
    this.scene.free();
  }
}
