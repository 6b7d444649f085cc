// `npm run site` (after scripts/build.sh): the course page as a static site, in site/ or the folder
// given. Files only, every path relative to index.html, so any static host serves the folder as it
// is, at a domain's root or under a sub-path (https://example.org/crustmesh/):
//   index.html               the page, whose import map points 'crustmesh' at ./dist/index.js
//   web/page/layout.css      its style sheet
//   dist/...                 the built npm package, exactly the files npm packs (package.json "files")
//   dist/page/...            the page's modules and its worker (tsconfig.page.json)
//   web/data/points3d/...    the scans the 3D lessons fetch, with their acknowledgment
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readdirSync, rmSync } from 'node:fs';
import { dirname, isAbsolute, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = resolve(fileURLToPath(new URL('..', import.meta.url)));
const out = resolve(process.argv[2] ?? join(repo, 'site'));
// The folder is emptied first: never the repository or a folder that holds it.
const up = relative(out, repo);
if (up === '' || (!up.startsWith('..') && !isAbsolute(up))) throw new Error(`site: ${out} holds the repository; give a folder of its own`);
for (const file of ['dist/index.js', 'dist/wasm/crustmesh_bg.wasm', 'dist/page/main.js']) {
  if (!existsSync(join(repo, file))) throw new Error(`site: ${file} is missing: run scripts/build.sh (or npm run build) first`);
}

rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
const copy = (path) => {
  mkdirSync(dirname(join(out, path)), { recursive: true });
  cpSync(join(repo, path), join(out, path), { recursive: true });
};

copy('index.html');
copy('web/page/layout.css');
const [packed] = JSON.parse(execFileSync('npm', ['pack', '--dry-run', '--json', '--silent'], { cwd: repo, encoding: 'utf8' }));
const packageFiles = packed.files.map((f) => f.path).filter((p) => p.startsWith('dist/'));
for (const path of packageFiles) copy(path);
copy('dist/page');
for (const file of readdirSync(join(repo, 'web/data/points3d'))) copy(`web/data/points3d/${file}`);
console.log(`site: ${relative(process.cwd(), out) || '.'}/ written (${packageFiles.length} package files); serve it from any static host`);
