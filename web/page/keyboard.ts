// Keyboard control of every lesson's canvas, written once for all of them: with the canvas focused,
// a cursor (an overlay over the canvas) moves with the arrow keys, and the host sends the canvas the
// same pointer events a mouse at the cursor would send. So every pointer interaction a lesson has
// (adding a point, dragging one, placing a probe, drawing a curve) works from the keyboard without
// code in the lesson:
//
//   arrows          move the cursor (Shift: five times farther); hover probes follow it, a picked-up
//                   point moves with it (pointermove, with the button down while holding)
//   Enter, Space    a click at the cursor (pointerdown); if the lesson starts a drag there (it asks to
//                   capture the pointer) the button stays down until the next Enter or Space
//                   (pointerup), else it is released at once
//   Delete, Backspace  a right-click at the cursor (contextmenu: "remove the point under it"), unless
//                   the lesson already handled the key itself (its own Delete of the selected point)
//   Escape          cancels a drag: the cursor goes back to where it was picked up, then the button
//                   is released (pointercancel, pointerup)
//
// The 3D views keep their own keys (arrows turn, + and - zoom: web/page/stage3d.ts) and ask for no
// cursor (`keyboardOptions`). A lesson's own key handlers run first (they are on the canvas; these
// listen on its parent): a key a lesson handled (`preventDefault`) is left alone.

import { WORLD_WIDTH, type LessonHost } from './lesson.js';

/** The pointer id of the keyboard cursor: no real pointer has it. */
export const KEYBOARD_POINTER_ID = 0x6b6579;
/** Cursor steps in world units (the world is WORLD_WIDTH wide): arrows, and Shift+arrows. */
export const CURSOR_STEP = 5;
export const CURSOR_BIG_STEP = 25;

/** What a canvas's lesson wants of the keyboard layer. */
export interface KeyboardOptions {
  /** Whether the arrow keys move a cursor (default: when the lesson listens to pointer events). */
  cursor?: boolean;
  /** The hint shown under the canvas (default: the cursor's keys). */
  hint?: string;
}

const optionsOf = new WeakMap<HTMLCanvasElement, KeyboardOptions>();

/** Sets what the keyboard layer does on this canvas (the 3D stage: its own keys, no cursor). */
export function keyboardOptions(canvas: HTMLCanvasElement, options: KeyboardOptions): void {
  optionsOf.set(canvas, { ...optionsOf.get(canvas), ...options });
}

/** The hint of the cursor's keys. */
export const CURSOR_HINT =
  'Keyboard: Tab to the drawing; the arrow keys move a cursor that stands for the pointer (Shift: faster). Enter or ' +
  'Space clicks there, and what the click picks up (a point to drag, a stroke) stays held until the next Enter or ' +
  'Space; Escape puts it back; Delete removes the point under the cursor.';

/**
 * Installs the keyboard layer on a mounted lesson: the cursor overlay and the hint in `figure` (the
 * canvas's parent), the key handlers. `pointerEvents` is whether the lesson listens to pointer events
 * on its canvas (no cursor otherwise). Everything is removed with the host (`host.listen`).
 */
