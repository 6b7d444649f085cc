// The course page without a mouse, on a phone, on a 4K screen and by touch, in a real browser: the
// keyboard alone does what the pointer does in every lesson with a pointer interaction (the numbers
// and the picture change), every control is reached by Tab with a visible focus, nothing overflows a
// 360 px viewport, the canvas is sharp at device pixel ratio 2, taps and touch drags edit points.
// No timing assertions.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { frame, stat, num, picture, open, finish } from './lesson-harness.mjs';

/** The keyboard cursor's step in world units (web/page/keyboard.ts) and the largest canvas buffer
 * (web/page/lesson.ts). */
const STEP = 5;
const BIG_STEP = 25;
const MAX_CANVAS_PIXELS = 3840 * 2160;

/** Focuses the canvas by Tab from the last control above it (a keyboard focus: :focus-visible). */
async function tabToCanvas(page) {
  await page.evaluate(() => {
    const canvas = document.querySelector('canvas');
    const before = [...document.querySelectorAll('article .controls button, article .controls input, article .controls select')].at(-1);
    (before ?? document.querySelector('article h2'))?.focus?.();
    if (!before) canvas.focus();
  });
  for (let i = 0; i < 5 && !(await page.evaluate(() => document.activeElement?.tagName === 'CANVAS')); i++) await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.tagName), 'CANVAS', 'Tab reaches the canvas');
}

/** Presses `key` `n` times, then waits for the frame. */
async function press(page, key, n = 1) {
  for (let i = 0; i < n; i++) await page.keyboard.press(key);
  await frame(page);
}

test('keyboard: "From points to shape": Enter adds, Enter picks up and drops, Escape puts back, Delete removes', async () => {
  const { page, errors, context } = await open('points-to-shape');
  await page.click('#clear');
  await tabToCanvas(page);
  assert.equal(await num(page, 'points'), 0);
  const hint = await page.textContent('#keys-hint');
  assert.match(hint, /arrow keys/);
  assert.equal(await page.getAttribute('canvas', 'aria-describedby'), 'keys-hint');
  assert.ok(await page.isVisible('.key-cursor'), 'the cursor shows when the canvas has keyboard focus');
  const outline = await page.evaluate(() => getComputedStyle(document.querySelector('canvas')).outlineStyle);
  assert.notEqual(outline, 'none', 'the focused canvas has a visible outline');

  const empty = await picture(page);
  await press(page, 'Enter');
  assert.equal(await num(page, 'points'), 1, 'Enter adds a point at the cursor');
  assert.notEqual(await picture(page), empty);
  await press(page, 'Shift+ArrowRight', 4);
  await press(page, ' ');
  await press(page, 'Shift+ArrowDown', 4);
  await press(page, 'Enter');
  assert.equal(await num(page, 'points'), 3, 'Space and Enter add points where the cursor went');
  assert.equal(await num(page, 'triangles'), 1);

  // Pick up the last point (the cursor is on it), move it, drop it: same count, another picture.
  const placed = await picture(page);
  await press(page, 'Enter');
  assert.equal(await num(page, 'points'), 3, 'Enter on a point picks it up, adds none');
  assert.ok(await page.evaluate(() => document.querySelector('.key-cursor').classList.contains('holding')));
  await press(page, 'Shift+ArrowLeft', 8);
  const dragged = await picture(page);
  assert.notEqual(dragged, placed, 'the held point follows the cursor');
  await press(page, 'Escape');
  assert.equal(await picture(page), placed, 'Escape puts the point back where it was');
  assert.equal(await num(page, 'points'), 3);

  await press(page, 'Enter');
  await press(page, 'Shift+ArrowLeft', 8);
  await press(page, 'Enter');
  assert.equal(await num(page, 'points'), 3);
  assert.notEqual(await picture(page), placed, 'dropped where the cursor is');
  // Delete removes the point under the cursor (the selected one, by the lesson's own key)...
  await press(page, 'Delete');
  assert.equal(await num(page, 'points'), 2, 'Delete removes the point');
  // ...and, nothing being selected, the one under the cursor.
  await press(page, 'Shift+ArrowUp', 4);
  await press(page, 'Shift+ArrowRight', 4); // back on the first point, where it started
  await press(page, 'Backspace');
  assert.equal(await num(page, 'points'), 1, 'Backspace removes the point under the cursor');
  await finish(page, 'a11y-points-to-shape', errors, context);
});

