// Shared helpers of the JS test suites: where the fixtures are, and exact arithmetic with BigInt.
//
// Every double is an exact binary fraction m * 2^e with e >= -1074, so scaling every coordinate by
// 2^1074 turns it into an exact BigInt; sums and products of those are exact, and the signs of
// orientation and in-circle determinants (and area sums) are decided without any rounding. This is
// an oracle independent of the predicates inside crustmesh.

import { readFileSync, readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root (test.sh runs copies of these files from a temporary app folder). */
export const repoRoot = process.env.CRUSTMESH_REPO ?? join(dirname(fileURLToPath(import.meta.url)), '..');

/** Delaunator's regression fixtures as flat Float64Arrays, plus robustness1 at four scales. */
export function fixtures() {
  const dir = join(repoRoot, 'tests/fixtures/delaunator');
  const out = [];
  for (const file of readdirSync(dir).filter((f) => f.endsWith('.json')).sort()) {
    const points = JSON.parse(readFileSync(join(dir, file), 'utf8'));
    out.push({ name: file.replace('.json', ''), coords: Float64Array.from(points.flat()) });
  }
  const r1 = out.find((f) => f.name === 'robustness1');
  for (const scale of [1e-9, 1e-2, 1e2, 1e9]) {
    out.push({ name: `robustness1 x ${scale}`, coords: r1.coords.map((v) => v * scale) });
  }
  return out;
}

const view = new DataView(new ArrayBuffer(8));

/** x * 2^1074 as an exact BigInt. */
export function exact(x) {
  view.setFloat64(0, x);
  const hi = view.getUint32(0);
  const lo = view.getUint32(4);
  const negative = hi >>> 31 === 1;
  const e = (hi >>> 20) & 0x7ff;
  if (e === 0x7ff) throw new Error(`not finite: ${x}`);
  let m = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let shift;
  if (e === 0) shift = 0n;
  else {
    m |= 1n << 52n;
    shift = BigInt(e - 1);
  }
  const v = m << shift;
  return negative ? -v : v;
}

function sign(v) {
  return v > 0n ? 1 : v < 0n ? -1 : 0;
}

/** Exact sign of the y-up orientation determinant of a, b, c (+1 counter-clockwise with y up). */
export function orientSign(ax, ay, bx, by, cx, cy) {
  const [Ax, Ay, Bx, By, Cx, Cy] = [ax, ay, bx, by, cx, cy].map(exact);
  return sign((Bx - Ax) * (Cy - Ay) - (By - Ay) * (Cx - Ax));
}

/** Exact sign of the in-circle determinant: +1 when d is inside the circle of the y-up
 * counter-clockwise triangle a, b, c (the sign flips for a clockwise triangle). */
export function incircleSign(ax, ay, bx, by, cx, cy, dx, dy) {
  const [Dx, Dy] = [exact(dx), exact(dy)];
  const [adx, ady, bdx, bdy, cdx, cdy] = [exact(ax) - Dx, exact(ay) - Dy, exact(bx) - Dx, exact(by) - Dy, exact(cx) - Dx, exact(cy) - Dy];
  const alift = adx * adx + ady * ady;
  const blift = bdx * bdx + bdy * bdy;
  const clift = cdx * cdx + cdy * cdy;
  return sign(alift * (bdx * cdy - bdy * cdx) - blift * (adx * cdy - ady * cdx) + clift * (adx * bdy - ady * bdx));
}

/**
 * Checks a triangulation in Delaunator's data model exactly; returns null or the first violation.
 * Delaunator's order is clockwise with y up, so every triangle must have orientSign -1, and an
 * opposite vertex inside a circumcircle has incircleSign -1.
 */
export function checkDelaunay(coords, { triangles, halfedges, hull }) {
  const n = coords.length / 2;
  const x = (i) => coords[2 * i];
  const y = (i) => coords[2 * i + 1];
  const next = (e) => (e % 3 === 2 ? e - 2 : e + 1);
  if (triangles.length % 3 !== 0 || halfedges.length !== triangles.length) return 'array shapes';
  for (let t = 0; t < triangles.length / 3; t++) {
    const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    if (Math.max(a, b, c) >= n) return `triangle ${t} has an id out of range`;
    const s = orientSign(x(a), y(a), x(b), y(b), x(c), y(c));
    if (s !== -1) return `triangle ${t} (${a} ${b} ${c}) is ${s === 0 ? 'flat' : 'in the wrong orientation'}`;
  }
  let hullEdges = 0;
  const hullNext = new Map();
  for (let e = 0; e < halfedges.length; e++) {
    const o = halfedges[e];
    if (o === -1) {
      hullEdges++;
      hullNext.set(triangles[e], triangles[next(e)]);
      continue;
    }
    if (halfedges[o] !== e) return `halfedges not symmetric at ${e}`;
    if (triangles[e] !== triangles[next(o)] || triangles[next(e)] !== triangles[o]) return `halfedges ${e} and ${o} join different points`;
    if (e < o) {
      const t = Math.floor(e / 3);
      const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
      const d = triangles[next(next(o))];
      if (incircleSign(x(a), y(a), x(b), y(b), x(c), y(c), x(d), y(d)) === -1) {
        return `edge ${triangles[e]}-${triangles[next(e)]} is not Delaunay: point ${d} is inside the circumcircle of triangle ${t}`;
      }
    }
  }
  if (triangles.length > 0) {
    if (hull.length !== hullEdges) return `hull has ${hull.length} points but there are ${hullEdges} hull halfedges`;
    for (let i = 0; i < hull.length; i++) {
      const [a, b, c] = [hull[i], hull[(i + 1) % hull.length], hull[(i + 2) % hull.length]];
      if (hullNext.get(a) !== b) return `hull ${a} -> ${b} is not a hull edge`;
      if (orientSign(x(a), y(a), x(b), y(b), x(c), y(c)) === 1) return `hull is not convex at ${b}`;
    }
  }
  return null;
}

/** Twice the hull's area and twice the sum of the triangles' areas, both exact (scaled by 2^2148). */
export function exactAreas(coords, { triangles, hull }) {
  const X = (i) => exact(coords[2 * i]);
  const Y = (i) => exact(coords[2 * i + 1]);
  let sumTriangles = 0n;
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    sumTriangles += (X(b) - X(a)) * (Y(c) - Y(a)) - (Y(b) - Y(a)) * (X(c) - X(a));
  }
  let hullArea = 0n;
  for (let i = 0; i < hull.length; i++) {
    const [p, q] = [hull[i], hull[(i + 1) % hull.length]];
    hullArea += X(p) * Y(q) - X(q) * Y(p);
  }
  return { hullArea, sumTriangles };
}