export function installKeyboard(host: LessonHost, figure: HTMLElement, pointerEvents: boolean): void {
  const canvas = host.canvas;
  const options = optionsOf.get(canvas) ?? {};
  const enabled = options.cursor ?? pointerEvents;
  const hintText = options.hint ?? (enabled ? CURSOR_HINT : '');
  if (hintText) {
    const hint = document.createElement('p');
    hint.className = 'keys-hint';
    hint.id = 'keys-hint';
    hint.textContent = hintText;
    canvas.after(hint);
    canvas.setAttribute('aria-describedby', hint.id);
  }
  if (!enabled) return;

  const cursor = document.createElement('div');
  cursor.className = 'key-cursor';
  cursor.setAttribute('aria-hidden', 'true');
  cursor.hidden = true;
  figure.append(cursor);

  /** The cursor in world coordinates; `origin` where the held button went down. */
  let [x, y] = [WORLD_WIDTH / 2, (WORLD_WIDTH / 2) * (canvas.clientHeight / (canvas.clientWidth || 1))];
  let origin: [number, number] | null = null;
  let captured = false;

  // The browser refuses to capture a pointer that is not down; for the keyboard's, a capture request
  // is the lesson saying "a drag starts here", so the button stays down.
  const capture = canvas.setPointerCapture.bind(canvas);
  const release = canvas.releasePointerCapture.bind(canvas);
  canvas.setPointerCapture = (id: number) => {
    if (id === KEYBOARD_POINTER_ID) captured = true;
    else capture(id);
  };
  canvas.releasePointerCapture = (id: number) => {
    if (id !== KEYBOARD_POINTER_ID) release(id);
  };

  const worldHeight = () => WORLD_WIDTH * (canvas.clientHeight / (canvas.clientWidth || 1));
  function place(): void {
    const s = (canvas.clientWidth || 1) / WORLD_WIDTH;
    cursor.style.left = `${canvas.offsetLeft + canvas.clientLeft + x * s}px`;
    cursor.style.top = `${canvas.offsetTop + canvas.clientTop + y * s}px`;
    cursor.classList.toggle('holding', origin !== null);
  }
  function show(): void {
    cursor.hidden = false;
    place();
  }

  /** Sends the canvas the pointer event a mouse at the cursor would. */
  function send(type: string, buttons: number): void {
    const r = canvas.getBoundingClientRect();
    const s = r.width / WORLD_WIDTH;
    const init: PointerEventInit = {
      bubbles: true,
      cancelable: true,
      composed: true,
      clientX: r.left + x * s,
      clientY: r.top + y * s,
      pointerId: KEYBOARD_POINTER_ID,
      pointerType: 'mouse',
      isPrimary: true,
      button: type === 'pointermove' ? -1 : 0,
      buttons,
    };
    canvas.dispatchEvent(type === 'contextmenu' ? new MouseEvent(type, { ...init, button: 2, buttons: 0 }) : new PointerEvent(type, init));
  }

  function press(): void {
    if (origin) {
      origin = null;
      send('pointerup', 0);
    } else {
      captured = false;
      send('pointerdown', 1);
      if (captured) origin = [x, y];
      else send('pointerup', 0);
    }
    place();
  }

  function cancel(): boolean {
    if (!origin) return false;
    [x, y] = origin;
    send('pointermove', 1);
    origin = null;
    send('pointercancel', 0);
    send('pointerup', 0);
    place();
    return true;
  }

  const moves: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
  host.listen(figure, 'keydown', (e) => {
    if (e.target !== canvas || e.defaultPrevented || e.altKey || e.ctrlKey || e.metaKey) return;
    const move = moves[e.key];
    if (move) {
      const step = e.shiftKey ? CURSOR_BIG_STEP : CURSOR_STEP;
      x = Math.min(WORLD_WIDTH, Math.max(0, x + move[0] * step));
      y = Math.min(worldHeight(), Math.max(0, y + move[1] * step));
      send('pointermove', origin ? 1 : 0);
    } else if (e.key === 'Enter' || e.key === ' ') {
      if (e.repeat) {
        e.preventDefault();
        return;
      }
      press();
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      send('contextmenu', 0);
    } else if (e.key === 'Escape') {
      if (!cancel()) return;
    } else {
      return;
    }
    e.preventDefault();
    show();
  });
  // A real pointer over the canvas takes the cursor along, so the keys go on from where it is.
  host.listen(canvas, 'pointermove', (e) => {
    if (!e.isTrusted || origin) return;
    [x, y] = host.worldOf(e);
    if (!cursor.hidden) place();
  });
  host.listen(canvas, 'focus', () => {
    if (!canvas.matches(':focus-visible')) return;
    show();
    if (!origin) send('pointermove', 0); // probes go where the cursor is
  });
  host.listen(canvas, 'blur', () => {
    if (origin) press(); // drop what is held where it is
    cursor.hidden = true;
  });
  host.onResize(() => {
    y = Math.min(y, worldHeight());
    if (!cursor.hidden) place();
  });
}

/**
 * A "skip to the lesson" link, first in the page and shown when it has keyboard focus: it moves the
 * focus to the lesson's title, past the table of contents (a link to "#lesson" would be taken for a
 * lesson's address, so it is handled here).
 */
export function addSkipLink(): void {
  const link = document.createElement('a');
  link.className = 'skip-link';
  link.href = '#';
  link.textContent = 'Skip to the lesson';
  link.addEventListener('click', (e) => {
    e.preventDefault();
    const title = document.querySelector<HTMLElement>('main article h2');
    if (!title) return;
    title.tabIndex = -1;
    title.focus();
  });
  document.body.prepend(link);
}