test('keyboard: the dragging lessons (doubling angle, encroachment, lemma) and the PSLG editor', async () => {
  {
    const { page, errors, context } = await open('doubling-angle');
    await tabToCanvas(page);
    const theta = await num(page, 'theta');
    const before = await picture(page);
    await press(page, 'Enter'); // the apex jumps to the cursor and is held
    await press(page, 'Shift+ArrowUp', 3);
    await press(page, 'Enter');
    const moved = await num(page, 'theta');
    assert.notEqual(moved, theta, 'the apex moved: another smallest angle');
    assert.notEqual(await picture(page), before);
    assert.ok(Math.abs((await num(page, 'new-min')) - (await num(page, 'new-bound'))) < 1e-3, 'still the doubled angle');
    await press(page, 'ArrowUp', 3); // not holding any more: nothing moves
    assert.equal(await num(page, 'theta'), moved);
    await finish(page, 'a11y-doubling-angle', errors, context);
  }
  {
    const { page, errors, context } = await open('encroachment');
    await tabToCanvas(page);
    const before = await picture(page);
    const angle = await num(page, 'angle');
    await press(page, 'Enter'); // a new point at the cursor, held
    const added = await num(page, 'angle');
    assert.notEqual(added, angle, 'the new point is the selected one');
    await press(page, 'Shift+ArrowDown', 6);
    await press(page, 'Enter');
    assert.notEqual(await num(page, 'angle'), added, 'the held point moved with the cursor');
    assert.notEqual(await picture(page), before);
    await finish(page, 'a11y-encroachment', errors, context);
  }
  {
    const { page, errors, context } = await open('lemma');
    await tabToCanvas(page);
    const pieces = new Set([await num(page, 'pieces')]);
    const before = await picture(page);
    await press(page, 'Enter');
    for (let i = 0; i < 10; i++) {
      await press(page, 'Shift+ArrowUp');
      pieces.add(await num(page, 'pieces'));
      assert.equal(await stat(page, 'lemma'), 'yes');
    }
    await press(page, 'Enter');
    assert.ok(pieces.size >= 2, `the disk moved over the curve: pieces ${[...pieces]}`);
    assert.notEqual(await picture(page), before);
    await finish(page, 'a11y-lemma', errors, context);
  }
  {
    const { page, errors, context } = await open('pslg-editor');
    await tabToCanvas(page);
    await press(page, 'Enter');
    await press(page, 'Shift+ArrowRight', 6);
    await press(page, 'Enter');
    await press(page, 'Shift+ArrowDown', 6);
    await press(page, 'Enter');
    assert.equal(await num(page, 'vertices'), 3, 'Enter adds vertices');
    await page.selectOption('#mode', 'segments');
    await page.focus('canvas');
    // Segments around the triangle 2 -> 1 -> 0 -> 2: Enter on a vertex picks it, Enter on another
    // joins them; a closed loop bounds a domain, and its CDT has a triangle.
    await press(page, 'Enter');
    await press(page, 'Shift+ArrowUp', 6);
    await press(page, 'Enter');
    await press(page, 'Enter');
    await press(page, 'Shift+ArrowLeft', 6);
    await press(page, 'Enter');
    await press(page, 'Enter');
    await press(page, 'Shift+ArrowRight', 6);
    await press(page, 'Shift+ArrowDown', 6);
    await press(page, 'Enter');
    assert.equal(await num(page, 'segments'), 3, 'segments joined from the keyboard');
    assert.equal(await num(page, 'triangles'), 1, 'the closed loop is a domain');
    await press(page, 'Delete'); // the vertex under the cursor, with its two segments
    assert.deepEqual([await num(page, 'vertices'), await num(page, 'segments')], [2, 1], 'Delete removes the vertex');
    await finish(page, 'a11y-pslg-editor', errors, context);
  }
});

test('keyboard: probes follow the cursor (medial axis, lfs, lfs of a PSLG); a curve is drawn with the keys', async () => {
  for (const [id, name] of [['medial-axis', 'radius'], ['lfs', 'lfs-x'], ['pslg-lfs', 'lfs']]) {
    const { page, errors, context } = await open(id);
    await tabToCanvas(page);
    const seen = new Set();
    const before = await picture(page);
    for (const key of ['Shift+ArrowLeft', 'Shift+ArrowUp', 'Shift+ArrowRight', 'Shift+ArrowRight', 'Shift+ArrowDown', 'Shift+ArrowDown']) {
      await press(page, key, 3);
      seen.add(await stat(page, name));
    }
    assert.ok(seen.size >= 2, `${id}: ${name} follows the cursor (${[...seen]})`);
    assert.notEqual(await picture(page), before, `${id}: the probe is drawn where the cursor is`);
    await finish(page, `a11y-${id}`, errors, context);
  }
  // Drawing a curve: "your own (draw it)", then Enter, a loop of arrows, Enter.
  const { page, errors, context } = await open('lfs');
  const lo = await num(page, 'lfs-min');
  await page.selectOption('#shape', 'drawn');
  await tabToCanvas(page);
  await press(page, 'Shift+ArrowLeft', 6);
  await press(page, 'Enter');
  for (const key of ['ArrowUp', 'ArrowRight', 'ArrowDown', 'ArrowLeft']) await press(page, key, 12 * (key === 'ArrowUp' || key === 'ArrowDown' ? 3 : 4));
  await press(page, 'Enter');
  assert.equal(await page.textContent('.note'), '', 'the stroke made a curve');
  assert.notEqual(await num(page, 'lfs-min'), lo, 'the keyboard-drawn curve replaced the neck');
  await finish(page, 'a11y-draw-curve', errors, context);
});

