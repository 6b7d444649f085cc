// The SVG export of a 2D lesson: a Scene that also keeps, in TypeScript, what each layer was given
// (the Rust scene keeps its items in wasm memory and cannot read them back), and a serializer of
// those layers into SVG, one element per item (a point, a segment, a triangle, a circle, a polygon,
// a polyline, an arrow), in the layers' drawing order, with their colours and widths.

import { Scene, palette, rgba, type Color, type Coords, type Style, type ViewTransform } from 'crustmesh';

/** One thing drawn, in world coordinates. */
type Item =
  | { kind: 'point'; x: number; y: number; color: number; radius: number }
  | { kind: 'segment'; x0: number; y0: number; x1: number; y1: number; color: number; width: number }
  | { kind: 'circle'; x: number; y: number; r: number; color: number; width: number }
  | { kind: 'polygon'; corners: number[]; fill: number; stroke: number; width: number }
  | { kind: 'polyline'; corners: number[]; closed: boolean; color: number; width: number }
  | { kind: 'arrow'; x0: number; y0: number; x1: number; y1: number; color: number; width: number };

/** One call that filled a layer: its inputs, copied (callers reuse and mutate their arrays, a dragged
 * point's among them), expanded into items only when an SVG is asked for. Recording stays a copy of
 * typed arrays per call, not an object per item: a lesson refilling 20k items every frame of a drag
 * would otherwise spend milliseconds per frame building objects no one reads. */
interface Call {
  count: number;
  items: () => Item[];
}

interface Layer {
  visible: boolean;
  calls: Call[];
}

const copy = (a: ArrayLike<number>): Float64Array => Float64Array.from(a);

/** The segments between the points `c` given by the id pairs `e`. */
function segmentItems(c: Float64Array, e: Uint32Array, s: { color: number; width: number }): Item[] {
  const items: Item[] = [];
  for (let k = 0; k + 1 < e.length; k += 2) {
    const [a, b] = [e[k], e[k + 1]];
    items.push({ kind: 'segment', x0: c[2 * a], y0: c[2 * a + 1], x1: c[2 * b], y1: c[2 * b + 1], color: s.color, width: s.width });
  }
  return items;
}

/** A style as a highlight state changes it (crustmesh-render's `Style::with_state`). */
function styled(style: Style, fallback: number, width: number, radius: number): { color: number; width: number; radius: number } {
  const color = rgba(style.color ?? fallback);
  const w = style.width ?? width;
  const r = style.radius ?? radius;
  switch (style.state) {
    case 'highlight':
      return { color: palette().highlight, width: 2 * w, radius: 1.5 * r };
    case 'muted':
      return { color: ((color & 0xffffff00) | Math.round((color & 0xff) * 0.3)) >>> 0, width: w, radius: r };
    case 'selected':
      return { color, width: 2 * w, radius: 1.8 * r };
    default:
      return { color, width: w, radius: r };
  }
}

/** A Scene that records its layers for `toSvg`; it draws exactly as a Scene does. */
export class RecordingScene extends Scene {
  private readonly recorded = new Map<string, Layer>();
  private viewNow: ViewTransform = { scale: 1, tx: 0, ty: 0, dpr: 1 };
  private background: number | null = null;

  private layer(name: string): Layer {
    let l = this.recorded.get(name);
    if (!l) {
      // First mention creates the layer, as in Scene: the same drawing order.
      l = { visible: true, calls: [] };
      this.recorded.set(name, l);
    }
    return l;
  }

  override setView(view: ViewTransform): void {
    super.setView(view);
    this.viewNow = { ...view };
  }

  override setBackground(color: Color): void {
    super.setBackground(color);
    this.background = rgba(color);
  }

  override order(...names: string[]): this {
    super.order(...names);
    for (const n of names) this.layer(n);
    return this;
  }

  override clear(name: string): this {
    super.clear(name);
    this.layer(name).calls = [];
    return this;
  }

  override setVisible(name: string, visible: boolean): this {
    super.setVisible(name, visible);
    this.layer(name).visible = visible;
    return this;
  }

  private add(name: string, count: number, items: () => Item[]): void {
    this.layer(name).calls.push({ count, items });
  }

  override points(name: string, coords: Coords, style: Style = {}): this {
    super.points(name, coords, style);
    const s = styled(style, palette().point, 1, 3);
    const c = copy(coords);
    this.add(name, c.length >> 1, () => {
      const items: Item[] = [];
      for (let i = 0; i + 1 < c.length; i += 2) items.push({ kind: 'point', x: c[i], y: c[i + 1], color: s.color, radius: s.radius });
      return items;
    });
    return this;
  }

