// Lesson "Refine, smooth, repeat": Delaunay refinement alternating with smoothing (optimize). The
// final mesh is drawn on the left; the angle histogram after each phase is replayed on the right,
// phase by phase (a slider or play), with the bound and the phase's extreme angles marked. The
// alternation runs in the page's worker (host.compute); the histograms are drawn here.

import { palette, fade, type Mesh2D, type OptimizePhases } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { Player } from '../player.js';
import { STEINER_BUDGET, angleColors, offerMesh, deg, drawMesh, minAngles } from '../pslg.js';
import { SMOOTH_DOMAINS, drawHistogram, fitPslg, regroup, type Box } from '../quality.js';

const MESH_BOX: Box = { x: 10, y: 20, w: 540, h: 560 };
const HIST_BOX: Box = { x: 590, y: 170, w: 290, h: 260 };
/** Phases shown per second when playing. */
const SPEED = 3;

export const refineSmoothLesson: Lesson = {
  id: 'refine-smooth',
  title: 'Refine, smooth, repeat',
  chapter: 'meshing',
  idea:
    'Delaunay refinement guarantees the <b>smallest</b> angle but leaves many triangles just above the bound and ' +
    'some large angles; <b>smoothing</b> (Lloyd or ODT) moves the vertices to even the triangles out but promises ' +
    'nothing about the bound: a smoothing step can create a skinny triangle or one too large. So alternate: ' +
    '<b>refine</b>, a few <b>smoothing</b> iterations, refine again where a bound broke, until a round adds no ' +
    'point. Right: the histogram of all angles (5&deg; bars, ticks every 30&deg;, the long one at 60&deg;; the ' +
    'vermilion line is the bound, the grey ones the phase\'s smallest and largest angle; blue bars after a ' +
    'refinement, green after a smoothing step, the grey ones behind are the first phase\'s). Step through the phases: the angles gather towards 60&deg;, and every refinement phase ' +
    'ends with no angle below the bound. Left: the final mesh, coloured by smallest angle.',

  mount(host: LessonHost) {
    const colors = palette();
    let [domain, smoothing, minAngle, steps, guard] = ['plate', 'lloyd' as 'lloyd' | 'odt', 28, 5, false];
    let mesh: Mesh2D | null = null;
    let phases: OptimizePhases | null = null;
    let mins: Float64Array = new Float64Array(0);
    let [phase, scale] = [0, 1];
    const player = new Player({ rate: () => SPEED, advance: (n) => show(phase + n), canPlay: () => phases !== null && phase < phases.kind.length - 1 });
    const scene = host.scene.order('fill', 'edges', 'segments', 'hist-first', 'hist', 'hist-marks');

    /** Optimizes in the worker; then shows phase 0, and plays the phases if `play`. */
    function run(play = false) {
      const pslg = fitPslg(SMOOTH_DOMAINS[domain].pslg(), MESH_BOX, 10);
      const options = {
        refine: { minAngle, maxArea: 1800, maxSteiner: STEINER_BUDGET },
        smoothing,
        steps,
        rounds: 4,
        smooth: { keepAngleRange: guard },
      };
      // The bound the numbers are compared with is the one of this run.
      const [bound, smoother] = [minAngle, smoothing];
      host.compute('optimize', { pslg, options }, (out) => {
        received(out, out.phases, bound, smoother);
        if (play) player.set(true);
      }, { label: 'refine and smooth' });
    }

    /** The angle bound and the smoother of the run shown (the controls may have moved on). */
    let [shownBound, shownSmoother] = [minAngle, smoothing];
    function received(m: Mesh2D, p: OptimizePhases, bound: number, smoother: 'lloyd' | 'odt') {
      [mesh, phases, shownBound, shownSmoother] = [m, p, bound, smoother];
      mins = minAngles(mesh.vertices, mesh.triangles);
      // One scale for every phase: the tallest bar of any of them fills the box.
      scale = 1e-9;
      for (let k = 0; k < phases.kind.length; k++) {
        const bins = regroup(phases.angleHistograms.subarray(180 * k, 180 * k + 180), 5);
        const total = bins.reduce((a, b) => a + b, 0) || 1;
        scale = Math.max(scale, ...bins.map((b) => b / total));
      }
      phaseSlider.max = String(phases.kind.length - 1);
      host.setStat('phases', 'phases', phases.kind.length);
      host.setStat('final-vertices', 'final vertices', mesh.vertices.length / 2);
      show(0);
    }

    function show(k: number) {
      if (!phases) return;
      phase = Math.max(0, Math.min(phases.kind.length - 1, k));
      phaseSlider.value = String(phase);
      const shown = host.controls.querySelector<HTMLOutputElement>('#phase-value');
      if (shown) shown.value = String(phase);
      const kind = phases.kind[phase];
      host.setStat('phase', 'phase', phase);
      host.setStat('kind', 'kind', kind);
      host.setStat('round', 'round', phases.round[phase]);
      host.setStat('min-angle', 'smallest angle', deg(phases.minAngle[phase]));
      host.setStat('max-angle', 'largest angle', deg(phases.maxAngle[phase]));
      host.setStat('vertices', 'vertices', phases.vertices[phase]);
      host.setStat('triangles', 'triangles', phases.triangles[phase]);
      const final = phase === phases.kind.length - 1;
      host.message(
        kind === 'refine'
          ? `Phase ${phase}: refinement${phase === 0 ? ' of the input' : ''}, every angle at least ${shownBound}\u00b0 again${final ? '; no point was added, so the alternation stops' : ''}.`
          : `Phase ${phase}: one ${shownSmoother === 'lloyd' ? 'Lloyd' : 'ODT'} iteration of round ${phases.round[phase]}; ` +
            (phases.minAngle[phase] < shownBound
              ? `the smallest angle fell below the bound (${deg(phases.minAngle[phase], 1)}\u00b0): the next refinement repairs it.`
              : 'the smallest angle is still above the bound.'),
      );
      host.redraw();
    }

    host.onFrame = () => {
      if (!mesh || !phases) return;
      drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, angleColors(mins, 0.7));
      scene.clear('hist-first').clear('hist').clear('hist-marks');
      const first = phases.angleHistograms.subarray(0, 180);
      drawHistogram(scene, 'hist-first', first, HIST_BOX, { scale, fill: fade(colors.muted, 0.25) });
      const h = phases.angleHistograms.subarray(180 * phase, 180 * phase + 180);
      drawHistogram(scene, 'hist', h, HIST_BOX, {
        scale,
        fill: fade(phases.kind[phase] === 'refine' ? colors.edge : colors.voronoi, 0.75),
        marks: [
          { angle: shownBound, color: colors.point },
          { angle: phases.minAngle[phase], color: colors.muted },
          { angle: phases.maxAngle[phase], color: colors.muted },
        ],
      });
    };

    const rerun = () => {
      player.set(false);
      run();
    };
    host.select('domain', 'domain', Object.entries(SMOOTH_DOMAINS).map(([k, d]) => [k, d.label]), domain, (v) => {
      domain = v;
      rerun();
    });
    host.select('smoother', 'smoothing', [['lloyd', 'Lloyd (centroidal Voronoi)'], ['odt', 'ODT (optimal Delaunay)']], smoothing, (v) => {
      smoothing = v as 'lloyd' | 'odt';
      rerun();
    });
    host.slider('min-angle', 'angle bound (degrees)', 20, 33, 1, minAngle, (v) => {
      minAngle = v;
      rerun();
    });
    host.slider('steps', 'smoothing iterations per round', 1, 15, 1, steps, (v) => {
      steps = v;
      rerun();
    });
    host.toggle('guard', 'angle guard (smoothing never widens the angle range)', guard, (on) => {
      guard = on;
      rerun();
    });
    host.button('run', 'run', () => {
      // From the first phase at once; the new run plays when the worker has it.
      player.set(false);
      show(0);
      run(true);
    });
    player.attach(
      host.button('play', 'play', () => {
        if (!phases) return;
        if (!player.playing && phase >= phases.kind.length - 1) show(0);
        player.toggle();
      }),
    );
    const phaseSlider = host.slider('phase', 'phase', 0, 1, 1, 0, (v) => {
      player.set(false);
      show(v);
    });
    offerMesh(host, () => mesh && ({ ...mesh, holes: fitPslg(SMOOTH_DOMAINS[domain].pslg(), MESH_BOX, 10).holes }));
    run();
    return {
      unmount: () => {
        player.stop();
      },
    };
  },
};
