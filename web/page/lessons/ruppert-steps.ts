// Lesson "Ruppert, step by step": the library's Refiner driven one operation at a time. Each event
// (a segment split, a Steiner point inserted, a candidate rejected, a triangle skipped) is drawn on
// the mesh as it is after that step and told in words.

import { Refiner, circumcircle, palette, fade, type Mesh2D, type Pslg, type RefineEvent } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { Player } from '../player.js';
import { STEINER_BUDGET, angles, bracket, deg, drawMesh, minAngles, plainPslg, triangleCorners } from '../pslg.js';

const REASONS: Record<string, string> = {
  smallInputAngle: 'it sits at a small input angle, where refining would only start a cascade of splits',
  budget: 'the Steiner budget is spent',
  noPlace: 'its Steiner point has no place (rounding)',
};

export const ruppertStepsLesson: Lesson = {
  id: 'ruppert-steps',
  title: 'Ruppert, step by step',
  chapter: 'meshing',
  idea:
    '<b>Ruppert\'s Delaunay refinement.</b> Start from the constrained Delaunay triangulation of the PSLG, then ' +
    'repeat: (1) if a segment is <b>encroached</b> (a vertex inside its diametral circle), split it at its midpoint; ' +
    '(2) else take the worst <b>skinny</b> triangle (smallest angle below the bound &alpha;) and insert its ' +
    '<b>circumcentre</b> (or Ungor\'s <b>off-centre</b>, closer to the shortest edge); but if that point would ' +
    'encroach a segment, <b>reject</b> it and split the segment instead. Stop when no triangle is skinny. ' +
    'Step through it; skinny triangles are tinted.',

  mount(host: LessonHost) {
    const colors = palette();
    let pslg: Pslg = bracket();
    /** Whether `pslg` came from a file (then a link carries it). */
    let fromFile = false;
    let [minAngle, offCenters, speed] = [25, true, 4];
    let refiner: Refiner;
    let mesh: Mesh2D;
    let mins: Float64Array = new Float64Array(0);
    let event: RefineEvent | null = null;
    let [steps, insertions] = [0, 0];
    const player = new Player({ rate: () => speed, advance: (n) => advance(n), canPlay: () => !refiner.done, immediate: true });
    const scene = host.scene.order('fill', 'edges', 'segments', 'circle', 'shape', 'marks');

    function restart() {
      refiner?.free();
      refiner = new Refiner(pslg, { minAngle, offCenters, maxSteiner: STEINER_BUDGET });
      [steps, insertions, event] = [0, 0, null];
      refresh();
      host.message('The constrained Delaunay triangulation of the input: press step or play.');
    }

    /** Performs up to n operations (fewer at the end), then shows the mesh and the last event. */
    function advance(n: number) {
      for (let k = 0; k < n && !refiner.done; k++) {
        event = refiner.step();
        if (event.type === 'done') break;
        steps++;
        if (event.type === 'insertCircumcenter' || event.type === 'insertOffCenter') insertions++;
      }
      refresh();
      if (refiner.done) event = { type: 'done', complete: mesh.stats.complete };
      if (event) host.message(describe(event));
    }

    function refresh() {
      mesh = refiner.mesh();
      mins = minAngles(mesh.vertices, mesh.triangles);
      const s = mesh.stats;
      host.setStat('steps', 'steps', steps);
      host.setStat('steiner', 'Steiner points', s.steinerPoints);
      host.setStat('splits', 'segment splits', s.segmentSplits);
      host.setStat('insertions', 'points inserted in triangles', insertions);
      host.setStat('rejected', 'rejected', s.rejected);
      host.setStat('min-angle', 'smallest angle now', deg(s.minAngle));
      host.setStat('complete', 'complete', refiner.done ? String(s.complete) : 'not yet');
      host.redraw();
    }

    const point = (p: [number, number]) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`;
    const v = (i: number) => [mesh.vertices[2 * i], mesh.vertices[2 * i + 1]] as const;
    function smallest(t: [number, number, number]) {
      const [[ax, ay], [bx, by], [cx, cy]] = t.map(v);
      return Math.min(...angles(ax, ay, bx, by, cx, cy));
    }

    function describe(e: RefineEvent): string {
      const at = `Step ${steps}: `;
      switch (e.type) {
        case 'splitSegment':
          return `${at}segment ${e.segment.join('-')} is encroached (a vertex lies inside its diametral circle): split ` +
            `${e.shell ? 'on a concentric shell around its input corner' : 'at its midpoint'} ${point(e.point)}.`;
        case 'insertCircumcenter':
          return `${at}triangle ${e.triangle.join('-')} is skinny (smallest angle ${deg(smallest(e.triangle), 1)}° < ${minAngle}°): ` +
            `insert its circumcentre ${point(e.point)}, which lies inside no diametral circle.`;
        case 'insertOffCenter':
          return `${at}triangle ${e.triangle.join('-')} is skinny (smallest angle ${deg(smallest(e.triangle), 1)}° < ${minAngle}°): ` +
            `insert its off-centre ${point(e.point)}, on the bisector of the shortest edge, inside the circumcircle, ` +
            `where the new triangle on that edge has smallest angle ${minAngle}°.`;
        case 'rejectCandidate': {
          const pairs: string[] = [];
          for (let k = 0; k < e.encroached.length; k += 2) pairs.push(`${e.encroached[k]}-${e.encroached[k + 1]}`);
          return `${at}the Steiner point ${point(e.point)} of skinny triangle ${e.triangle.join('-')} would encroach ` +
            `segment${pairs.length === 1 ? '' : 's'} ${pairs.join(', ')}: rejected; the segment${pairs.length === 1 ? ' is' : 's are'} split instead.`;
        }
        case 'skipTriangle':
          return `${at}triangle ${e.triangle.join('-')} is skinny but left as it is: ${REASONS[e.reason] ?? e.reason}.`;
        case 'done':
          return e.complete
            ? `Done after ${steps} steps: no angle below ${minAngle}° (but at small input angles), ${mesh.stats.steinerPoints} Steiner points.`
            : `Stopped after ${steps} steps: the Steiner budget ran out.`;
      }
    }

    host.onFrame = () => {
      const tint = fade(colors.point, 0.4);
      drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, Array.from(mins, (a) => (a < minAngle ? tint : 0)));
      scene.clear('circle').clear('shape').clear('marks');
      const e = event;
      if (!e || e.type === 'done') return;
      if (e.type === 'splitSegment') {
        const [[ax, ay], [bx, by]] = e.segment.map(v);
        scene.circles('circle', [(ax + bx) / 2, (ay + by) / 2, Math.hypot(bx - ax, by - ay) / 2], { color: colors.circle, width: 2 });
        scene.segments('shape', [ax, ay, bx, by], [0, 1], { color: colors.highlight, width: 4 });
        scene.points('marks', e.point, { color: colors.highlight, radius: 5 });
        return;
      }
      const corners = triangleCorners(mesh.vertices, e.triangle);
      const c = circumcircle(corners[0], corners[1], corners[2], corners[3], corners[4], corners[5]);
      if (Number.isFinite(c.r)) scene.circles('circle', [c.x, c.y, c.r], { color: colors.circle, width: 1.5 });
      scene.polyline('shape', corners, true, { color: e.type === 'skipTriangle' ? colors.muted : colors.highlight, width: 3 });
      if (e.type === 'rejectCandidate') {
        const circles: number[] = [];
        for (let k = 0; k < e.encroached.length; k += 2) {
          const [[ax, ay], [bx, by]] = [v(e.encroached[k]), v(e.encroached[k + 1])];
          circles.push((ax + bx) / 2, (ay + by) / 2, Math.hypot(bx - ax, by - ay) / 2);
        }
        scene.circles('circle', circles, { color: colors.highlight, width: 2 });
        scene.segments('shape', mesh.vertices, e.encroached, { color: colors.highlight, width: 4 });
        scene.points('marks', e.point, { color: colors.muted, radius: 5 });
      } else if (e.type !== 'skipTriangle') {
        scene.points('marks', e.point, { color: colors.highlight, radius: 5 });
      }
    };

    player.attach(host.button('play', 'play', () => player.toggle()));
    host.button('step', 'step', () => {
      player.set(false);
      advance(1);
    });
    host.button('finish', 'to the end', () => {
      player.set(false);
      advance(Infinity);
    });
    host.button('restart', 'restart', () => {
      player.set(false);
      restart();
    });
    host.slider('speed', 'steps per second', 1, 60, 1, speed, (s) => {
      speed = s;
    });
    host.slider('min-angle', 'angle bound (degrees)', 10, 33, 1, minAngle, (a) => {
      minAngle = a;
      player.set(false);
      restart();
    });
    host.toggle('off-centers', 'off-centres', offCenters, (on) => {
      offCenters = on;
      player.set(false);
      restart();
    });
    /** Refines another PSLG (from a file or a link); the library's message if it is not one. */
    function usePslg(next: Pslg, name: string): boolean {
      const before = pslg;
      pslg = next;
      try {
        player.set(false);
        restart();
        host.message(`${name}: ${pslg.vertices.length / 2} vertices, ${pslg.segments.length / 2} segments; its constrained Delaunay triangulation: press step or play.`);
        return true;
      } catch (e) {
        pslg = before;
        restart();
        host.message(`${name}: this PSLG cannot be meshed: ${e instanceof Error ? e.message : String(e)}`);
        return false;
      }
    }
    host.offer({
      accepts: ['pslg'],
      load(data, name) {
        if (data.kind === 'pslg' && usePslg(data.pslg, name)) fromFile = true;
      },
      mesh: () => ({ dimension: 2, vertices: mesh.vertices, triangles: mesh.triangles, segments: mesh.segments, holes: pslg.holes ?? [] }),
      // The steps taken, and the PSLG when it is not the built-in one.
      getState: () => ({
        steps,
        ...(fromFile ? { pslg: { vertices: Array.from(pslg.vertices), segments: Array.from(pslg.segments), holes: Array.from(pslg.holes ?? []), regions: Array.from(pslg.regions ?? []) } } : {}),
      }),
      setState(state) {
        const st = (state ?? {}) as { steps?: unknown; pslg?: unknown };
        if (st.pslg !== undefined) {
          const next = plainPslg(st.pslg);
          if (!next) {
            host.message('the link\u2019s PSLG is not lists of numbers');
            return;
          }
          if (!usePslg(next, 'the link\u2019s PSLG')) return;
          fromFile = true;
        }
        const n = typeof st.steps === 'number' && Number.isInteger(st.steps) && st.steps >= 0 ? st.steps : 0;
        player.set(false);
        restart();
        if (n > 0) advance(n);
      },
    });
    restart();
    return {
      unmount: () => {
        player.stop();
        refiner.free();
      },
    };
  },
};
