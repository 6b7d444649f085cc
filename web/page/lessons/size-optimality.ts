// Lesson "Size optimality" (curriculum idea 25): Ruppert's output has O(integral of 1 / lfs^2)
// vertices. Two families of domains whose integral grows (a channel that narrows, the course's
// domains), each refined at the chosen angle bound: a log-log plot of the vertex count against the
// integral (computed by quadrature on a fine lfs-graded mesh), whose points stay between two lines
// of slope 1; and on the domain shown, the closest pair relative to lfs against lfs / (C_S + 1).

import { palette, fade, type Mesh2D, type Pslg, type Scene } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { PslgBuilder, PslgFeatures, angleColors, circlePoints, deg, drawMesh, minAngles, plate, slottedPlate, smallFeatures } from '../pslg.js';
import { fitPslg, type Box } from '../quality.js';
import { closestPair, drawClosestPair, lfsIntegral, proofConstants, ruppertMesh, type ClosestPair } from './ruppert-constants.js';

/** Two chambers joined by a channel of width w (all input angles 90 or 270 degrees). */
function channel(w: number): Pslg {
  const [a, b] = [300 - w / 2, 300 + w / 2];
  return new PslgBuilder().ring([100, 100, 350, 100, 350, a, 550, a, 550, 100, 800, 100, 800, 500, 550, 500, 550, b, 350, b, 350, 500, 100, 500]).build();
}

/** The course's domains whose input angles are at least 90 degrees. */
function courseDomains(): { label: string; pslg: () => Pslg }[] {
  return [
    { label: 'square', pslg: () => new PslgBuilder().ring([100, 100, 800, 100, 800, 500, 100, 500]).build() },
    { label: 'L-shape', pslg: () => new PslgBuilder().ring([150, 60, 450, 60, 450, 300, 750, 300, 750, 540, 150, 540]).build() },
    { label: 'plate with a slot', pslg: slottedPlate },
    { label: 'plate with holes', pslg: () => plate() },
    { label: 'annulus', pslg: () => new PslgBuilder().ring(circlePoints(450, 300, 260, 48)).ring(circlePoints(450, 300, 90, 20)).hole(450, 300).build() },
    { label: 'small features in a square', pslg: smallFeatures },
    { label: 'two chambers, a channel 8 wide', pslg: () => channel(8) },
  ];
}

interface Family {
  label: string;
  members: { label: string; pslg: () => Pslg }[];
}

interface Member {
  label: string;
  pslg: Pslg;
  features: PslgFeatures;
  integral: number;
  /** Vertex counts of the reference series, one per REFERENCE bound. */
  reference: number[];
}

const FAMILIES: Record<string, Family> = {
  channel: {
    label: 'a channel that narrows',
    members: [64, 32, 16, 8, 4, 2].map((w) => ({ label: `channel ${w} wide (of 700)`, pslg: () => channel(w) })),
  },
  domains: {
    label: 'the course\'s domains',
    members: courseDomains(),
  },
};

const MESH_BOX: Box = { x: 10, y: 20, w: 470, h: 560 };
const PLOT: Box = { x: 540, y: 60, w: 330, h: 460 };
/** The angle bounds of the faint reference series. */
const REFERENCE = [10, 20, 30];
/** The plot's vertical range: log10 of the vertex count. */
const [LOG_N_MIN, LOG_N_MAX] = [0.5, 3.5];

