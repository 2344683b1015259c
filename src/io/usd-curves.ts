/**
 * USD text (`.usda`): one Xform prim holding a BasisCurves prim per strand set
 * (the strands, and the guides with purpose "guide"): linear, nonperiodic
 * curves with curveVertexCounts, points, widths (vertex interpolation, root to
 * tip), extent, and per-curve primvars rootUV (texCoord2f), region and wisp
 * (int), with displayColor per point where the strands have colours and
 * their pigment as per-curve float primvars melanin, melaninRedness,
 * tipMelanin and tipMelaninRedness (Blender's Principled Hair names). The
 * stage's metersPerUnit and upAxis say the units and the up axis. Reading
 * takes the BasisCurves prims of a file in this form. usd-scene.ts writes
 * the same prims into its stage with UsdText and writeCurvesPrim.
 */
import { floatText as num } from './float-text.ts';
import { checkStrandData, MAX_POINTS, StrandFileError, type StrandData } from './strand-data.ts';
import { decodeText, isListSeparator, isSpace, Words } from './text-words.ts';

export interface UsdCurves { name: string; data: StrandData; guide: boolean }

/**
 * An extra float primvar of a curves prim (`primvars:` is added to the name):
 * one number for all its curves (constant) or one a curve (uniform).
 */
export interface CurvesPrimvar { name: string; value: number | ArrayLike<number> }

const PRIM_NAME = /^[A-Za-z_][A-Za-z0-9_]*$/;

/** StrandData.pigment's four numbers a strand, as the primvars they are written as. */
const PIGMENT_PRIMVARS = ['melanin', 'melaninRedness', 'tipMelanin', 'tipMelaninRedness'] as const;

/** The pigment's primvars, one value a curve each; none where the strands have no pigment. */
function pigmentPrimvars(d: StrandData): CurvesPrimvar[] {
  const p = d.pigment;
  if (!p) return [];
  return PIGMENT_PRIMVARS.map((name, k) => ({ name, value: Float32Array.from({ length: p.length / 4 }, (_, i) => p[i * 4 + k]) }));
}

/**
 * USD text written out a megabyte at a time: a groom's arrays run to hundreds of
 * megabytes of text, which as one string (and its pieces) would take several times that.
 */
export class UsdText {
  private readonly encoder = new TextEncoder();
  private readonly chunks: Uint8Array[] = [];
  private text = '';

  add(s: string): void {
    this.text += s;
    if (this.text.length > 1 << 20) this.flush();
  }

  line(s: string): void { this.add(s + '\n'); }

  lines(lines: readonly string[]): void { for (const l of lines) this.line(l); }

  /** `[(a, b, c), ...]`, n numbers a tuple. */
  tuples(a: ArrayLike<number>, n: number): void {
    this.add('[');
    for (let i = 0; i < a.length; i += n) {
      let t = i ? ', (' : '(';
      for (let k = 0; k < n; k++) t += (k ? ', ' : '') + num(a[i + k]);
      this.add(t + ')');
    }
    this.add(']');
  }

  list(a: ArrayLike<number>, f: (v: number) => string = num): void {
    this.add('[');
    for (let i = 0; i < a.length; i++) this.add((i ? ', ' : '') + f(a[i]));
    this.add(']');
  }

  /** `decl = value (interpolation = "...")` at `indent`, `write` writing the value. */
  primvar(indent: string, decl: string, interpolation: string, write: () => void): void {
    this.add(`${indent}${decl} = `);
    write();
    this.line(' (');
    this.line(`${indent}    interpolation = "${interpolation}"`);
    this.line(`${indent})`);
  }

  bytes(): Uint8Array {
    this.flush();
    const out = new Uint8Array(this.chunks.reduce((n, c) => n + c.length, 0));
    let at = 0;
    for (const c of this.chunks) { out.set(c, at); at += c.length; }
    return out;
  }

  private flush(): void {
    if (this.text) this.chunks.push(this.encoder.encode(this.text));
    this.text = '';
  }
}

/**
 * One BasisCurves prim at `indent` (its attributes one level deeper): the curves of `set`
 * with their widths, extent and per-curve primvars, then `primvars` after them.
 * Throws where the strands are malformed, a name is not a prim's or a primvar's,
 * or a per-curve primvar does not hold one value a curve.
 */