/** Number of distinct points, by exact position. */
export function distinctCount(coords) {
  const seen = new Set();
  for (let i = 0; i < coords.length; i += 2) seen.add(`${coords[i]},${coords[i + 1]}`);
  return seen.size;
}

/** Decodes an 8-bit RGBA PNG (what crustmesh-render writes) into { width, height, data }. */
export async function decodePng(bytes) {
  const { inflateSync } = await import('node:zlib');
  const buf = Buffer.from(bytes);
  if (buf.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let offset = 8;
  let width = 0;
  let height = 0;
  const idat = [];
  while (offset < buf.length) {
    const len = buf.readUInt32BE(offset);
    const type = buf.toString('latin1', offset + 4, offset + 8);
    const body = buf.subarray(offset + 8, offset + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[9] !== 6) throw new Error('only 8-bit RGBA is decoded here');
    } else if (type === 'IDAT') idat.push(body);
    offset += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * 4;
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= 4 ? data[y * stride + x - 4] : 0;
      const b = y > 0 ? data[(y - 1) * stride + x] : 0;
      const c = x >= 4 && y > 0 ? data[(y - 1) * stride + x - 4] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const [pa, pb, pc] = [Math.abs(p - a), Math.abs(p - b), Math.abs(p - c)];
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      data[y * stride + x] = v & 255;
    }
  }
  return { width, height, data };
}