  override segments(name: string, coords: Coords, ids: ArrayLike<number>, style: Style = {}): this {
    super.segments(name, coords, ids, style);
    const s = styled(style, palette().edge, 1, 3);
    const [c, e] = [copy(coords), Uint32Array.from(ids)];
    this.add(name, e.length >> 1, () => segmentItems(c, e, s));
    return this;
  }

  override edges(name: string, coords: Coords, t: Parameters<Scene['edges']>[2], style: Style = {}): this {
    super.edges(name, coords, t, style);
    const s = styled(style, palette().edge, 1, 3);
    // Each edge once: the hull halfedge, or the larger of the two twins.
    const ids: number[] = [];
    const { triangles, halfedges } = t;
    for (let e = 0; e < triangles.length; e++) if (halfedges[e] <= e) ids.push(triangles[e], triangles[e % 3 === 2 ? e - 2 : e + 1]);
    const [c, e] = [copy(coords), Uint32Array.from(ids)];
    this.add(name, e.length >> 1, () => segmentItems(c, e, s));
    return this;
  }

  override triangles(name: string, coords: Coords, triangles: Uint32Array, colors: Color | ArrayLike<number>): this {
    super.triangles(name, coords, triangles, colors);
    const one = typeof colors === 'number' || typeof colors === 'string' ? rgba(colors) : null;
    const list = one === null ? Uint32Array.from(colors as ArrayLike<number>) : null;
    const [c, t] = [copy(coords), Uint32Array.from(triangles)];
    this.add(name, Math.floor(t.length / 3), () => {
      const items: Item[] = [];
      for (let k = 0; k + 2 < t.length; k += 3) {
        const fill = one ?? (list!.length === 1 ? list![0] : list![k / 3]) >>> 0;
        const corners = [0, 1, 2].flatMap((j) => [c[2 * t[k + j]], c[2 * t[k + j] + 1]]);
        items.push({ kind: 'polygon', corners, fill, stroke: 0, width: 0 });
      }
      return items;
    });
    return this;
  }

  override circles(name: string, circles: Coords, style: Style = {}): this {
    super.circles(name, circles, style);
    const c = palette().circle;
    const s = styled(style, ((c & 0xffffff00) | Math.round((c & 0xff) * 0.6)) >>> 0, 1, 3);
    const v = copy(circles);
    this.add(name, Math.floor(v.length / 3), () => {
      const items: Item[] = [];
      for (let i = 0; i + 2 < v.length; i += 3) items.push({ kind: 'circle', x: v[i], y: v[i + 1], r: v[i + 2], color: s.color, width: s.width });
      return items;
    });
    return this;
  }

  override polygons(name: string, coords: Coords, offsets: Uint32Array, style: { fill?: Color; stroke?: Color; width?: number } = {}): this {
    super.polygons(name, coords, offsets, style);
    const fill = style.fill === undefined ? 0 : rgba(style.fill);
    const stroke = style.stroke === undefined ? 0 : rgba(style.stroke);
    const [c, o] = [copy(coords), Uint32Array.from(offsets)];
    this.add(name, Math.max(0, o.length - 1), () => {
      const items: Item[] = [];
      for (let i = 0; i + 1 < o.length; i++) {
        const corners = Array.from({ length: 2 * (o[i + 1] - o[i]) }, (_, k) => c[2 * o[i] + k]);
        items.push({ kind: 'polygon', corners, fill, stroke, width: style.width ?? 1 });
      }
      return items;
    });
    return this;
  }

  override polyline(name: string, coords: Coords, closed: boolean, style: Style = {}): this {
    super.polyline(name, coords, closed, style);
    const s = styled(style, palette().ink, 1, 3);
    const c = copy(coords);
    this.add(name, 1, () => [{ kind: 'polyline', corners: Array.from(c), closed, color: s.color, width: s.width }]);
    return this;
  }

  override arrows(name: string, coords: Coords, style: Style = {}): this {
    super.arrows(name, coords, style);
    const s = styled(style, palette().ink, 1.5, 3);
    const c = copy(coords);
    this.add(name, c.length >> 2, () => {
      const items: Item[] = [];
      for (let i = 0; i + 3 < c.length; i += 4) {
        items.push({ kind: 'arrow', x0: c[i], y0: c[i + 1], x1: c[i + 2], y1: c[i + 3], color: s.color, width: s.width });
      }
      return items;
    });
    return this;
  }

