// Lesson "Off-centres against circumcentres": one PSLG refined twice at the same angle bound, with
// Ungor's off-centres (left) and with circumcentres (right); the Steiner points are counted.

import { refine, palette, type Mesh2D, type Pslg } from 'crustmesh';
import { WORLD_WIDTH, type Lesson, type LessonHost } from '../lesson.js';
import { PslgBuilder, STEINER_BUDGET, angleColors, circlePoints, deg, drawMesh, minAngles } from '../pslg.js';

/** A square with small features in open space (a tiny hole, a short crack, two close points), where
 * the mesh must grade from small to large elements: there the choice of Steiner point matters. */
function smallFeatures(dx: number): Pslg {
  const b = new PslgBuilder()
    .ring([20 + dx, 20, 430 + dx, 20, 430 + dx, 580, 20 + dx, 580])
    .ring(circlePoints(150 + dx, 190, 8, 8))
    .hole(150 + dx, 190)
    .chain([300 + dx, 400, 312 + dx, 405]);
  b.vertices.push(110 + dx, 460, 116 + dx, 466);
  return b.build();
}

export const offCentersLesson: Lesson = {
  id: 'off-centers',
  title: 'Off-centres against circumcentres',
  chapter: 'meshing',
  idea:
    'The circumcentre of a skinny triangle is often farther from its shortest edge pq than it needs to be. ' +
    'Ungor\'s <b>off-centre</b> is the point on the bisector of pq where the triangle it makes with pq has smallest ' +
    'angle exactly &alpha;; it is inserted instead of the circumcentre when it is closer to pq. Same guarantees ' +
    '(angles, termination, size optimality), but each new triangle is just good enough, not more: in practice ' +
    'about 30 to 40 % fewer Steiner points, most where the mesh grades from small features to open space. ' +
    'Left: off-centres; right: circumcentres; the same bound.',

  mount(host: LessonHost) {
    let minAngle = 30;
    let meshes: Mesh2D[] = [];
    let fills: number[][] = [];
    const scene = host.scene.order('fill', 'edges', 'segments', 'fill2', 'edges2', 'segments2', 'divider');

    function update() {
      const half = WORLD_WIDTH / 2;
      meshes = [true, false].map((offCenters, k) => refine(smallFeatures(k * half), { minAngle, offCenters, maxSteiner: STEINER_BUDGET }));
      fills = meshes.map((m) => angleColors(minAngles(m.vertices, m.triangles)));
      const [off, circ] = meshes.map((m) => m.stats.steinerPoints);
      host.setStat('steiner-off', 'Steiner points with off-centres', off);
      host.setStat('steiner-circ', 'with circumcentres', circ);
      host.setStat('saving', 'saving (%)', ((100 * (circ - off)) / circ).toFixed(1));
      host.setStat('min-off', 'smallest angle (off-centres)', deg(meshes[0].stats.minAngle));
      host.setStat('min-circ', 'smallest angle (circumcentres)', deg(meshes[1].stats.minAngle));
      host.redraw();
    }

    host.onFrame = () => {
      drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, meshes[0], fills[0]);
      drawMesh(scene, { fill: 'fill2', edges: 'edges2', segments: 'segments2' }, meshes[1], fills[1]);
      scene.clear('divider').segments('divider', [WORLD_WIDTH / 2, 0, WORLD_WIDTH / 2, 600], [0, 1], { color: palette().muted, width: 1 });
    };

    host.slider('min-angle', 'angle bound (degrees)', 20, 33, 1, minAngle, (a) => {
      minAngle = a;
      update();
    });
    update();
    return { unmount: () => {} };
  },
};
