// esbuild through both entries: the small entry's .wasm comes by the alias `crustmesh-delaunay-wasm`,
// set by tests/bundlers.test.mjs to the .wasm the package exports next to `./delaunay`.
import * as crustmesh from 'crustmesh';
import * as small from 'crustmesh/delaunay';
import wasm from 'crustmesh/crustmesh_bg.wasm';
import smallWasm from 'crustmesh-delaunay-wasm';
import { run } from './app.js';

run(crustmesh, small, { full: new URL(wasm, import.meta.url), small: new URL(smallWasm, import.meta.url) });
