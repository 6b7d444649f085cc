// Internal to the package: the conversions the meshing wrappers share between the raw bindings and
// the public shapes (never re-exported: the public declarations do not mention the raw bindings).

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { asFloat64, asIds, checkLength, isView, show } from './coords.js';
import type { Mesh2D, Pslg, UnfixedReason } from './mesh.js';

const REASONS: UnfixedReason[] = ['smallInputAngle', 'budget', 'noPlace'];

export { asIds };

export function parts(pslg: Pslg): [Float64Array, Uint32Array, Float64Array, Float64Array] {
  if (pslg == null || typeof pslg !== 'object') throw new Error('pslg: expected { vertices, segments, holes?, regions? }');
  for (const key of Object.keys(pslg)) {
    if (!['vertices', 'segments', 'holes', 'regions'].includes(key)) {
      throw new Error(`pslg: unknown field \`${key}\`, expected one of vertices, segments, holes, regions`);
    }
  }
  return [
    asFloat64(pslg.vertices, 'pslg.vertices'),
    asIds(pslg.segments ?? [], 'pslg.segments'),
    asFloat64(pslg.holes ?? new Float64Array(0), 'pslg.holes'),
    asFloat64(pslg.regions ?? new Float64Array(0), 'pslg.regions'),
  ];
}

/** Splits the flat unfixed list (triangle, apex, segment, segment per entry). */
function unfixed(flat: Uint32Array): { unfixed: Uint32Array; unfixedCorners: Uint32Array } {
  const n = flat.length / 4;
  const unfixed = new Uint32Array(n);
  const unfixedCorners = new Uint32Array(3 * n);
  for (let k = 0; k < n; k++) {
    unfixed[k] = flat[4 * k];
    unfixedCorners.set(flat.subarray(4 * k + 1, 4 * k + 4), 3 * k);
  }
  return { unfixed, unfixedCorners };
}

export function mesh(m: wb.RawMesh): Mesh2D {
  try {
    return {
      vertices: m.takeVertices(),
      triangles: m.takeTriangles(),
      segments: m.takeSegments(),
      segmentSources: m.takeSegmentSources(),
      triangleAttributes: m.takeAttributes(),
      stats: {
        complete: m.complete(),
        minAngle: m.minAngle(),
        maxAngle: m.maxAngle(),
        angleHistogram: m.takeHistogram(),
        steinerPoints: m.steinerPoints(),
        segmentSplits: m.segmentSplits(),
        rejected: m.rejected(),
        ...unfixed(m.takeUnfixed()),
        unfixedReasons: Array.from(m.takeUnfixedReasons(), (r) => REASONS[r]),
      },
    };
  } finally {
    m.free();
  }
}


export { mesh as meshFromRaw, parts as pslgParts };
