// Lesson "Where the points come from" (curriculum idea 1): sensors give unstructured point sets,
// and a 3D problem can be studied in 2D sections. A synthetic 3D sample (the library's
// surfaceSamples, deformed and with simulated noise for each application) drawn in a small turning
// view; a horizontal plane at a chosen height; the points within a thin slab around it projected
// onto the plane, and the 2D crust of those points reconstructing the section curve(s).

import { crust, fade, palette, surfaceSamples, type CrustResult } from 'crustmesh';
import { type Lesson, type LessonHost } from '../lesson.js';
import { random } from '../random.js';

/** A synthetic shape: its samples (x, y, z; built once), its height range and, where it is known
 * in closed form, the number of curves a horizontal plane at height z cuts it in. */
interface Application {
  label: string;
  text: string;
  samples: () => Float64Array;
  zMax: number;
  sections: ((z: number) => number) | null;
}

/** Moves every point by a random vector of about `sigma` per coordinate (sum of uniforms). */
function noisy(coords: Float64Array, sigma: number, seed: number): Float64Array {
  if (sigma === 0) return coords;
  const next = random(seed);
  const g = () => (next() + next() + next() + next() - 2) * Math.sqrt(3);
  return Float64Array.from(coords, (c) => c + sigma * g());
}

/** The unit sphere's samples mapped point by point. */
function mapped(n: number, seed: number, f: (x: number, y: number, z: number) => [number, number, number]): Float64Array {
  const s = surfaceSamples({ kind: 'sphere', radius: 1 }, n, seed);
  const out = new Float64Array(s.length);
  for (let i = 0; i < s.length; i += 3) out.set(f(s[i], s[i + 1], s[i + 2]), i);
  return out;
}

/** A turned vase with eight flutes: the sphere stretched along z, its radius varying with height. */
function vase(): Float64Array {
  return mapped(3500, 21, (x, y, z) => {
    const r = (0.55 + 0.22 * Math.sin(2.4 * z + 0.5)) * (1 + 0.05 * Math.cos(8 * Math.atan2(y, x)));
    return [x * r, y * r, 1.3 * z];
  });
}

/** A lumpy, flattened body: the sphere pushed in and out. */
function lumpy(): Float64Array {
  return mapped(3500, 22, (x, y, z) => {
    const r = 1 + 0.18 * Math.sin(3 * x + 1) * Math.sin(2 * y) + 0.12 * Math.cos(3 * z);
    return [1.2 * x * r, 0.9 * y * r, 0.6 * z * r];
  });
}

const TORUS = { kind: 'torus', major: 1, minor: 0.4 } as const;
const ORGAN = { kind: 'ellipsoid', a: 1.2, b: 0.8, c: 0.6 } as const;
const torusSections = (z: number) => (Math.abs(z) < TORUS.minor ? 2 : 0);
const organSections = (z: number) => (Math.abs(z) < ORGAN.c ? 1 : 0);

const APPLICATIONS: Record<string, Application> = {
  medical: {
    label: 'medical scanner',
    text:
      'A CT or MRI scanner images the body slice by slice; the boundary of an organ gives points in each slice, to be ' +
      'joined into contours and a surface for surgery or radiotherapy planning, or childbirth simulation. Here: an ' +
      'ellipsoid standing for an organ, with slight noise (synthetic).',
    samples: () => noisy(surfaceSamples(ORGAN, 3000, 11), 0.004, 1),
    zMax: ORGAN.c,
    sections: organSections,
  },
  endoscope: {
    label: 'endoscope',
    text:
      'An endoscope inserted through the mouth into the duodenum measures the wall of the duct around it: points on a ' +
      'bent tube, noisy, for endoscopy simulation. Here: a torus standing for the tube, with noise (synthetic); a plane ' +
      'across the tube cuts it in two curves.',
    samples: () => noisy(surfaceSamples(TORUS, 4000, 12), 0.006, 2),
    zMax: TORUS.minor,
    sections: torusSections,
  },
  heritage: {
    label: 'cultural heritage',
    text:
      'Statues, vases and buildings are scanned to keep a digital copy or to restore them. Here: a fluted vase, a ' +
      'deformed sphere sample (synthetic, no noise); its flutes are small features of the section.',
    samples: vase,
    zMax: 1.3,
    sections: (z) => (Math.abs(z) < 1.3 ? 1 : 0),
  },
  reverse: {
    label: 'reverse engineering, 3D print, quality control',
    text:
      'A manufactured part is measured to rebuild its model (reverse engineering), to print a copy (prototyping) or to ' +
      'compare it with its drawing (quality control). Here: a ring, a clean torus sample (synthetic).',
    samples: () => noisy(surfaceSamples(TORUS, 4000, 13), 0.002, 3),
    zMax: TORUS.minor,
    sections: torusSections,
  },
  laser: {
    label: 'laser plane + camera',
    text:
      'A laser lights the object in a plane; a camera sees the lit curve, and triangulation between the laser and the ' +
      'camera gives the 3D position of each lit point: one section per position of the plane, the slab being the ' +
      'thickness of the laser sheet. Here: an ellipsoid, little noise (synthetic).',
    samples: () => noisy(surfaceSamples(ORGAN, 3000, 14), 0.003, 4),
    zMax: ORGAN.c,
    sections: organSections,
  },
  geology: {
    label: 'geology',
    text:
      'Boreholes and seismic surveys give points on the boundary of a geological body (an ore body, a salt dome), sparse ' +
      'and noisy. Here: a lumpy flattened body, with noise (synthetic); its sections are not known in closed form.',
    samples: () => noisy(lumpy(), 0.012, 5),
    zMax: 0.6 * 1.12,
    sections: null,
  },
};

