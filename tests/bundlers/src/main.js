// The app through the full entry (Vite, webpack, Rollup: the .wasm found by `new URL(..., import.meta.url)`).
import * as crustmesh from 'crustmesh';
import { run } from './app.js';

run(crustmesh);