test('keyboard: the 3D view turns with the arrow keys; the crust lesson drags a sample of 5000', async () => {
  {
    const { page, errors, context } = await open('poles');
    await tabToCanvas(page);
    assert.match(await page.textContent('#keys-hint'), /turn/);
    assert.equal(await page.$('.key-cursor'), null, 'no cursor in 3D: the arrows turn the view');
    const before = await picture(page);
    await press(page, 'Shift+ArrowLeft', 2);
    assert.notEqual(await picture(page), before, 'the view turned');
    await finish(page, 'a11y-poles', errors, context);
  }
  {
    const { page, errors, context } = await open('crust');
    await page.click('#random-on-curve');
    await frame(page);
    assert.equal(await num(page, 'samples'), 5000);
    const edges = await num(page, 'edges');
    await tabToCanvas(page);
    // Walk the cursor until Enter picks a sample up (the numbers say so when it moves).
    let held = false;
    for (let i = 0; i < 120 && !held; i++) {
      await press(page, 'ArrowRight');
      await press(page, 'Enter');
      held = await page.evaluate(() => document.querySelector('.key-cursor').classList.contains('holding'));
    }
    assert.ok(held, 'a sample under the cursor is picked up');
    const before = await picture(page);
    await press(page, 'Shift+ArrowUp', 4);
    await press(page, 'Enter');
    assert.equal(await num(page, 'samples'), 5000);
    assert.notEqual(await picture(page), before, 'the crust follows the dragged sample');
    assert.ok((await num(page, 'extra')) + (await num(page, 'missing')) > 0 || (await num(page, 'edges')) !== edges,
      'a sample dragged off the curve changes the crust');
    await finish(page, 'a11y-crust', errors, context);
  }
});

/** The focusable controls of the lesson (buttons, inputs, selects, the canvas), by a description. */
const focusables = (page) => page.evaluate(() =>
  [...document.querySelectorAll('main button, main input, main select, main canvas, main textarea, main a[href]')]
    .filter((el) => !el.disabled && el.getClientRects().length > 0 && el.tabIndex >= 0)
    .map((el) => el.id || `${el.tagName}:${el.textContent?.trim() || el.getAttribute('aria-label') || ''}`));

test('every control of every lesson is reached by Tab, with a visible focus outline', async () => {
  const { page, errors, context } = await open('points-to-shape');
  const ids = await page.$$eval('nav a[data-lesson]', (as) => as.map((a) => a.dataset.lesson));
  for (const id of ids) {
    await page.evaluate((id) => { location.hash = id; }, id);
    await page.waitForFunction((id) => document.getElementById(`lesson-${id}`) !== null, id);
    // A lesson that loads a file (the scans) may still enable or redraw controls after its first
    // frame: a walk that misses a control is made once more, after the lesson has settled.
    let wanted;
    let reached;
    for (let attempt = 0; attempt < 2; attempt++) {
      await frame(page);
      if (attempt > 0) await page.waitForTimeout(1000);
      wanted = await focusables(page);
      assert.ok(wanted.length >= 3, `${id}: controls found (${wanted})`);
      // From the skip link (the page's first Tab stop), through the lesson.
      await page.focus('.skip-link');
      await page.keyboard.press('Enter');
      reached = new Map();
      for (let i = 0; i < 3 * wanted.length + 10 && reached.size < wanted.length; i++) {
        await page.keyboard.press('Tab');
        const f = await page.evaluate(() => {
          const el = document.activeElement;
          if (!el || !el.closest('main')) return null;
          const s = getComputedStyle(el);
          return { key: el.id || `${el.tagName}:${el.textContent?.trim() || el.getAttribute('aria-label') || ''}`,
            outline: s.outlineStyle, width: parseFloat(s.outlineWidth), visible: el.matches(':focus-visible') };
        });
        if (f) reached.set(f.key, f);
      }
      if (wanted.every((key) => reached.has(key))) break;
    }
    for (const key of wanted) {
      const f = reached.get(key);
      assert.ok(f, `${id}: Tab reaches ${key}`);
      assert.ok(f.visible && f.outline !== 'none' && f.width >= 2, `${id}: ${key} shows its focus (${f.outline} ${f.width}px)`);
    }
  }
  await finish(page, 'a11y-tab', errors, context);
});

