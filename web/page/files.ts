// The student's own data: files read with the package's readers (Triangle's .node and .poly and
// plain point lines through `readTriangle`, point clouds through `readSurface`), told apart by
// their extension, checked, and fitted into the lessons' world. Errors are `FileError`s whose
// message names the file, the line and what was expected; the page shows them in the lesson's note.

import { readSurface, readTriangle, writeSurface, writeTetMesh, writeTriangle } from 'crustmesh';
import { WORLD_HEIGHT, WORLD_WIDTH } from './lesson.js';

/** What a lesson can take: 2D points, a PSLG, a 3D point cloud. */
export type DataKind = 'points' | 'pslg' | 'cloud';

/** A PSLG in the lessons' world (y down). */
export interface WorldPslg {
  vertices: Float64Array;
  segments: Uint32Array;
  holes: Float64Array;
  regions: Float64Array;
}

/** Data read from a file, 2D data already fitted to the world. */
export type LoadedData =
  | { kind: 'points'; points: Float64Array }
  | { kind: 'pslg'; pslg: WorldPslg }
  | { kind: 'cloud'; points: Float64Array };

/** A mesh (or a PSLG, or a surface) a lesson shows, for download: 2D in world coordinates, 3D as is. */
export type ExportedMesh =
  | { dimension: 2; vertices: ArrayLike<number>; triangles: ArrayLike<number>; segments?: ArrayLike<number>; holes?: ArrayLike<number> }
  | { dimension: 3; vertices: ArrayLike<number>; triangles: ArrayLike<number>; tetrahedra?: ArrayLike<number> };

/** A file the page cannot use, with the reason (shown to the student). */
export class FileError extends Error {}

/** The extensions the page reads, by what they hold. */
const POINT_LINES = ['txt', 'xyz', 'csv', 'dat', 'pts'];
const SURFACES = ['ply', 'off', 'obj'];

/** The file picker's `accept` list for a lesson taking `kinds`. */
export function acceptList(kinds: readonly DataKind[]): string {
  const ext = new Set<string>();
  if (kinds.includes('points')) [...POINT_LINES, 'node', 'poly'].forEach((e) => ext.add(e));
  if (kinds.includes('pslg')) ['poly', 'node'].forEach((e) => ext.add(e));
  if (kinds.includes('cloud')) ['xyz', 'txt', ...SURFACES].forEach((e) => ext.add(e));
  return [...ext].map((e) => `.${e}`).join(',');
}

/** What a lesson taking `kinds` reads, in words (for the label and the messages). */
export function describeKinds(kinds: readonly DataKind[]): string {
  const parts: string[] = [];
  if (kinds.includes('points')) parts.push('2D points (.txt or .xyz: x y per line; Triangle\u2019s .node)');
  if (kinds.includes('pslg')) parts.push('a PSLG (Triangle\u2019s .poly)');
  if (kinds.includes('cloud')) parts.push('a 3D point cloud (.xyz, .ply, .off, .obj)');
  return parts.join(', ');
}

/** The most points a file may give (the lessons stay interactive below it). */
export const MAX_FILE_POINTS = 200_000;

/** The number of fields on the first data line (comments after `#` and blank lines skipped). */
function firstLineFields(text: string): number {
  for (const line of text.split(/\r?\n/)) {
    const fields = line.split('#')[0].split(/[\s,]+/).filter((f) => f.length > 0);
    if (fields.length) return fields.length;
  }
  return 0;
}

/** Calls a package reader, turning its Error (`line 3: expected ...`) into a FileError naming the file. */
function reading<T>(name: string, read: () => T): T {
  try {
    return read();
  } catch (e) {
    throw new FileError(`${name}: ${e instanceof Error ? e.message : String(e)}`);
  }
}

