// Lesson "Small input angles": a wedge of adjustable apex angle, closed by an arc, refined. Near a
// small apex, midpoint splits of the two sides would encroach each other for ever; the library
// splits there on concentric shells (power-of-two distances from the apex) and leaves the few
// skinny triangles between the sides alone, reporting them in stats.unfixed.

import { refine, palette, fade, type Mesh2D, type Pslg } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { PslgBuilder, STEINER_BUDGET, offerMesh, angleColors, circlePoints, deg, meshEdges, minAngles } from '../pslg.js';

const APEX: [number, number] = [60, 300];
/** A split point on a side lies on a shell when log2 of its distance from the apex is this close to
 * an integer (the library places it at a power of two; the distance measured back rounds). */
const SHELL_LOG2_TOLERANCE = 1e-9;

/** The wedge: two sides from the apex at +-angle/2, closed by an arc centred at the apex. */
function wedge(angle: number): { pslg: Pslg; length: number } {
  const a = (angle * Math.PI) / 180;
  const length = Math.min(800, 285 / Math.sin(a / 2));
  const arc = circlePoints(APEX[0], APEX[1], length, Math.max(1, Math.ceil(angle / 4)), -a / 2, a / 2, false);
  return { pslg: new PslgBuilder().ring([...APEX, ...arc]).build(), length };
}

export const smallAnglesLesson: Lesson = {
  id: 'small-angles',
  title: 'Small input angles',
  chapter: 'meshing',
  idea:
    'Ruppert\'s guarantee assumes input angles of at least 90&deg; (60&deg; in practice). Where two segments meet ' +
    'at a <b>small angle</b>, a midpoint split of one side puts a vertex inside the diametral circle of the other, ' +
    'whose split encroaches the first again: the splits cascade for ever. The cure: split the sides next to the ' +
    'apex at <b>power-of-two distances</b> from it, so that split points on both sides lie on the same ' +
    '<b>concentric shells</b>, and do not try to fix a skinny triangle whose shortest edge joins two such points ' +
    '(Miller, Pav and Walkington): it is reported as <b>unfixed</b>. Every other triangle meets the bound, and the ' +
    'refinement ends. Narrow the wedge; zoom into the apex.',

  mount(host: LessonHost) {
    const colors = palette();
    let [angle, minAngle, zoom] = [10, 30, 1];
    let mesh: Mesh2D;
    let fills: number[] = [];
    let shells: number[] = [];
    let inputs = 0;
    const scene = host.scene.order('fill', 'edges', 'shells', 'segments', 'splits');

    function update() {
      const { pslg } = wedge(angle);
      mesh = refine(pslg, { minAngle, maxSteiner: STEINER_BUDGET });
      inputs = pslg.vertices.length / 2;
      const mins = minAngles(mesh.vertices, mesh.triangles);
      const unfixed = new Set(mesh.stats.unfixed);
      fills = angleColors(mins);
      let rest = Infinity;
      mins.forEach((m, t) => {
        if (unfixed.has(t)) fills[t] = fade(colors.highlight, 0.9);
        else rest = Math.min(rest, m);
      });
      // Shells: distances from the apex of split points on the two sides that are powers of two.
      // The split points on the sides: the ends of the mesh segments on input segment 0 (apex to
      // arc) and on the last one (arc to apex), as the library reports them.
      const radii = new Set<number>();
      const v = mesh.vertices;
      const last = pslg.segments.length / 2 - 1;
      const onSides = new Set<number>();
      mesh.segmentSources?.forEach((source, s) => {
        if (source === 0 || source === last) onSides.add(mesh.segments[2 * s]).add(mesh.segments[2 * s + 1]);
      });
      for (let i = inputs; i < v.length / 2; i++) {
        if (!onSides.has(i)) continue;
        const d = Math.hypot(v[2 * i] - APEX[0], v[2 * i + 1] - APEX[1]);
        if (Math.abs(Math.log2(d) - Math.round(Math.log2(d))) < SHELL_LOG2_TOLERANCE) radii.add(d);
      }
      shells = [...radii].sort((a, b) => a - b);
      host.setStat('apex', 'apex angle', `${angle}°`);
      host.setStat('steiner', 'Steiner points', mesh.stats.steinerPoints);
      host.setStat('unfixed', 'unfixed triangles', mesh.stats.unfixed.length);
      host.setStat('complete', 'complete', String(mesh.stats.complete));
      host.setStat('min-angle-rest', 'smallest angle elsewhere', deg(rest));
      host.setStat('shells', 'shells', shells.length);
      host.redraw();
    }

    /** The world magnified `zoom` times about the apex. */
    const magnify = (coords: ArrayLike<number>) => Array.from(coords, (c, i) => APEX[i % 2] + (c - APEX[i % 2]) * zoom);

    host.onFrame = () => {
      for (const l of ['fill', 'edges', 'shells', 'segments', 'splits']) scene.clear(l);
      const v = magnify(mesh.vertices);
      scene.triangles('fill', v, mesh.triangles, fills);
      scene.segments('edges', v, meshEdges(mesh.triangles), { color: fade(colors.ink, 0.5), width: 0.75 });
      scene.circles('shells', shells.flatMap((r) => [APEX[0], APEX[1], r * zoom]), { color: fade(colors.voronoi, 0.7), width: 1 });
      scene.segments('segments', v, mesh.segments, { color: colors.ink, width: 2 });
      scene.points('splits', v.slice(2 * inputs), { color: colors.point, radius: 2.5 });
    };

    host.slider('apex-angle', 'apex angle (degrees)', 1, 90, 1, angle, (a) => {
      angle = a;
      update();
    });
    host.select('min-angle', 'angle bound', [['20', '20°'], ['30', '30°']], String(minAngle), (a) => {
      minAngle = Number(a);
      update();
    });
    host.select('zoom', 'zoom into the apex', [['1', '×1'], ['4', '×4'], ['16', '×16'], ['64', '×64']], '1', (z) => {
      zoom = Number(z);
      host.redraw();
    });
    offerMesh(host, () => mesh);
    update();
    return { unmount: () => {} };
  },
};
