// The toolbar every lesson gets under its canvas: load your own data (a file picker, or a file
// dropped on the canvas) into lessons that take it, save the picture (PNG of the bitmap the Rust
// renderer drew; SVG of the scene's layers for 2D lessons), save the mesh in Triangle's formats or
// .off, and copy a link that holds the lesson, its controls and its points.
//
// The link is index.html#lesson-id&s=STATE, STATE the base64url of the JSON
// { c: { control id: value }, p: { part: value } (a drawn curve), l: the lesson's own state };
// plain #lesson-id still works.

import type { Lesson, LessonHost } from './lesson.js';
import { FileError, acceptList, describeKinds, meshFormats, parseFile, writeMesh } from './files.js';

/** What a share link holds. */
export interface SharedState {
  /** Control values by id (LessonHost.controlValues). */
  c?: Record<string, string | boolean>;
  /** The page components' parts (LessonHost.sharePart), by key. */
  p?: Record<string, unknown>;
  /** The lesson's getState(). */
  l?: unknown;
}

/** base64url (no padding) of the UTF-8 JSON of `state`. */
export function encodeState(state: SharedState): string {
  const bytes = new TextEncoder().encode(JSON.stringify(state));
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The state of a link; throws an Error saying what is wrong with it. */
export function decodeState(text: string): SharedState {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('the state is not base64url text');
  let binary: string;
  try {
    binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  } catch {
    throw new Error('the state is not base64url text (truncated?)');
  }
  let value: unknown;
  try {
    value = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(binary, (c) => c.charCodeAt(0))));
  } catch {
    throw new Error('the state is not JSON (truncated?)');
  }
  if (value === null || typeof value !== 'object' || Array.isArray(value)) throw new Error('the state is not an object');
  const s = value as SharedState;
  if (s.c !== undefined && (s.c === null || typeof s.c !== 'object' || Array.isArray(s.c))) throw new Error('the controls ("c") are not an object');
  return s;
}

/** The lesson id and the encoded state (or null) of a location hash without its '#'. */
export function parseHash(hash: string): { id: string; state: string | null } {
  const amp = hash.indexOf('&');
  if (amp < 0) return { id: hash, state: null };
  return { id: hash.slice(0, amp), state: new URLSearchParams(hash.slice(amp + 1)).get('s') };
}

/** The longest link made (Chromium takes 2 MB addresses; others less). */
const MAX_LINK = 2_000_000;

/** Offers `blob` for download as `name` (an <a download> on a Blob URL). */
function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  // Revoked later: the download reads the URL after the click returns.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

function button(parent: HTMLElement, id: string, label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.id = id;
  b.textContent = label;
  b.addEventListener('click', onClick);
  parent.append(b);
  return b;
}

/**
 * Fills `element` with the toolbar of a mounted lesson. Call after `mount`: what it shows depends
 * on what the lesson offered (`host.offer`) and on whether it draws in 2D.
 */
