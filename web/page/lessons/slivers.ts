// Lesson "Slivers": four points on a small sphere, the fourth sliding towards the circle of the other
// three. The circumsphere stays the same (the radius-edge ratio stays small) while the tetrahedron
// goes flat (volume and smallest dihedral angle to zero). Then the slivers of a real Delaunay
// tetrahedralization of surface samples, in red.

import { delaunay3d, minDihedrals, palette, surfaceSamples, tetQuality, type View3d } from 'crustmesh';
import type { Lesson, LessonHost } from '../lesson.js';
import { Stage3d, viewControls } from '../stage3d.js';

type V = [number, number, number];

/** Shape measures of a tetrahedron (the package's, floating point, for display). */
export function tetShape(p: V[]): { volume: number; minDihedral: number; radiusEdge: number } {
  const q = tetQuality(p.flat(), [0, 1, 2, 3]);
  return { volume: Math.abs(q.totalVolume), minDihedral: q.minDihedral, radiusEdge: q.maxRadiusEdge };
}

/** The four points: three on the equator of the unit sphere, the fourth at latitude `lat` (degrees)
 * above the gap between two of them. At lat = 0 all four are cocircular. */
function fourPoints(lat: number): V[] {
  const t = (lat * Math.PI) / 180;
  const eq = (deg: number): V => [Math.cos((deg * Math.PI) / 180), Math.sin((deg * Math.PI) / 180), 0];
  return [eq(0), eq(100), eq(200), [Math.cos(t) * Math.cos(1.5 * Math.PI * 1.1), Math.cos(t) * Math.sin(1.5 * Math.PI * 1.1), Math.sin(t)]];
}

export const sliversLesson: Lesson = {
  id: 'slivers',
  title: 'Slivers',
  chapter: 'reconstruction',
  idea:
    'A <b>sliver</b> is a flat tetrahedron whose four vertices lie near a circle: its circumsphere is small, so its ' +
    '<b>radius-edge ratio</b> is good, yet its volume and its smallest <b>dihedral angle</b> are close to zero. Here the ' +
    'four points stay on one small sphere; move the fourth towards the circle of the other three. Delaunay ' +
    'tetrahedralizations of surface samples are full of slivers (samples are nearly cocircular on a smooth surface): ' +
    'their circumcentres lie near the surface, not near the medial axis, which is why 3D reconstruction uses only the ' +
    '<b>poles</b>. Turn on the sampled ellipsoid to see them, in red.',

  mount(host: LessonHost) {
    const colors = palette();
    const stage = new Stage3d(host);
    let lat = 40;
    let sampled = false;
    let threshold = 10;
    const samples = surfaceSamples({ kind: 'ellipsoid', a: 1.2, b: 0.9, c: 0.6 }, 500, 3);
    const del = delaunay3d(samples);

    function fill(view: View3d) {
      if (!sampled) {
        const p = fourPoints(lat);
        const flat = p.flat();
        const s = tetShape(p);
        view.tetrahedra(flat, [0, 1, 2, 3], { colors: [s.minDihedral < threshold ? colors.point : colors.accent], explode: 0 });
        view.points(flat, { color: colors.ink, radius: 5 });
        // The sphere the four points lie on, as a ring of dots on its equator and meridians.
        const ring: number[] = [];
        for (let i = 0; i < 120; i++) {
          const a = (i * Math.PI) / 60;
          ring.push(Math.cos(a), Math.sin(a), 0, Math.cos(a), 0, Math.sin(a), 0, Math.cos(a), Math.sin(a));
        }
        view.points(ring, { color: colors.muted, radius: 1.2 });
        host.setStat('volume', 'volume', s.volume.toFixed(4));
        host.setStat('min-dihedral', 'smallest dihedral angle (deg)', s.minDihedral.toFixed(1));
        host.setStat('radius-edge', 'radius-edge ratio', s.radiusEdge.toFixed(2));
        // The colour says it (vermillion or sky blue), and so does this, for readers who cannot tell.
        host.setStat('verdict', 'drawn as', s.minDihedral < threshold ? 'a sliver (vermillion)' : 'not a sliver (sky blue)');
      } else {
        const tets = del.tetrahedra;
        const list: number[] = [];
        let slivers = 0;
        const cols: number[] = [];
        const mins = minDihedrals(samples, tets);
        for (let t = 0; t < tets.length / 4; t++) {
          const sliver = mins[t] < threshold;
          if (sliver) slivers++;
          list.push(tets[4 * t], tets[4 * t + 1], tets[4 * t + 2], tets[4 * t + 3]);
          cols.push(sliver ? colors.point : 0);
        }
        view.tetrahedra(samples, list, { colors: cols, explode: 0.1 });
        view.points(samples, { color: colors.ink, radius: 1.5 });
        host.setStat('tetrahedra', 'tetrahedra', tets.length / 4);
        host.setStat('slivers', 'slivers (smallest dihedral below the threshold)', slivers);
      }
    }
    stage.onFill = fill;

    host.slider('latitude', 'fourth point latitude (deg)', -60, 60, 0.5, lat, (v) => {
      lat = v;
      stage.changed();
    });
    host.slider('threshold', 'sliver: dihedral below (deg)', 2, 30, 1, threshold, (v) => {
      threshold = v;
      stage.changed();
    });
    host.toggle('sampled', 'slivers of a sampled ellipsoid (500 samples)', sampled, (on) => {
      sampled = on;
      stage.changed(true);
    });
    viewControls(host, stage);
    stage.changed(true);
    return { unmount: () => stage.free() };
  },
};