/** x, y of x, y, z triples. */
function dropZ(xyz: Float64Array): Float64Array {
  const out = new Float64Array((xyz.length / 3) * 2);
  for (let i = 0, j = 0; i < xyz.length; i += 3, j += 2) [out[j], out[j + 1]] = [xyz[i], xyz[i + 1]];
  return out;
}

/**
 * The similarity that fits points (x, y up, as files have them) into the world (y down) with a
 * margin, centred: x' = cx + s (x - mx), y' = cy - s (y - my).
 */
function fitTransform(xy: ArrayLike<number>): { map: (x: number, y: number) => [number, number]; scale: number } {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i + 1 < xy.length; i += 2) {
    x0 = Math.min(x0, xy[i]);
    x1 = Math.max(x1, xy[i]);
    y0 = Math.min(y0, xy[i + 1]);
    y1 = Math.max(y1, xy[i + 1]);
  }
  const margin = 40;
  const [w, h] = [x1 - x0, y1 - y0];
  // One point, or all on one spot: no scale to fit, keep the unit.
  const scale = w > 0 || h > 0 ? Math.min(w > 0 ? (WORLD_WIDTH - 2 * margin) / w : Infinity, h > 0 ? (WORLD_HEIGHT - 2 * margin) / h : Infinity) : 1;
  const [mx, my] = [(x0 + x1) / 2, (y0 + y1) / 2];
  return { map: (x, y) => [WORLD_WIDTH / 2 + scale * (x - mx), WORLD_HEIGHT / 2 - scale * (y - my)], scale };
}

function mapAll(coords: ArrayLike<number>, map: (x: number, y: number) => [number, number], stride = 2): Float64Array {
  const out = Float64Array.from(coords);
  for (let i = 0; i + 1 < out.length; i += stride) [out[i], out[i + 1]] = map(out[i], out[i + 1]);
  return out;
}

/** 2D points fitted to the world. */
export function fitPoints(xy: ArrayLike<number>): Float64Array {
  return mapAll(xy, fitTransform(xy).map);
}

/** A PSLG fitted to the world: vertices, hole and region seeds moved alike, region areas scaled. */
export function fitPslg(p: { vertices: ArrayLike<number>; segments: ArrayLike<number>; holes: ArrayLike<number>; regions: ArrayLike<number> }): WorldPslg {
  const { map, scale } = fitTransform(p.vertices);
  const regions = mapAll(p.regions, map, 4);
  for (let i = 3; i < regions.length; i += 4) if (regions[i] > 0) regions[i] *= scale * scale;
  return { vertices: mapAll(p.vertices, map), segments: Uint32Array.from(p.segments), holes: mapAll(p.holes, map), regions };
}

function extension(name: string): string {
  const dot = name.lastIndexOf('.');
  return dot < 0 ? '' : name.slice(dot + 1).toLowerCase();
}

/**
 * Reads a file for a lesson taking `kinds`. `bytes` is the content (binary .ply needs the bytes).
 * Throws a FileError: an unknown extension, a kind the lesson does not take, the reader's message
 * (with its line), a file without points, or too many.
 */