  /** How many items each visible layer holds now. */
  counts(): Record<string, number> {
    const out: Record<string, number> = {};
    for (const [name, l] of this.recorded) if (l.visible) out[name] = l.calls.reduce((n, c) => n + c.count, 0);
    return out;
  }

  /** The drawing as an SVG document of `width` x `height` CSS pixels: one `<g id="layer-NAME">`
   * per visible layer, bottom first, one element per item. */
  toSvg(width: number, height: number): string {
    const v = this.viewNow;
    const sx = (x: number) => fmt(x * v.scale + v.tx);
    const sy = (y: number) => fmt((v.yUp ? -y : y) * v.scale + v.ty);
    const pts = (c: ArrayLike<number>) => {
      const out: string[] = [];
      for (let i = 0; i + 1 < c.length; i += 2) out.push(`${sx(c[i])},${sy(c[i + 1])}`);
      return out.join(' ');
    };
    const lines = [
      `<svg xmlns="http://www.w3.org/2000/svg" width="${fmt(width)}" height="${fmt(height)}" viewBox="0 0 ${fmt(width)} ${fmt(height)}">`,
      `<rect width="100%" height="100%"${paint('fill', this.background ?? palette().background)}/>`,
    ];
    for (const [name, layer] of this.recorded) {
      if (!layer.visible) continue;
      lines.push(`<g id="layer-${escapeXml(name)}">`);
      for (const it of layer.calls.flatMap((c) => c.items())) {
        switch (it.kind) {
          case 'point':
            lines.push(`<circle cx="${sx(it.x)}" cy="${sy(it.y)}" r="${fmt(it.radius)}"${paint('fill', it.color)}/>`);
            break;
          case 'segment':
            lines.push(`<line x1="${sx(it.x0)}" y1="${sy(it.y0)}" x2="${sx(it.x1)}" y2="${sy(it.y1)}"${paint('stroke', it.color)} stroke-width="${fmt(it.width)}" stroke-linecap="round"/>`);
            break;
          case 'circle':
            lines.push(`<circle cx="${sx(it.x)}" cy="${sy(it.y)}" r="${fmt(it.r * v.scale)}" fill="none"${paint('stroke', it.color)} stroke-width="${fmt(it.width)}"/>`);
            break;
          case 'polygon':
            lines.push(`<polygon points="${pts(it.corners)}"${it.fill ? paint('fill', it.fill) : ' fill="none"'}${it.stroke ? `${paint('stroke', it.stroke)} stroke-width="${fmt(it.width)}"` : ''}/>`);
            break;
          case 'polyline':
            lines.push(`<${it.closed ? 'polygon' : 'polyline'} points="${pts(it.corners)}" fill="none"${paint('stroke', it.color)} stroke-width="${fmt(it.width)}" stroke-linejoin="round"/>`);
            break;
          case 'arrow': {
            // The shaft and a head of two strokes, in one path.
            const [x0, y0, x1, y1] = [it.x0 * v.scale + v.tx, (v.yUp ? -it.y0 : it.y0) * v.scale + v.ty, it.x1 * v.scale + v.tx, (v.yUp ? -it.y1 : it.y1) * v.scale + v.ty];
            const a = Math.atan2(y1 - y0, x1 - x0);
            const h = 4 + 2 * it.width;
            const wing = (t: number) => `${fmt(x1 - h * Math.cos(a + t))},${fmt(y1 - h * Math.sin(a + t))}`;
            lines.push(`<path d="M${fmt(x0)},${fmt(y0)} L${fmt(x1)},${fmt(y1)} M${wing(0.45)} L${fmt(x1)},${fmt(y1)} L${wing(-0.45)}" fill="none"${paint('stroke', it.color)} stroke-width="${fmt(it.width)}"/>`);
            break;
          }
        }
      }
      lines.push('</g>');
    }
    lines.push('</svg>');
    return lines.join('\n') + '\n';
  }
}

/** A number with at most two decimals (hundredths of a CSS pixel). */
function fmt(v: number): string {
  return String(Math.round(v * 100) / 100);
}

/** ` fill="#rrggbb" fill-opacity="a"` from 0xRRGGBBAA. */
function paint(attribute: 'fill' | 'stroke', color: number): string {
  const hex = `#${(color >>> 8).toString(16).padStart(6, '0')}`;
  const alpha = (color & 0xff) / 255;
  return ` ${attribute}="${hex}"${alpha < 1 ? ` ${attribute}-opacity="${fmt(alpha)}"` : ''}`;
}

function escapeXml(s: string): string {
  return s.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);
}
