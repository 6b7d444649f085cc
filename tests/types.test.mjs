// The package's TypeScript declarations: a consumer file type-checks against the packed package.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { repoRoot } from './helpers.mjs';

test('a TypeScript consumer type-checks against the published declarations', () => {
  const here = dirname(fileURLToPath(import.meta.url));
  const config = join(here, 'tsconfig.consumer.json');
  writeFileSync(config, JSON.stringify({
    compilerOptions: { target: 'ES2022', module: 'ES2022', moduleResolution: 'bundler', strict: true, noEmit: true, lib: ['ES2022', 'DOM'], types: [] },
    files: [join(here, 'consumer.ts')],
  }));
  const tsc = join(repoRoot, 'node_modules/.bin/tsc');
  const run = spawnSync(tsc, ['-p', config], { encoding: 'utf8', cwd: here });
  assert.equal(run.status, 0, run.stdout + run.stderr);
  // And a wrong use is rejected, so the check is real.
  writeFileSync(join(here, 'wrong.ts'), "import { Delaunator } from 'crustmesh';\nconst d = new Delaunator([0, 0]);\nconst n: string = d.trianglesLen;\nexport { n };\n");
  writeFileSync(config, JSON.stringify({ compilerOptions: { strict: true, noEmit: true, moduleResolution: 'bundler', module: 'ES2022', target: 'ES2022', types: [] }, files: [join(here, 'wrong.ts')] }));
  const wrong = spawnSync(tsc, ['-p', config], { encoding: 'utf8', cwd: here });
  assert.notEqual(wrong.status, 0);
  assert.match(wrong.stdout + wrong.stderr, /not assignable to type 'string'/);
  // The small entry declares the Delaunay family only: the meshing API is not there.
  writeFileSync(join(here, 'wrong.ts'), "import { refine } from 'crustmesh/delaunay';\nexport { refine };\n");
  const notThere = spawnSync(tsc, ['-p', config], { encoding: 'utf8', cwd: here });
  assert.notEqual(notThere.status, 0);
  assert.match(notThere.stdout + notThere.stderr, /has no exported member named 'refine'|has no exported member 'refine'/);
});