export function writeCurvesPrim(out: UsdText, { name, data: d, guide }: UsdCurves, indent: string, given: readonly CurvesPrimvar[] = []): void {
  checkStrandData(d);
  // A primvar given by name takes the place of the pigment's of that name.
  const primvars = [...pigmentPrimvars(d).filter((p) => !given.some((g) => g.name === p.name)), ...given];
  if (!PRIM_NAME.test(name)) throw new Error(`USD: "${name}" is not a prim name`);
  const n = d.offsets.length - 1;
  for (const p of primvars) {
    if (!PRIM_NAME.test(p.name)) throw new Error(`USD: "${p.name}" is not a primvar name`);
    if (typeof p.value !== 'number' && p.value.length !== n) throw new Error(`USD: primvar ${p.name} of ${name} holds ${p.value.length} values for ${n} curves`);
  }
  const counts = Array.from({ length: n }, (_, i) => d.offsets[i + 1] - d.offsets[i]);
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < d.points.length; i++) { lo[i % 3] = Math.min(lo[i % 3], d.points[i]); hi[i % 3] = Math.max(hi[i % 3], d.points[i]); }
  // The extent holds the curves' width too, as UsdGeom computes it.
  let pad = 0;
  if (d.widths) for (const w of d.widths) pad = Math.max(pad, w / 2);
  const extent = d.points.length ? [...lo.map((v) => v - pad), ...hi.map((v) => v + pad)] : [0, 0, 0, 0, 0, 0];
  const at = indent + '    ';
  out.line(`${indent}def BasisCurves "${name}"`);
  out.line(`${indent}{`);
  if (guide) out.line(`${at}uniform token purpose = "guide"`);
  out.line(`${at}uniform token type = "linear"`);
  out.line(`${at}uniform token wrap = "nonperiodic"`);
  out.add(`${at}int[] curveVertexCounts = `); out.list(counts, String); out.line('');
  out.add(`${at}point3f[] points = `); out.tuples(d.points, 3); out.line('');
  out.add(`${at}float3[] extent = `); out.tuples(extent, 3); out.line('');
  if (d.widths) out.primvar(at, 'float[] widths', 'vertex', () => out.list(d.widths!));
  if (d.rootUV) out.primvar(at, 'texCoord2f[] primvars:rootUV', 'uniform', () => out.tuples(d.rootUV!, 2));
  if (d.regions) out.primvar(at, 'int[] primvars:region', 'uniform', () => out.list(d.regions!, String));
  if (d.wisps) out.primvar(at, 'int[] primvars:wisp', 'uniform', () => out.list(d.wisps!, String));
  if (d.colors) out.primvar(at, 'color3f[] primvars:displayColor', 'vertex', () => out.tuples(d.colors!, 3));
  for (const { name: pv, value } of primvars) {
    if (typeof value === 'number') out.primvar(at, `float primvars:${pv}`, 'constant', () => out.add(num(value)));
    else out.primvar(at, `float[] primvars:${pv}`, 'uniform', () => out.list(value));
  }
  out.line(`${indent}}`);
}

export function writeUsdCurves(sets: UsdCurves[], options: { metersPerUnit: number; upAxis: 'Y' | 'Z' }): Uint8Array {
  const out = new UsdText();
  out.lines(['#usda 1.0', '(', '    defaultPrim = "Groom"', '    doc = "Written by Coif"', `    metersPerUnit = ${options.metersPerUnit}`, `    upAxis = "${options.upAxis}"`, ')', '',
    'def Xform "Groom" (', '    kind = "component"', ')', '{']);
  for (const set of sets) writeCurvesPrim(out, set, '    ');
  out.line('}');
  return out.bytes();
}