export const sizeOptimalityLesson: Lesson = {
  id: 'size-optimality',
  title: 'Size optimality',
  chapter: 'meshing',
  idea:
    'Since no two output vertices are closer than lfs(p) / (C<sub>S</sub> + 1), the disks of radius ' +
    'r = lfs(p) / (2 (C<sub>S</sub> + 1)) around them are <b>disjoint</b>; on each, lfs(x) &le; lfs(p) + r (lfs is ' +
    '1-Lipschitz), so each disk holds at least &pi; / (2 C<sub>S</sub> + 3)&sup2; of &int; 1 / lfs&sup2;. Hence ' +
    '<b>#vertices &le; (2 C<sub>S</sub> + 3)&sup2; / &pi; &middot; &int; 1 / lfs&sup2;(x) dx</b> (disks at the boundary, ' +
    'partly outside, cost a constant factor more), and a mesh with angles bounded below cannot do with much fewer: ' +
    'Ruppert\'s output is <b>size-optimal up to a constant</b>. Right: vertex count N against the integral I for a ' +
    'family of domains whose integral grows, log-log (ticks at the powers of ten), at &alpha; = 10, 20, 30&deg; (faint: ' +
    'blue, green, orange) and at the chosen &alpha; (vermilion; the domain shown in purple): the points stay between ' +
    'two lines N = c I of slope 1 (grey). Left: the domain shown, its closest pair relative to lfs (purple), lfs(p) ' +
    '(green circle) and the empty disk lfs(p) / (C<sub>S</sub> + 1) (vermilion).',

  mount(host: LessonHost) {
    const colors = palette();
    let [familyName, shown, alpha] = ['channel', 3, 20];
    const cache = new Map<string, Member[]>();
    let members: Member[] = [];
    let counts: number[] = [];
    let mesh: Mesh2D;
    let fills: number[] = [];
    let pair: ClosestPair;
    let cs: number | null = null;
    let [ratioMin, ratioMax] = [0, 0];
    let xRange: [number, number] = [0, 1];
    let integralSpread = 1;
    const scene = host.scene.order('fill', 'edges', 'segments', 'pair', 'axes', 'lines', 'reference', 'series', 'current');

    function setFamily() {
      let list = cache.get(familyName);
      if (!list) {
        list = FAMILIES[familyName].members.map((m) => {
          const pslg = fitPslg(m.pslg(), MESH_BOX, 10);
          const features = new PslgFeatures(pslg);
          return { label: m.label, pslg, features, integral: lfsIntegral(pslg, features), reference: REFERENCE.map((a) => ruppertMesh(pslg, a).vertices.length / 2) };
        });
        // In the order of their integrals, as the plot reads.
        list.sort((a, b) => a.integral - b.integral);
        cache.set(familyName, list);
      }
      members = list;
      shown = Math.min(shown, members.length - 1);
      memberSlider.max = String(members.length - 1);
      memberSlider.value = String(shown);
      const out = host.controls.querySelector<HTMLOutputElement>('#member-value');
      if (out) out.value = String(shown);
      const logs = members.map((m) => Math.log10(m.integral));
      xRange = [Math.floor(Math.min(...logs) * 2) / 2, Math.ceil(Math.max(...logs) * 2) / 2];
      integralSpread = Math.max(...members.map((m) => m.integral)) / Math.min(...members.map((m) => m.integral));
      host.setStat('integral-spread', 'largest / smallest integral', integralSpread.toFixed(1));
    }

    function update() {
      const c = proofConstants(alpha);
      cs = c ? c.cs : null;
      const meshes = members.map((m) => ruppertMesh(m.pslg, alpha));
      counts = meshes.map((m) => m.vertices.length / 2);
      const ratios = counts.map((n, k) => n / members[k].integral);
      [ratioMin, ratioMax] = [Math.min(...ratios), Math.max(...ratios)];
      mesh = meshes[shown];
      fills = angleColors(minAngles(mesh.vertices, mesh.triangles), 0.35);
      const m = members[shown];
      pair = closestPair(mesh.vertices, m.features);
      host.setStat('domain', 'domain', m.label);
      host.setStat('vertices', 'vertices N', counts[shown]);
      host.setStat('integral', 'integral I of 1 / lfs²', m.integral.toFixed(1));
      host.setStat('ratio', 'N / I', ratios[shown].toFixed(3));
      host.setStat('ratio-min', 'N / I, smallest in the family', ratioMin.toFixed(3));
      host.setStat('ratio-max', 'largest', ratioMax.toFixed(3));
      host.setStat('ratio-spread', 'largest / smallest N / I', (ratioMax / ratioMin).toFixed(2));
      host.setStat('min-angle', 'smallest angle', deg(mesh.stats.minAngle));
      host.setStat('closest', 'closest vertex / lfs, smallest', pair.ratio.toFixed(4));
      host.setStat('bound', '1 / (C_S + 1)', cs !== null ? (1 / (cs + 1)).toFixed(4) : 'none (α ≥ 20.7°)');
      host.setStat('holds', 'no two vertices closer than lfs / (C_S + 1)', cs !== null ? (pair.ratio >= 1 / (cs + 1) ? 'yes' : 'no') : 'no bound');
      host.setStat('proof-constant', 'the proof\'s N / I bound (2 C_S + 3)² / π', cs !== null ? ((2 * cs + 3) ** 2 / Math.PI).toFixed(0) : 'none');
      host.message(
        `While I grows ${integralSpread.toFixed(1)} times across the family, N / I stays between ` +
          `${ratioMin.toFixed(2)} and ${ratioMax.toFixed(2)} at α = ${alpha}°: N grows like the integral` +
          (cs !== null ? `, far below the proof's constant ${((2 * cs + 3) ** 2 / Math.PI).toFixed(0)}.` : '; above 20.7° the proof gives no constant, yet the ratio stays bounded.'),
      );
      host.redraw();
    }

    const px = (logI: number) => PLOT.x + (PLOT.w * (logI - xRange[0])) / (xRange[1] - xRange[0] || 1);
    const py = (logN: number) => PLOT.y + PLOT.h * (1 - (Math.min(LOG_N_MAX, Math.max(LOG_N_MIN, logN)) - LOG_N_MIN) / (LOG_N_MAX - LOG_N_MIN));
    const at = (integral: number, n: number) => [px(Math.log10(integral)), py(Math.log10(n))];

    function drawAxes(s: Scene) {
      const [x0, y0, x1, y1] = [PLOT.x, PLOT.y + PLOT.h, PLOT.x + PLOT.w, PLOT.y];
      const pts: number[] = [x0, y0, x1, y0, x0, y0, x0, y1];
      const grid: number[] = [];
      for (let e = Math.ceil(xRange[0]); e <= xRange[1]; e++) {
        pts.push(px(e), y0, px(e), y0 + 10);
        grid.push(px(e), y0, px(e), y1);
        for (let k = 2; k < 10; k++) if (e + Math.log10(k) <= xRange[1]) pts.push(px(e + Math.log10(k)), y0, px(e + Math.log10(k)), y0 + 4);
      }
      for (let e = Math.ceil(LOG_N_MIN); e <= LOG_N_MAX; e++) {
        pts.push(x0, py(e), x0 - 10, py(e));
        grid.push(x0, py(e), x1, py(e));
        for (let k = 2; k < 10; k++) if (e + Math.log10(k) <= LOG_N_MAX) pts.push(x0, py(e + Math.log10(k)), x0 - 4, py(e + Math.log10(k)));
      }
      const pairs = (c: number[]) => Array.from({ length: c.length / 2 }, (_, i) => i);
      s.segments('axes', grid, pairs(grid), { color: fade(colors.muted, 0.4), width: 0.75 });
      s.segments('axes', pts, pairs(pts), { color: colors.ink, width: 1 });
    }

    host.onFrame = () => {
      drawMesh(scene, { fill: 'fill', edges: 'edges', segments: 'segments' }, mesh, fills);
      drawClosestPair(scene, 'pair', mesh.vertices, pair, cs);
      for (const l of ['axes', 'lines', 'reference', 'series', 'current']) scene.clear(l);
      drawAxes(scene);
      // The two lines N = c I of slope 1 that bound the chosen series, across the plot.
      const lines: number[] = [];
      for (const r of [ratioMin, ratioMax]) {
        const [a, b] = [xRange[0], xRange[1]];
        lines.push(px(a), py(a + Math.log10(r)), px(b), py(b + Math.log10(r)));
      }
      scene.segments('lines', lines, [0, 1, 2, 3], { color: colors.muted, width: 1.5 });
      const seriesColors = [colors.edge, colors.voronoi, colors.circle];
      REFERENCE.forEach((_, k) => {
        const pts = members.flatMap((m) => at(m.integral, m.reference[k]));
        scene.polyline('reference', pts, false, { color: fade(seriesColors[k], 0.45), width: 1.5 });
        scene.points('reference', pts, { color: fade(seriesColors[k], 0.6), radius: 3 });
      });
      const pts = members.flatMap((m, k) => at(m.integral, counts[k]));
      scene.polyline('series', pts, false, { color: colors.point, width: 2.5 });
      scene.points('series', pts, { color: colors.point, radius: 4.5 });
      scene.points('current', at(members[shown].integral, counts[shown]), { color: colors.highlight, radius: 7 });
    };

    host.select('family', 'family of domains', Object.entries(FAMILIES).map(([k, f]) => [k, f.label]), familyName, (v) => {
      familyName = v;
      setFamily();
      update();
    });
    const memberSlider = host.slider('member', 'domain shown (larger integral →)', 0, 5, 1, shown, (v) => {
      shown = v;
      update();
    });
    host.slider('alpha', 'angle bound α (degrees)', 5, 33, 1, alpha, (v) => {
      alpha = v;
      update();
    });
    setFamily();
    update();
    return { unmount: () => {} };
  },
};