/** The 3D view's box and the section's box, in the world. */
const VIEW = { cx: 225, cy: 300, halfWidth: 205, halfHeight: 270 };
const SECTION = { x: 460, y: 20, w: 430, h: 560 };
const PITCH = (25 * Math.PI) / 180;

export const contextLesson: Lesson = {
  id: 'context',
  title: 'Where the points come from',
  chapter: 'reconstruction',
  idea:
    'Sensors give <b>unstructured point sets</b>: a medical scanner, an endoscope, the scan of a statue, of a ' +
    'manufactured part (reverse engineering, 3D printing, quality control), a laser plane seen by a camera, ' +
    'boreholes in geology. The points have no order and no connections; the shape they came from is what we want ' +
    'back. A <b>3D problem can be studied in 2D sections</b>: cut the sample by a plane, keep the points of a thin ' +
    'slab around it (vermilion), project them onto the plane, and reconstruct the section curve(s) in 2D (right: ' +
    'the crust, closed curves in blue, broken pieces in orange). Move the plane; thicken the slab, or bring the plane ' +
    'where it is nearly tangent to the surface, and the projected points stop being a good sample of one curve. All ' +
    'data here are synthetic.',

  mount(host: LessonHost) {
    const colors = palette();
    let [application, height, thickness, turn] = ['medical', 0.1, 0.03, 30];
    const cache = new Map<string, Float64Array>();
    let samples: Float64Array = new Float64Array(0);
    let extent = 1;
    let viewScale = 1;
    let slab: number[] = [];
    let inSlab: Uint8Array = new Uint8Array(0);
    let result: CrustResult | null = null;
    const scene = host.scene.order('back', 'plane', 'front', 'slab', 'frame', 'curves', 'section');

    function setApplication() {
      let s = cache.get(application);
      if (!s) {
        s = APPLICATIONS[application].samples();
        cache.set(application, s);
      }
      samples = s;
      extent = 0;
      let top = 0;
      for (let i = 0; i < s.length; i += 3) [extent, top] = [Math.max(extent, Math.hypot(s[i], s[i + 1])), Math.max(top, Math.abs(s[i + 2]))];
      // The whole plane (a square of half side 1.1 extent, turning) and the shape fit the left half.
      viewScale = Math.min(VIEW.halfWidth / (1.1 * Math.SQRT2 * extent), VIEW.halfHeight / (1.1 * Math.SQRT2 * extent * Math.sin(PITCH) + top * Math.cos(PITCH)));
      host.setStat('samples', 'points measured (3D)', s.length / 3);
      host.message(APPLICATIONS[application].text);
    }

    function update() {
      const app = APPLICATIONS[application];
      const z = height * app.zMax;
      slab = [];
      inSlab = new Uint8Array(samples.length / 3);
      for (let i = 0; i < samples.length; i += 3) {
        if (Math.abs(samples[i + 2] - z) <= thickness / 2) {
          slab.push(samples[i], samples[i + 1]);
          inSlab[i / 3] = 1;
        }
      }
      try {
        result = slab.length >= 8 ? crust(slab) : null;
      } catch (e) {
        // A degenerate slab (all its points on a line, say): no curve, and the library says why.
        result = null;
        host.message(`No crust: ${e instanceof Error ? e.message : String(e)}`);
      }
      const components = result ? result.curves.length : 0;
      const closed = result ? result.closed.filter(Boolean).length : 0;
      host.setStat('height', 'plane height z', z.toFixed(3));
      host.setStat('slab', 'points in the slab', slab.length / 2);
      host.setStat('components', 'curve components found by the crust', components);
      host.setStat('closed', 'of them closed', closed);
      host.setStat('expected', 'curves the plane really cuts', app.sections ? app.sections(z) : 'unknown');
      host.redraw();
    }

    /** World position of a 3D point in the turning view (orthographic, seen from a little above),
     * and whether it is on the far half of the shape. */
    function project(x: number, y: number, z: number): [number, number, boolean] {
      const a = (turn * Math.PI) / 180;
      const [x1, y1] = [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a)];
      return [VIEW.cx + viewScale * x1, VIEW.cy - viewScale * (y1 * Math.sin(PITCH) + z * Math.cos(PITCH)), y1 > 0];
    }

    host.onFrame = () => {
      for (const l of ['back', 'plane', 'front', 'slab', 'frame', 'curves', 'section']) scene.clear(l);
      const back: number[] = [];
      const front: number[] = [];
      const lit: number[] = [];
      for (let i = 0; i < samples.length; i += 3) {
        const [x, y, far] = project(samples[i], samples[i + 1], samples[i + 2]);
        (inSlab[i / 3] ? lit : far ? back : front).push(x, y);
      }
      scene.points('back', back, { color: fade(colors.muted, 0.45), radius: 1.5 });
      const z = height * APPLICATIONS[application].zMax;
      const L = 1.1 * extent;
      const corners = [[-L, -L], [L, -L], [L, L], [-L, L]].flatMap(([x, y]) => { const [px, py] = project(x, y, z); return [px, py]; });
      scene.polygons('plane', corners, Uint32Array.of(0, 4), { fill: fade(colors.accent, 0.18), stroke: fade(colors.accent, 0.8), width: 1.5 });
      scene.points('front', front, { color: fade(colors.ink, 0.6), radius: 1.5 });
      scene.points('slab', lit, { color: colors.point, radius: 2.5 });
      // The section, seen from above: x to the right, y up.
      const { x: bx, y: by, w, h } = SECTION;
      scene.polyline('frame', [bx, by, bx + w, by, bx + w, by + h, bx, by + h], true, { color: colors.muted, width: 1 });
      const s = (0.45 * Math.min(w, h)) / Math.max(extent, 1e-9);
      const flat = slab.map((c, k) => (k % 2 ? by + h / 2 - s * c : bx + w / 2 + s * c));
      if (result) {
        const closedIds: number[] = [];
        const openIds: number[] = [];
        result.curves.forEach((chain, k) => {
          const ids = result!.closed[k] ? closedIds : openIds;
          for (let i = 0; i + 1 < chain.length; i++) ids.push(chain[i], chain[i + 1]);
          if (result!.closed[k] && chain.length > 2) ids.push(chain[chain.length - 1], chain[0]);
        });
        scene.segments('curves', flat, closedIds, { color: colors.edge, width: 2.5 });
        scene.segments('curves', flat, openIds, { color: colors.circle, width: 2.5 });
      }
      scene.points('section', flat, { color: colors.point, radius: 3 });
    };

    host.select('application', 'where the points come from', Object.entries(APPLICATIONS).map(([k, a]) => [k, a.label]), application, (v) => {
      application = v;
      setApplication();
      update();
    });
    host.slider('height', 'plane height (fraction of the shape\'s half height)', -1, 1, 0.01, height, (v) => {
      height = v;
      update();
    });
    host.slider('thickness', 'slab thickness', 0.005, 0.2, 0.005, thickness, (v) => {
      thickness = v;
      update();
    });
    host.slider('turn', 'turn the 3D view (degrees)', 0, 360, 5, turn, (v) => {
      turn = v;
      host.redraw();
    });
    setApplication();
    update();
    return { unmount: () => {} };
  },
};
