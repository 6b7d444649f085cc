// esbuild leaves `new URL('./x.wasm', import.meta.url)` alone, so the app imports the .wasm file
// (`--loader:.wasm=file` copies it next to the bundle and gives its path from there) and hands
// its URL to init().
import * as crustmesh from 'crustmesh';
import wasm from 'crustmesh/crustmesh_bg.wasm';
import { run } from './app.js';

run(crustmesh, null, { full: new URL(wasm, import.meta.url) });