export function buildToolbar(host: LessonHost, lesson: Lesson, element: HTMLElement): void {
  const offers = host.offers;
  const accepts = offers.load ? offers.accepts ?? [] : [];
  const is3d = host.drawFrame !== null;

  async function loadFile(file: File): Promise<void> {
    try {
      const data = parseFile(file.name, new Uint8Array(await file.arrayBuffer()), accepts);
      const count = data.kind === 'pslg' ? data.pslg.vertices.length / 2 : data.points.length / (data.kind === 'cloud' ? 3 : 2);
      host.message(`${file.name}: ${count} ${data.kind === 'pslg' ? 'vertices' : 'points'} loaded`);
      // The lesson may say more (or name a problem the library found).
      offers.load!(data, file.name);
    } catch (e) {
      host.message(e instanceof FileError ? e.message : `${file.name}: ${e instanceof Error ? e.message : String(e)}`);
    }
  }

  const files = document.createElement('span');
  files.className = 'toolbar-group';
  if (accepts.length) {
    const input = document.createElement('input');
    input.type = 'file';
    input.id = 'file-input';
    input.accept = acceptList(accepts);
    const label = document.createElement('label');
    label.htmlFor = input.id;
    label.textContent = 'Your data: ';
    label.title = `${describeKinds(accepts)}; or drop a file on the canvas`;
    input.setAttribute('aria-describedby', 'file-hint');
    const hint = document.createElement('span');
    hint.id = 'file-hint';
    hint.className = 'hint';
    hint.textContent = `${describeKinds(accepts)}, or drop a file on the canvas`;
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      if (file) void loadFile(file).finally(() => (input.value = ''));
    });
    files.append(label, input, hint);
  }
  // A file dropped anywhere on the canvas: loaded, or refused with a message (never opened by the
  // browser in place of the page).
  host.listen(host.canvas, 'dragover', (e) => {
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = accepts.length ? 'copy' : 'none';
    if (accepts.length) host.canvas.classList.add('drop-target');
  });
  host.listen(host.canvas, 'dragleave', () => host.canvas.classList.remove('drop-target'));
  host.listen(host.canvas, 'drop', (e) => {
    e.preventDefault();
    host.canvas.classList.remove('drop-target');
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    if (!accepts.length) host.message(`${file.name}: this lesson takes no files`);
    else void loadFile(file);
  });

  const exports = document.createElement('span');
  exports.className = 'toolbar-group';
  button(exports, 'export-png', 'Save PNG', () => {
    host.canvas.toBlob((blob) => {
      if (blob) download(`${lesson.id}.png`, blob);
      else host.message('the canvas could not be encoded as PNG');
    }, 'image/png');
  });
  if (!is3d) {
    button(exports, 'export-svg', 'Save SVG', () => {
      const svg = host.svg();
      if (svg) download(`${lesson.id}.svg`, new Blob([svg], { type: 'image/svg+xml' }));
    });
  }
  if (offers.mesh) {
    const formats = !is3d ? ['node', 'ele', 'poly', 'off'] : offers.tetrahedral ? ['mesh', 'node', 'ele', 'off', 'ply', 'obj'] : ['off', 'ply', 'obj'];
    const select = document.createElement('select');
    select.id = 'mesh-format';
    for (const f of formats) {
      const o = document.createElement('option');
      o.value = f;
      o.textContent = `.${f}`;
      select.append(o);
    }
    const label = document.createElement('label');
    label.append('mesh as ', select);
    exports.append(label);
    button(exports, 'export-mesh', 'Save mesh', () => {
      const mesh = offers.mesh!();
      const format = select.value;
      if (!mesh) {
        host.message('there is no mesh to save yet');
        return;
      }
      if (!meshFormats(mesh).includes(format)) {
        const needs = mesh.dimension === 3 ? 'tetrahedra' : format === 'poly' ? 'segments' : 'triangles';
        host.message(`.${format} needs ${needs}, and this drawing has none: save it as ${meshFormats(mesh).map((f) => `.${f}`).join(' or ')}`);
        return;
      }
      try {
        download(`${lesson.id}.${format}`, new Blob([writeMesh(mesh, format)], { type: 'text/plain' }));
      } catch (e) {
        host.message(`the mesh could not be written: ${e instanceof Error ? e.message : String(e)}`);
      }
    });
  }

  const share = document.createElement('span');
  share.className = 'toolbar-group';
  const link = document.createElement('input');
  link.type = 'text';
  link.id = 'share-link';
  link.readOnly = true;
  link.placeholder = 'a link to this state';
  const linkLabel = document.createElement('label');
  linkLabel.className = 'visually-hidden';
  linkLabel.htmlFor = link.id;
  linkLabel.textContent = 'link to this lesson and its state';
  button(share, 'copy-link', 'Copy link', () => {
    const state: SharedState = { c: host.controlValues() };
    const parts: Record<string, unknown> = {};
    for (const [key, part] of host.parts) {
      const v = part.get();
      if (v !== undefined) parts[key] = v;
    }
    if (Object.keys(parts).length) state.p = parts;
    const own = offers.getState?.();
    if (own !== undefined) state.l = own;
    const address = (s: SharedState) => `${location.origin}${location.pathname}${location.search}#${lesson.id}&s=${encodeState(s)}`;
    link.value = address(state);
    if (link.value.length > MAX_LINK) {
      // Tens of thousands of points do not fit in an address: the controls alone then.
      link.value = address({ c: state.c });
      link.select();
      host.message(`the points would make the link ${Math.round(address(state).length / 1e6)} MB long, more than browsers take: this link keeps the settings only`);
      return;
    }
    link.select();
    if (!navigator.clipboard) {
      host.message('copy the link from the field beside the button');
      return;
    }
    navigator.clipboard.writeText(link.value).then(
      () => host.message('link copied: it opens this lesson with these settings'),
      () => host.message('copy the link from the field beside the button'),
    );
  });
  share.append(linkLabel, link);

  element.replaceChildren(...[files, exports, share].filter((g) => g.childElementCount));
}

/** Restores a link's state into a mounted lesson; a link that cannot be read says so in the note. */
export function restoreState(host: LessonHost, encoded: string): void {
  try {
    const state = decodeState(encoded);
    const skipped = host.restoreControls(state.c ?? {});
    for (const [key, value] of Object.entries(state.p ?? {})) {
      const part = host.parts.get(key);
      if (!part) throw new Error(`this lesson keeps no ${key}`);
      part.set(value);
    }
    if (state.l !== undefined) {
      if (!host.offers.setState) throw new Error('this lesson keeps no state beyond its controls');
      host.offers.setState(state.l);
    }
    if (skipped.length) host.message(`the link set controls this lesson does not have, or values they cannot take: ${skipped.join(', ')}`);
  } catch (e) {
    host.message(`the link's state could not be restored: ${e instanceof Error ? e.message : String(e)}`);
  }
}