export function parseFile(name: string, bytes: Uint8Array, kinds: readonly DataKind[]): LoadedData {
  const ext = extension(name);
  const text = () => new TextDecoder().decode(bytes);
  const wants = (k: DataKind) => kinds.includes(k);
  let data: LoadedData;
  if (SURFACES.includes(ext) || (wants('cloud') && POINT_LINES.includes(ext))) {
    if (!wants('cloud')) {
      throw new FileError(`${name}: a .${ext} file is a 3D point cloud; this lesson takes ${describeKinds(kinds)}. The 3D lessons read it.`);
    }
    const format = ext === 'ply' || ext === 'off' || ext === 'obj' ? ext : 'xyz';
    data = { kind: 'cloud', points: reading(name, () => readSurface(bytes, format).vertices) };
  } else if (POINT_LINES.includes(ext)) {
    if (!wants('points')) throw new FileError(`${name}: a file of point lines; this lesson takes ${describeKinds(kinds)}.`);
    const content = text();
    // x y per line, or x y z (the z dropped): the first data line says which.
    const xy = firstLineFields(content) >= 3 ? dropZ(reading(name, () => readSurface(content, 'xyz').vertices)) : reading(name, () => readTriangle(content, 'xy').vertices);
    data = { kind: 'points', points: xy };
  } else if (ext === 'node' || ext === 'poly') {
    const file = reading(name, () => readTriangle(text(), ext));
    if (ext === 'poly' && wants('pslg')) data = { kind: 'pslg', pslg: fitPslg(file) };
    else if (wants('points')) data = { kind: 'points', points: file.vertices };
    else if (wants('pslg')) data = { kind: 'pslg', pslg: fitPslg(file) };
    else throw new FileError(`${name}: Triangle's .${ext} is 2D; this lesson takes ${describeKinds(kinds)}.`);
  } else {
    throw new FileError(`${name}: unknown file type${ext ? ` .${ext}` : ''}: this lesson takes ${describeKinds(kinds)}.`);
  }
  const count = data.kind === 'pslg' ? data.pslg.vertices.length / 2 : data.points.length / (data.kind === 'cloud' ? 3 : 2);
  if (count === 0) throw new FileError(`${name}: the file holds no points.`);
  if (count > MAX_FILE_POINTS) throw new FileError(`${name}: ${count} points: at most ${MAX_FILE_POINTS} keep the lesson interactive.`);
  if (data.kind === 'points') data = { kind: 'points', points: fitPoints(data.points) };
  return data;
}

/** Mesh formats by dimension: Triangle's for 2D (`.poly` when there are segments), and `.off`; in
 * 3D the surface formats, and Medit's `.mesh` and TetGen's `.node` / `.ele` for tetrahedra. */
export function meshFormats(mesh: ExportedMesh): string[] {
  if (mesh.dimension === 3) return mesh.tetrahedra?.length ? ['mesh', 'node', 'ele', 'off', 'ply', 'obj'] : ['off', 'ply', 'obj'];
  const out = ['node'];
  if (mesh.triangles.length) out.push('ele');
  if (mesh.segments?.length) out.push('poly');
  if (mesh.triangles.length) out.push('off');
  return out;
}

/** The world (y down) back to a file's frame (y up), so that a file written and read again is
 * fitted as it was. */
function worldToFile(coords: ArrayLike<number>): Float64Array {
  const out = Float64Array.from(coords);
  for (let i = 1; i < out.length; i += 2) out[i] = WORLD_HEIGHT - out[i];
  return out;
}

/** A mesh written as `format` (one of `meshFormats`). Triangle's triangles come out counter-clockwise
 * with y up, as the lessons' (y down, Delaunator's order) become when y is flipped. */
export function writeMesh(mesh: ExportedMesh, format: string): string {
  if (mesh.dimension === 3) {
    if (format === 'mesh' || format === 'node' || format === 'ele') {
      return writeTetMesh({ vertices: mesh.vertices, tetrahedra: mesh.tetrahedra ?? [], boundary: mesh.triangles }, format);
    }
    return writeSurface({ vertices: mesh.vertices, triangles: mesh.triangles }, format as 'off' | 'ply' | 'obj');
  }
  const vertices = worldToFile(mesh.vertices);
  if (format === 'off') {
    const xyz = new Float64Array((vertices.length / 2) * 3);
    for (let i = 0; i < vertices.length / 2; i++) [xyz[3 * i], xyz[3 * i + 1]] = [vertices[2 * i], vertices[2 * i + 1]];
    return writeSurface({ vertices: xyz, triangles: mesh.triangles }, 'off');
  }
  const holes = worldToFile(mesh.holes ?? []);
  return writeTriangle({ vertices, triangles: mesh.triangles, segments: mesh.segments ?? [], holes }, format as 'node' | 'ele' | 'poly');
}
