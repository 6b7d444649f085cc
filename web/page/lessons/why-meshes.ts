// Lesson "Why meshes": one domain cut into triangles three ways. The constrained Delaunay
// triangulation of the input alone (slivers along the curved holes), Ruppert's refinement with an
// angle bound, and the same with an area bound too; triangles coloured by their smallest angle.

import { constrained, refine, palette, fade, type Mesh2D, type Pslg } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { STEINER_BUDGET, angleColors, deg, drawMesh, key, minAngles, offerMesh, offerPslgFiles, plate, triangleCorners } from '../pslg.js';

const DOMAINS: Record<string, { label: string; pslg: () => Pslg }> = {
  plate: { label: 'plate with holes', pslg: () => plate() },
  key: { label: 'key', pslg: key },
};

const MESHES: [string, string][] = [
  ['poor', 'input points only (constrained Delaunay)'],
  ['refined', 'refined: no angle below the bound'],
  ['sized', 'refined + largest area'],
];

const WHY: Record<string, string> = {
  poor:
    'Only the input vertices: long thin triangles (dark) fan out from the holes. A linear element on a sliver ' +
    'interpolates gradients badly (large angles) and makes the stiffness matrix ill-conditioned (small angles).',
  refined:
    'Ruppert refinement added Steiner points until no angle is below the bound: every triangle is well shaped, ' +
    'small where the domain has small features, large elsewhere.',
  sized:
    'With a largest area as well, the elements are also small enough everywhere for the function being ' +
    'approximated: more elements, a smaller error, a higher cost.',
};

export const whyMeshesLesson: Lesson = {
  id: 'why-meshes',
  title: 'Why meshes',
  chapter: 'meshing',
  idea:
    'To solve a differential equation by <b>finite elements</b>, space is cut into triangles and the solution is ' +
    'approximated by a function that is linear on each. A <b>good mesh</b> controls the <b>shape</b> of its elements ' +
    '(no small angles: the interpolation error and the conditioning of the linear system depend on them), their ' +
    '<b>size</b> (small where the function varies fast) and their <b>number</b> (each element costs). Compare three ' +
    'meshes of the same domain; colour is the smallest angle of each triangle, dark for slivers, yellow near 60&deg;.',

  mount(host: LessonHost) {
    const colors = palette();
    let [domain, kind, minAngle, maxArea] = ['plate', 'refined', 25, 400];
    let mesh: Mesh2D;
    let mins: Float64Array = new Float64Array(0);
    let worst = -1;
    const scene = host.scene.order('fill', 'edges', 'segments', 'worst');

    /** A PSLG from a file (or a link), meshed instead of the chosen domain. */
    let loaded: Pslg | null = null;

    function update() {
      const pslg = loaded ?? DOMAINS[domain].pslg();
      mesh =
        kind === 'poor'
          ? constrained(pslg)
          : refine(pslg, { minAngle, maxArea: kind === 'sized' ? maxArea : 0, maxSteiner: STEINER_BUDGET });
      mins = minAngles(mesh.vertices, mesh.triangles);
      worst = mins.length ? mins.reduce((best, a, t) => (a < mins[best] ? t : best), 0) : -1;
      host.setStat('triangles', 'triangles', mesh.triangles.length / 3);
      host.setStat('vertices', 'vertices', mesh.vertices.length / 2);
      host.setStat('min-angle', 'smallest angle', deg(mesh.stats.minAngle));
      host.setStat('max-angle', 'largest angle', deg(mesh.stats.maxAngle));
      host.message(WHY[kind]);
      host.redraw();
    }

    host.onFrame = () => {
      drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, angleColors(mins));
      scene.clear('worst');
      // The worst triangle, outlined: the one that limits the mesh's quality.
      if (worst >= 0) {
        const corners = triangleCorners(mesh.vertices, mesh.triangles.subarray(3 * worst, 3 * worst + 3));
        scene.polyline('worst', corners, true, { color: fade(colors.highlight, 0.95), width: 3 });
      }
    };

    host.select('domain', 'domain', Object.entries(DOMAINS).map(([k, d]) => [k, d.label]), domain, (v) => {
      domain = v;
      loaded = null;
      update();
    });
    host.select('mesh', 'mesh', MESHES, kind, (v) => {
      kind = v;
      update();
    });
    host.slider('min-angle', 'angle bound (degrees)', 5, 33, 1, minAngle, (v) => {
      minAngle = v;
      if (kind !== 'poor') update();
    });
    host.slider('max-area', 'largest area', 100, 3000, 50, maxArea, (v) => {
      maxArea = v;
      if (kind === 'sized') update();
    });
    offerMesh(host, () => mesh);
    offerPslgFiles(host, (pslg) => {
      const before = loaded;
      loaded = pslg;
      try {
        update();
        return null;
      } catch (e) {
        loaded = before;
        update();
        return e instanceof Error ? e.message : String(e);
      }
    }, () => loaded);
    update();
    return { unmount: () => {} };
  },
};