export function readUsdCurves(bytes: Uint8Array, file: string): UsdCurves[] {
  const text = decodeText(bytes, file);
  if (!text.startsWith('#usda')) throw new StrandFileError(file, 'line 1', 'not a USD text file (it does not start with "#usda")');
  const out: UsdCurves[] = [];
  // Read by hand, never backwards: each prim, then each of its arrays, is looked for once, so an
  // unclosed quote, parenthesis, brace or bracket ends the reading instead of being scanned for again and again.
  let points = 0;
  for (let at = text.indexOf(PRIM); at >= 0; at = text.indexOf(PRIM, at)) {
    const nameEnd = text.indexOf('"', at + PRIM.length);
    if (nameEnd < 0) break;
    const name = text.slice(at + PRIM.length, nameEnd);
    const fail = (reason: string): never => { throw new StrandFileError(file, `prim ${name}`, reason); };
    at = skipSpace(text, nameEnd + 1);
    if (text[at] === '(') {
      const close = text.indexOf(')', at);
      if (close < 0) fail('its metadata has no closing parenthesis');
      at = skipSpace(text, close + 1);
    }
    if (text[at] !== '{') continue;
    const end = closingBrace(text, at);
    if (end < 0) fail('it has no closing brace');
    const body = text.slice(at + 1, end);
    at = end;
    const attr = (decl: string, max: number): Float64Array | null => {
      const label = decl.split(' ').pop();
      const list = arrayIn(body, decl);
      if (!list) return null;
      if (list.close < 0) fail(`${label} has no closing bracket`);
      const words = new Words(body, list.open, list.close, isListSeparator);
      let n = 0;
      while (words.next()) if (++n > max) fail(`${label} holds more than ${max} values`);
      const values = new Float64Array(n);
      words.stop = list.open;
      for (let i = 0; words.next(); i++) {
        values[i] = words.number();
        // Finite as float32 too: every array here is stored as float32 or int32.
        if (!Number.isFinite(Math.fround(values[i]))) fail(`${label} holds a value that is not a finite number`);
      }
      return values;
    };
    const counts = attr('int[] curveVertexCounts', MAX_POINTS) ?? fail('no curveVertexCounts');
    const offsets = new Uint32Array(counts.length + 1);
    counts.forEach((c, i) => {
      // Checked before it is added: a lying count must not wrap the offsets.
      if (!Number.isInteger(c) || c < 1 || c > MAX_POINTS - offsets[i]) fail(`curveVertexCounts[${i}] is ${c}`);
      offsets[i + 1] = offsets[i] + c;
    });
    const total = offsets[counts.length];
    points += total;
    if (points > MAX_POINTS) fail(`the prims hold more than ${MAX_POINTS} points, more than this reader takes`);
    const pts = attr('point3f[] points', MAX_POINTS * 3) ?? fail('no points');
    if (pts.length !== total * 3) fail(`curveVertexCounts add up to ${total} points but there are ${pts.length / 3}`);
    const data: StrandData = { points: Float32Array.from(pts), offsets };
    const per = (decl: string, count: number, make: (a: Float64Array) => Float32Array | Int32Array) => {
      const a = attr(decl, count);
      if (!a) return undefined;
      if (a.length !== count) fail(`${decl.split(' ').pop()} holds ${a.length} values, expected ${count}`);
      return make(a);
    };
    const floats = (a: Float64Array) => Float32Array.from(a), ints = (a: Float64Array) => Int32Array.from(a);
    data.widths = per('float[] widths', total, floats) as Float32Array | undefined;
    data.rootUV = per('texCoord2f[] primvars:rootUV', counts.length * 2, floats) as Float32Array | undefined;
    data.regions = per('int[] primvars:region', counts.length, ints) as Int32Array | undefined;
    data.wisps = per('int[] primvars:wisp', counts.length, ints) as Int32Array | undefined;
    data.colors = per('color3f[] primvars:displayColor', total * 3, floats) as Float32Array | undefined;
    const pigment = PIGMENT_PRIMVARS.map((pv) => per(`float[] primvars:${pv}`, counts.length, floats));
    if (pigment.every((a) => a)) {
      data.pigment = new Float32Array(counts.length * 4);
      pigment.forEach((a, k) => a!.forEach((v, i) => { data.pigment![i * 4 + k] = v; }));
    }
    for (const k of ['widths', 'rootUV', 'regions', 'wisps', 'colors'] as const) if (data[k] === undefined) delete data[k];
    out.push({ name, data, guide: /uniform token purpose = "guide"/.test(body) });
  }
  if (!out.length) throw new StrandFileError(file, '', 'no BasisCurves prim');
  return out;
}

const PRIM = 'def BasisCurves "';

/** The index of the brace that closes the one at `open` (-1: none does), past strings and comments, in one pass. */
function closingBrace(text: string, open: number): number {
  let depth = 0;
  for (let i = open; i < text.length; i++) {
    const c = text[i];
    if (c === '{') depth++;
    else if (c === '}' && --depth === 0) return i;
    else if (c === '"' || c === "'") {
      for (i++; i < text.length && text[i] !== c; i++) if (text[i] === '\\') i++;
    } else if (c === '#') {
      const eol = text.indexOf('\n', i);
      i = eol < 0 ? text.length : eol;
    }
  }
  return -1;
}

function skipSpace(text: string, at: number): number {
  while (at < text.length && isSpace(text.charCodeAt(at))) at++;
  return at;
}

/** Where the values of `decl = [...]` lie in `body` (close -1: the bracket is never closed), or null where it has no such array. */
function arrayIn(body: string, decl: string): { open: number; close: number } | null {
  for (let at = body.indexOf(decl); at >= 0; at = body.indexOf(decl, at + 1)) {
    let i = skipSpace(body, at + decl.length);
    if (body[i] !== '=') continue;
    i = skipSpace(body, i + 1);
    if (body[i] !== '[') continue;
    return { open: i + 1, close: body.indexOf(']', i) };
  }
  return null;
}
