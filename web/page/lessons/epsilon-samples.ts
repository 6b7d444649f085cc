// Lesson "epsilon-samples": a slider for epsilon resamples the curve; every sample's disk of radius
// epsilon * lfs is drawn, and together they cover the curve.

import { palette, fade, type Sample } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { CurveState, curvePicker, drawCurve } from '../curves.js';

export const epsilonSamplesLesson: Lesson = {
  id: 'epsilon-samples',
  title: 'epsilon-samples',
  chapter: 'reconstruction',
  idea:
    'A sample S of a curve is an <b>&epsilon;-sample</b> if every curve point x has a sample within &epsilon;&middot;lfs(x): ' +
    'the disk of radius &epsilon; lfs(x) around x meets S. Small &epsilon; means dense, and dense exactly where the curve ' +
    'needs it: where lfs is small. Move the slider: the curve is resampled as sparsely as the definition allows, and the ' +
    'disks of radius &epsilon; lfs around the samples cover it. The page reports the &epsilon; the sample actually achieves.',

  mount(host: LessonHost) {
    const colors = palette();
    const state = new CurveState('rose');
    const picker = curvePicker(host, state);
    let eps = 0.3;
    let sample: Sample = state.features.sample(eps);
    let radii = state.features.at(sample.points);
    const scene = host.scene.order('disks', 'curve', 'samples');

    function update() {
      sample = state.features.sample(eps);
      radii = state.features.at(sample.points);
      host.setStat('samples', 'samples', sample.points.length / 2);
      host.setStat('achieved', 'achieved epsilon', state.features.samplingEpsilon(sample.points).toFixed(3));
      host.redraw();
    }
    state.onChange(update);

    host.onFrame = () => {
      drawCurve(host, state, picker, colors.ink);
      scene.clear('disks').clear('samples');
      const circles: number[] = [];
      for (let i = 0; i < radii.length; i++) circles.push(sample.points[2 * i], sample.points[2 * i + 1], eps * radii[i]);
      scene.circles('disks', circles, { color: fade(colors.circle, 0.8), width: 1.25 });
      scene.points('samples', sample.points, { color: colors.point, radius: 3.5 });
    };

    host.slider('epsilon', 'epsilon', 0.05, 1.5, 0.01, eps, (v) => {
      eps = v;
      update();
    });
    update();
    return { unmount: () => state.free() };
  },
};
