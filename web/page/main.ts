// The course page: the table of contents by chapter, one lesson at a time at index.html#lesson-id
// (index.html#lesson-id&s=STATE restores a shared state: web/page/toolbar.ts).

import init from 'crustmesh';
import { LessonHost, type Lesson } from './lesson.js';
import { chapters, lessons } from './lessons/index.js';
import { buildToolbar, parseHash, restoreState } from './toolbar.js';
import { addSkipLink, installKeyboard } from './keyboard.js';

const status = document.getElementById('status') as HTMLElement;

function buildNav(nav: HTMLElement): void {
  for (const chapter of chapters) {
    const section = document.createElement('section');
    const h = document.createElement('h2');
    h.textContent = chapter.title;
    const intro = document.createElement('p');
    intro.className = 'chapter-intro';
    intro.textContent = chapter.intro;
    const list = document.createElement('ol');
    for (const lesson of lessons.filter((l) => l.chapter === chapter.id)) {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = `#${lesson.id}`;
      a.textContent = lesson.title;
      a.dataset.lesson = lesson.id;
      li.append(a);
      list.append(li);
    }
    section.append(h, intro);
    if (list.children.length) section.append(list);
    nav.append(section);
  }
}

let current: { lesson: Lesson; host: LessonHost; mounted: { unmount(): void } } | null = null;

function show(hash: string): void {
  const { id, state } = parseHash(hash);
  const lesson = lessons.find((l) => l.id === id) ?? lessons[0];
  // The same lesson again: kept as it is, unless a link brings a state.
  if (current?.lesson === lesson && state === null) return;
  if (current) {
    current.mounted.unmount();
    current.host.dispose();
  }
  const main = document.getElementById('lesson') as HTMLElement;
  main.replaceChildren();
  const article = document.createElement('article');
  article.id = `lesson-${lesson.id}`;
  const title = document.createElement('h2');
  title.textContent = lesson.title;
  const idea = document.createElement('p');
  idea.className = 'idea';
  idea.innerHTML = lesson.idea;
  const controls = document.createElement('div');
  controls.className = 'controls';
  const canvas = document.createElement('canvas');
  canvas.tabIndex = 0;
  canvas.setAttribute('aria-label', `${lesson.title}: interactive drawing`);
  const stats = document.createElement('p');
  stats.className = 'stats';
  stats.setAttribute('aria-live', 'polite');
  const figure = document.createElement('div');
  figure.className = 'figure';
  figure.append(canvas, stats);
  const toolbar = document.createElement('div');
  toolbar.className = 'toolbar';
  toolbar.setAttribute('role', 'group');
  toolbar.setAttribute('aria-label', 'your data, export and share');
  article.append(title, idea, controls, figure, toolbar);
  main.append(article);
  const host = new LessonHost(canvas, controls, stats);
  current = { lesson, host, mounted: lesson.mount(host) };
  installKeyboard(host, figure, ['pointerdown', 'pointermove'].some((t) => host.canvasEvents.has(t)));
  buildToolbar(host, lesson, toolbar);
  if (state !== null) restoreState(host, state);
  document.title = `${lesson.title} - crustmesh course`;
  for (const a of document.querySelectorAll<HTMLAnchorElement>('nav a[data-lesson]')) {
    if (a.dataset.lesson === lesson.id) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
}

try {
  await init();
  buildNav(document.getElementById('toc') as HTMLElement);
  addSkipLink();
  show(location.hash.slice(1));
  addEventListener('hashchange', () => show(location.hash.slice(1)));
  status.textContent = 'ready';
} catch (e) {
  status.textContent = `crustmesh failed to load: ${e instanceof Error ? e.message : String(e)}`;
  throw e;
}