test('a skip link, first in the page, takes the keyboard past the table of contents to the lesson', async () => {
  const { page, errors, context } = await open('crust');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.className), 'skip-link');
  assert.ok(await page.evaluate(() => document.activeElement.getBoundingClientRect().top >= 0), 'shown when focused');
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement?.closest('article')?.id), 'lesson-crust');
  assert.equal(await page.evaluate(() => location.hash), '#crust', 'the address is still the lesson');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'shape', 'the next Tab is the first control');
  await finish(page, 'a11y-skip-link', errors, context);
});

test('a 360 x 740 phone: no lesson overflows horizontally, the canvas fits, the lesson comes first', async () => {
  const { page, errors, context } = await open('points-to-shape', { viewport: { width: 360, height: 740 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const links = await page.$$eval('nav a[data-lesson]', (as) => as.map((a) => a.dataset.lesson));
  assert.ok(links.length >= 30);
  const order = await page.evaluate(() => document.querySelector('main').getBoundingClientRect().top < document.querySelector('nav').getBoundingClientRect().top);
  assert.ok(order, 'the lesson is above the table of contents');
  for (const id of links) {
    await page.evaluate((id) => { location.hash = id; }, id);
    await page.waitForFunction((id) => document.getElementById(`lesson-${id}`) !== null, id);
    await frame(page);
    const m = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      canvas: document.querySelector('canvas').getBoundingClientRect().width,
      right: Math.max(...[...document.querySelectorAll('main *')].map((el) => el.getBoundingClientRect().right)),
    }));
    assert.ok(m.scroll <= 360, `${id}: scrollWidth ${m.scroll} <= 360`);
    assert.ok(m.canvas <= 360, `${id}: canvas ${m.canvas} px wide`);
    assert.ok(m.right <= 360.5, `${id}: everything within the viewport (right edge ${m.right})`);
  }
  await finish(page, 'a11y-phone', errors, context);
});

test('a 3840 x 2160 screen at device pixel ratio 2: a sharp canvas, readable line lengths', async () => {
  for (const id of ['points-to-shape', 'poles']) {
    const { page, errors, context } = await open(id, { viewport: { width: 3840, height: 2160 }, deviceScaleFactor: 2 });
    const m = await page.evaluate(() => {
      const c = document.querySelector('canvas');
      const idea = document.querySelector('.idea');
      const ch = parseFloat(getComputedStyle(idea).fontSize) * 0.6;
      return { width: c.width, height: c.height, css: c.clientWidth, cssH: c.clientHeight, idea: idea.getBoundingClientRect().width, ch };
    });
    const dpr = Math.min(2, Math.sqrt(MAX_CANVAS_PIXELS / (m.css * m.cssH)));
    assert.equal(m.width, Math.round(m.css * dpr), `${id}: pixel width ${m.width} for ${m.css} CSS px`);
    assert.equal(m.height, Math.round(m.cssH * dpr));
    assert.ok(m.css >= 1200, `${id}: the canvas uses the screen (${m.css} CSS px)`);
    assert.ok(m.idea <= 1000, `${id}: the statement's lines stay readable (${m.idea} px)`);
    await finish(page, `a11y-4k-${id}`, errors, context);
  }
});

test('touch: a tap adds a point, a touch drag moves one (points-to-shape)', async () => {
  const { page, errors, context } = await open('points-to-shape', { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true });
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('canvas')).touchAction), 'none');
  await page.click('#clear');
  const box = await (await page.$('canvas')).boundingBox();
  const at = (fx, fy) => [box.x + fx * box.width, box.y + fy * box.height];
  for (const [fx, fy] of [[0.2, 0.3], [0.8, 0.3], [0.5, 0.8]]) await page.touchscreen.tap(...at(fx, fy));
  await frame(page);
  assert.equal(await num(page, 'points'), 3, 'each tap adds a point');
  assert.equal(await num(page, 'triangles'), 1);
  const before = await picture(page);
  const cdp = await context.newCDPSession(page);
  const touch = (type, [x, y]) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  await touch('touchStart', at(0.5, 0.8));
  for (let k = 1; k <= 10; k++) await touch('touchMove', at(0.5, 0.8 - k * 0.04));
  await touch('touchEnd', at(0.5, 0.4));
  await frame(page);
  assert.equal(await num(page, 'points'), 3, 'the drag grabbed the point, added none');
  assert.notEqual(await picture(page), before, 'the point moved with the finger');
  await finish(page, 'a11y-touch', errors, context);
});
