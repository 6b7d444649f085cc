// The app through both entries (used in place of main.js when the package has `crustmesh/delaunay`).
import * as crustmesh from 'crustmesh';
import * as small from 'crustmesh/delaunay';
import { run } from './app.js';

run(crustmesh, small);
