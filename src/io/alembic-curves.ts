/**
 * Strands as Alembic (.abc, Ogawa) ICurves: one linear, non-periodic ICurves
 * object a StrandData, points in the file's own units (Alembic has none; the
 * writer notes them in the archive metadata), static (one sample at time 0)
 * or animated (the points, and so the bounds, sampled once a frame; the
 * topology and attributes stay one sample, as they do not move).
 * Layout as lib/Alembic/AbcCoreOgawa writes it (AwImpl, OwData, CpwData,
 * WriteUtil): the archive's root group holds [file version, library version,
 * top object, archive metadata, time samplings, indexed metadata]; an object
 * group holds [properties, child objects..., child headers + 32 bytes of
 * hashes]; a compound property holds [sub-properties..., their headers]; a
 * sample is a data block of a 16-byte key then the values.
 *
 * Unreal's groom attributes follow "Alembic for Grooms" (Epic, groom schema
 * 1.5, dev.epicgames.com/documentation/en-us/unreal-engine/using-alembic-for-grooms-in-unreal-engine):
 * groom_version_major = 1 and groom_version_minor = 5 (int16, groom-wide:
 * scalars in the ICurves' .userProperties, where Unreal's importer reads
 * groom-wide attributes; in .arbGeomParams it would take them per strand),
 * and in .arbGeomParams groom_guide (int32, uniform: "int8/16/32,
 * constant/uniform", 1 = guide), groom_group_id (int32, uniform: 0, one
 * groom group; Unreal gives each group its own material, simulation and LOD,
 * so the wisps go in groom_clumpid, int32 uniform, instead), groom_root_uv
 * (float32[2], uniform), groom_width (float32, vertex) and groom_color
 * (float32[3], vertex: linear RGB). The strands' pigment goes beside them as
 * the uniform float32 melanin, melaninRedness, tipMelanin and
 * tipMelaninRedness (the USD primvars' names; Unreal leaves them).
 */
import { OgawaData, OgawaGroup, OgawaMemorySink, OgawaReader, OgawaWriter, writeOgawa, type OgawaChild, type OgawaSink } from './ogawa.ts';
import { checkStrandData, MAX_POINTS, strandCount, type StrandData } from './strand-data.ts';

export interface AlembicCurvesObject {
  /** The ICurves object's name under the archive's top (no '/'). */
  name: string;
  data: StrandData;
  /** Simulation guides (groom_guide = 1) rather than rendered strands. */
  guide: boolean;
  /**
   * For writeAlembicCurves: the points at each frame, each as long as
   * data.points, which they replace as P's samples. Every animated object has
   * as many frames; one without frames stands still.
   */
  frames?: Float32Array[];
}

/**
 * Writing options: `units` go in the archive metadata; an animated archive's
 * frame f is at f / fps seconds (Alembic counts time in seconds; Maya's and
 * Blender's exporters place frames so, and their importers set the scene's
 * frame range from it), frames numbered from `startFrame`.
 */
export interface AlembicCurvesOptions {
  units?: string;
  /** Frames a second, finite and above 0; default 24. */
  fps?: number;
  /** The first frame's number, finite; default 1 (Blender's and Maya's first frame). */
  startFrame?: number;
}

/** Alembic's plain-old-data codes (Alembic::Util::PlainOldDataType) that we use; POD_BYTES gives every code's size. */
const POD = { u8: 1, i8: 2, i16: 4, u32: 5, i32: 6, f32: 10, f64: 11 } as const;
const POD_BYTES = [1, 1, 1, 2, 2, 4, 4, 8, 8, 2, 4, 8];
/** What a geometry parameter may be stored as, for a reader. */
const NUMBERS = [POD.i8, POD.i16, POD.i32, POD.f32, POD.f64];
const POD_NAMES: Record<number, string> = { [POD.i16]: 'int16_t', [POD.i32]: 'int32_t', [POD.f32]: 'float32_t' };
/** Typed arrays for the PODs a reader accepts (64-bit ints, halves and strings are never asked for). */
const POD_ARRAYS: Record<number, new (b: ArrayBuffer | number) => ArrayLike<number>> = { 1: Uint8Array, 2: Int8Array, 4: Int16Array, 5: Uint32Array, 6: Int32Array, 10: Float32Array, 11: Float64Array };

const CURVES_SCHEMA = 'AbcGeom_Curve_v2';
/** The Alembic release whose layout this follows (1.8.12), stored where Alembic stores its own version. */
const LIBRARY_VERSION = 10812;
const MAX_NESTING = 256;

type Values = Uint8Array | Int16Array | Int32Array | Float32Array | Float64Array;
type Prop =
  | { name: string; meta: string; kind: 'compound'; props: Prop[] }
  | { name: string; meta: string; kind: 'scalar' | 'array'; pod: number; extent: number; values: Values; run?: SampleRun };

/**
 * Writes `objects` as one Alembic archive in memory, each an ICurves under the
 * top: static, or animated where any object has `frames` (then the archive
 * holds every frame at once: 80,000 strands of 25 points for 120 frames is
 * 2.9 GB of frames and as much file; AlembicCurvesWriter streams them instead).
 * Points, widths and root UVs go out as given (file units, noted as `units` in
 * the archive metadata when given). Throws a plain Error on inconsistent data,
 * names, frames or timing.
 */
export function writeAlembicCurves(objects: AlembicCurvesObject[], options: AlembicCurvesOptions = {}): Uint8Array {
  const animated = objects.filter((o) => o.frames);
  if (animated.length === 0) {
    checkArchive(objects, options);
    timing(options); // checked, though a static archive has no frames to time
    return writeOgawa(archiveTree(objects, options));
  }
  for (const o of animated) if (!Array.isArray(o.frames)) throw new Error(`alembic: object "${o.name}": frames is not an array (one Float32Array a frame)`);
  const count = animated[0].frames!.length;
  for (const o of animated) if (o.frames!.length !== count) throw new Error(`alembic: object "${o.name}": frames holds ${o.frames!.length} frames, object "${animated[0].name}" ${count}`);
  const sink = new OgawaMemorySink();
  const writer = new AlembicCurvesWriter(objects, sink, options);
  for (let k = 0; k < count; k++) writer.addFrame(objects.map((o) => o.frames?.[k] ?? o.data.points));
  writer.finish();
  return sink.bytes();
}

/**
 * An animated Alembic archive written a frame at a time through `sink`, so
 * that only the current frame (and the one before, to spot a repeat) is in
 * memory: each frame's points and bounds go out as data blocks when added,
 * the topology, attributes and groups at finish(), as AbcCoreOgawa writes
 * them. The time sampling is uniform: 1 / fps a sample, from startFrame / fps.
 * A sample equal to the one before is not stored again (Alembic's repeats),
 * so an object that stands still costs one sample.
 *
 * To stream to a file (Node): `const fd = openSync(tmp, 'w')`, a sink
 * `{ write: (b, at) => writeSync(fd, b, 0, b.length, at) }`, addFrame per
 * frame, finish(), closeSync(fd), then rename tmp into place. Until finish()
 * the file is marked unfinished, and Alembic readers refuse it.
 */
export class AlembicCurvesWriter {
  private readonly ogawa: OgawaWriter;
  private readonly runs: { P: SampleRun; bounds: SampleRun }[];
  private readonly timing: Timing;
  private count = 0;
  private done = false;
  /** What the sink threw, if it did: the file is then incomplete, and the writer refuses to go on. */
  private broken: unknown;

  /**
   * Checks `objects` (their topology and attributes, written at finish(), so
   * kept as they are until then; their frames are not looked at) and the
   * options, then writes the file's unfinished header.
   */
  constructor(private readonly objects: readonly AlembicCurvesObject[], sink: OgawaSink, private readonly options: AlembicCurvesOptions = {}) {
    checkArchive(objects, options);
    this.timing = timing(options);
    this.runs = objects.map(() => ({ P: new SampleRun(this.timing.index), bounds: new SampleRun(this.timing.index) }));
    this.ogawa = new OgawaWriter(sink);
  }

  /** Frames added so far. */
  get frames(): number {
    return this.count;
  }

  /**
   * Writes the next frame: positions[i] holds object i's points (in the file's
   * units, as long as its data.points, every value finite). A bad frame
   * throws before anything is written, and the writer stays as it was.
   */
  addFrame(positions: readonly Float32Array[]): void {
    this.usable();
    if (this.done) throw new Error('alembic: addFrame after finish');
    if (positions.length !== this.objects.length) throw new Error(`alembic: frame ${this.count}: ${positions.length} position arrays for ${this.objects.length} objects`);
    positions.forEach((p, i) => checkFrame(p, this.objects[i], this.count));
    this.writing(() => positions.forEach((p, i) => {
      this.runs[i].P.add(bytesOf(p), this.ogawa);
      this.runs[i].bounds.add(bytesOf(bounds(p)), this.ogawa);
    }));
    this.count++;
  }

  /** Writes the topology, attributes, groups and header: the archive is complete. Needs at least one frame. */
  finish(): void {
    this.usable();
    if (this.done) throw new Error('alembic: finish called twice');
    if (this.count === 0) throw new Error('alembic: no frames: an animated archive needs at least one (addFrame)');
    this.writing(() => this.ogawa.finish(archiveTree(this.objects, this.options, { runs: this.runs, timing: this.timing })));
    this.done = true;
  }

  private usable(): void {
    if (this.broken !== undefined) throw new Error(`alembic: the sink failed earlier (${String(this.broken)}), so the file is incomplete`, { cause: this.broken });
  }

  // A sink that throws leaves part of a frame written: nothing after it could be trusted.
  private writing(write: () => void): void {
    try {
      write();
    } catch (e) {
      this.broken = e;
      throw e;
    }
  }
}

/** Names, strand data and units, as every archive needs them. */
function checkArchive(objects: readonly AlembicCurvesObject[], options: AlembicCurvesOptions): void {
  const names = new Set<string>();
  for (const o of objects) {
    checkStrandData(o.data);
    if (!o.name || o.name.includes('/') || names.has(o.name)) throw new Error(`alembic: object name "${o.name}" is empty, has a '/' or is used twice`);
    names.add(o.name);
  }
  if (options.units !== undefined && /[;=]/.test(options.units)) throw new Error('alembic: units may not hold ";" or "="');
}

function checkFrame(p: Float32Array, o: AlembicCurvesObject, k: number): void {
  if (!(p instanceof Float32Array)) throw new Error(`alembic: object "${o.name}": frame ${k} is not a Float32Array`);
  if (p.length !== o.data.points.length) throw new Error(`alembic: object "${o.name}": frame ${k} holds ${p.length} numbers, its points ${o.data.points.length}`);
  for (let i = 0; i < p.length; i++) if (!Number.isFinite(p[i])) throw new Error(`alembic: object "${o.name}": frame ${k}: value ${i} is ${p[i]}`);
}

/** A uniform time sampling and its index in the archive: 0 where it is Alembic's default (1 s a sample from 0), which AwImpl does not store twice. */
interface Timing {
  timePerCycle: number;
  startTime: number;
  index: number;
}

function timing({ fps = 24, startFrame = 1 }: AlembicCurvesOptions): Timing {
  if (typeof fps !== 'number' || !Number.isFinite(fps) || fps <= 0) throw new Error(`alembic: fps is ${String(fps)}, expected a finite number above 0`);
  if (typeof startFrame !== 'number' || !Number.isFinite(startFrame)) throw new Error(`alembic: startFrame is ${String(startFrame)}, expected a finite number`);
  const timePerCycle = 1 / fps, startTime = startFrame / fps;
  return { timePerCycle, startTime, index: timePerCycle === 1 && startTime === 0 ? 0 : 1 };
}

/**
 * The archive's root group: [file version, library version, top object,
 * archive metadata, time samplings, indexed metadata]. Static, or with the
 * points and bounds of each object sampled over time as `motion` holds them.
 */
function archiveTree(objects: readonly AlembicCurvesObject[], options: AlembicCurvesOptions, motion?: { runs: { P: SampleRun; bounds: SampleRun }[]; timing: Timing }): OgawaGroup {
  const table = new MetaTable();
  const curves = objects.map((o, i) => objectGroup(curvesProps(o, motion?.runs[i]), table));
  const top = new OgawaGroup([new OgawaGroup(), ...curves.map((c) => c.group), objectHeaders(objects.map((o) => o.name), curves, table)]);
  const archiveMeta = metadata({ _ai_Application: 'Coif', units: options.units ?? '' });
  // Alembic's default sampling (uniform, 1 s a cycle, from 0) first, then the frames'; each with the most samples a property holds on it.
  const samplings = [{ timePerCycle: 1, startTime: 0, max: 1 }];
  if (motion) {
    const max = Math.max(0, ...motion.runs.flatMap((r) => [r.P.samples, r.bounds.samples]));
    if (motion.timing.index === 0) samplings[0].max = Math.max(1, max);
    else samplings.push({ ...motion.timing, max });
  }
  const times = new DataView(new ArrayBuffer(24 * samplings.length));
  samplings.forEach((t, i) => {
    times.setUint32(24 * i, t.max, true);
    times.setFloat64(24 * i + 4, t.timePerCycle, true);
    times.setUint32(24 * i + 12, 1, true); // one stored time: uniform sampling
    times.setFloat64(24 * i + 16, t.startTime, true);
  });
  return new OgawaGroup([
    new OgawaData(new Uint8Array(new Int32Array([0]).buffer)), // AbcCoreOgawa file version
    new OgawaData(new Uint8Array(new Int32Array([LIBRARY_VERSION]).buffer)),
    top,
    new OgawaData(utf8.encode(archiveMeta)),
    new OgawaData(new Uint8Array(times.buffer)),
    table.data(),
  ]);
}

/**
 * One property's samples over time, stored as they come as ApwImpl and SpwImpl
 * store them: a sample equal to the one before is held back, and stored (by
 * reference to the last one written) only once a change follows; so samples
 * 0 and firstChanged..lastChanged are stored, and later ones repeat the last.
 */
class SampleRun {
  count = 0;
  firstChanged = 0;
  lastChanged = 0;
  readonly stored: OgawaChild[] = [];
  /** Every sample's key, repeats included: the property's hash covers them all. */
  readonly keys: Uint8Array[] = [];
  private previous = new Uint8Array(0);

  constructor(readonly timeSampling: number) {}

  /** The sample count Alembic records as the most this property holds on its time sampling: 1 when it never changed. */
  get samples(): number {
    return this.lastChanged === 0 ? Math.min(this.count, 1) : this.count;
  }

  add(bytes: Uint8Array, ogawa: OgawaWriter): void {
    if (this.count > 0 && sameBytes(bytes, this.previous)) {
      this.keys.push(this.keys[this.keys.length - 1]);
      this.count++;
      return;
    }
    if (this.firstChanged !== 0) for (let i = this.lastChanged + 1; i < this.count; i++) this.stored.push(this.stored[this.stored.length - 1]);
    const key = digest([bytes]);
    // An empty array is the shared empty block, keyless (AwImpl seeds its sample map so).
    this.stored.push(ogawa.data(bytes.length === 0 ? new OgawaData() : new OgawaData(key, bytes)));
    this.keys.push(key);
    if (this.firstChanged === 0) this.firstChanged = this.count;
    this.lastChanged = this.count;
    if (this.previous.length !== bytes.length) this.previous = new Uint8Array(bytes.length);
    this.previous.set(bytes);
    this.count++;
  }
}

const bytesOf = (a: Values) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);

function sameBytes(a: Uint8Array, b: Uint8Array): boolean {
  if (a.length !== b.length) return false;
  // Word by word where both are aligned (typed arrays' bytes are), else byte by byte.
  const wide = a.length % 4 === 0 && a.byteOffset % 4 === 0 && b.byteOffset % 4 === 0;
  const x = wide ? new Uint32Array(a.buffer, a.byteOffset, a.length / 4) : a, y = wide ? new Uint32Array(b.buffer, b.byteOffset, b.length / 4) : b;
  for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
  return true;
}

/**
 * The ICurves schema's properties for one object, named and typed as OCurves
 * and OGeomParam write them; with `motion`, P and .selfBnds take their samples
 * from it.
 */
function curvesProps({ data, guide }: AlembicCurvesObject, motion?: { P: SampleRun; bounds: SampleRun }): Prop[] {
  const n = strandCount(data);
  const counts = new Int32Array(n);
  for (let i = 0; i < n; i++) counts[i] = data.offsets[i + 1] - data.offsets[i];
  const geom: Prop[] = [
    { name: '.selfBnds', meta: metadata({ interpretation: 'box' }), kind: 'scalar', pod: POD.f64, extent: 6, values: bounds(data.points), run: motion?.bounds },
    { name: 'P', meta: metadata({ geoScope: 'vtx', interpretation: 'point' }), kind: 'array', pod: POD.f32, extent: 3, values: data.points, run: motion?.P },
    { name: 'nVertices', meta: '', kind: 'array', pod: POD.i32, extent: 1, values: counts },
    // type linear (1), wrap non-periodic (0), basis none (0), the basis again (OCurves repeats it).
    { name: 'curveBasisAndType', meta: '', kind: 'scalar', pod: POD.u8, extent: 4, values: new Uint8Array([1, 0, 0, 0]) },
  ];
  const arb: Prop[] = [
    geomParam('groom_guide', 'uni', POD.i32, 1, new Int32Array(n).fill(guide ? 1 : 0)),
    geomParam('groom_group_id', 'uni', POD.i32, 1, new Int32Array(n)),
  ];
  if (data.wisps) arb.push(geomParam('groom_clumpid', 'uni', POD.i32, 1, data.wisps));
  if (data.rootUV) {
    geom.push(geomParam('uv', 'uni', POD.f32, 2, data.rootUV));
    arb.push(geomParam('groom_root_uv', 'uni', POD.f32, 2, data.rootUV));
  }
  if (data.widths) {
    geom.push(geomParam('width', 'vtx', POD.f32, 1, data.widths));
    arb.push(geomParam('groom_width', 'vtx', POD.f32, 1, data.widths));
  }
  if (data.colors) arb.push(geomParam('groom_color', 'vtx', POD.f32, 3, data.colors, 'rgb'));
  const pigment = data.pigment;
  if (pigment) PIGMENT_PARAMS.forEach((name, k) => arb.push(geomParam(name, 'uni', POD.f32, 1, Float32Array.from({ length: n }, (_, i) => pigment[i * 4 + k]))));
  const user: Prop[] = [
    { name: 'groom_version_major', meta: '', kind: 'scalar', pod: POD.i16, extent: 1, values: new Int16Array([1]) },
    { name: 'groom_version_minor', meta: '', kind: 'scalar', pod: POD.i16, extent: 1, values: new Int16Array([5]) },
  ];
  geom.push({ name: '.arbGeomParams', meta: '', kind: 'compound', props: arb }, { name: '.userProperties', meta: '', kind: 'compound', props: user });
  return [{ name: '.geom', meta: metadata({ schema: CURVES_SCHEMA, schemaBaseType: 'AbcGeom_GeomBase_v1' }), kind: 'compound', props: geom }];
}

/** StrandData.pigment's four numbers a strand, as the uniform parameters they are written as. */
const PIGMENT_PARAMS = ['melanin', 'melaninRedness', 'tipMelanin', 'tipMelaninRedness'] as const;

/** A non-indexed geometry parameter: an array property with OTypedGeomParam's metadata (V2f reads as "vector", C3f as "rgb"). */
function geomParam(name: string, scope: 'uni' | 'vtx', pod: number, extent: number, values: Values, interpretation = extent === 2 ? 'vector' : ''): Prop {
  const meta = metadata({ arrayExtent: '1', geoScope: scope, interpretation, isGeomParam: 'true', podExtent: String(extent), podName: POD_NAMES[pod] });
  return { name, meta, kind: 'array', pod, extent, values };
}

/** Imath's Box3d of the points: min then max, or Imath's empty box (max < min) for no points. */
function bounds(points: Float32Array): Float64Array {
  const b = new Float64Array([Number.MAX_VALUE, Number.MAX_VALUE, Number.MAX_VALUE, -Number.MAX_VALUE, -Number.MAX_VALUE, -Number.MAX_VALUE]);
  for (let i = 0; i < points.length; i++) {
    const k = i % 3;
    b[k] = Math.min(b[k], points[i]);
    b[k + 3] = Math.max(b[k + 3], points[i]);
  }
  return b;
}

/** Alembic metadata, "key=value;..." in key order with empty values left out (Util::TokenMap). */
function metadata(pairs: Record<string, string>): string {
  return Object.keys(pairs).sort().filter((k) => pairs[k] !== '').map((k) => `${k}=${pairs[k]}`).join(';');
}

/** Short metadata strings are stored once, in the archive's table, and referred to by index (MetaDataMap). */
class MetaTable {
  private readonly strings = new Map<string, number>();
  /** 0: empty; 1..254: a table entry; 255: written inline. */
  index(meta: string): number {
    if (meta === '') return 0;
    if (utf8.encode(meta).length >= 256) return 255;
    let i = this.strings.get(meta);
    if (i === undefined && this.strings.size < 254) this.strings.set(meta, (i = this.strings.size + 1));
    return i ?? 255;
  }
  data(): OgawaData {
    const out = new Bytes();
    for (const s of this.strings.keys()) out.string(s, 0);
    return new OgawaData(out.done());
  }
}

interface Written {
  group: OgawaGroup;
  /** 16 bytes standing for the content, which readers compare to spot equal objects or properties. */
  hash: Uint8Array;
}

/** An object without children: its property group, then the (empty) child headers and the two hashes. */
function objectGroup(props: Prop[], table: MetaTable): Written {
  const p = compoundGroup(props, table);
  return { group: new OgawaGroup([p.group, new OgawaData(p.hash, new Uint8Array(16))]), hash: p.hash };
}

/** The top object's child headers (name, metadata index) and its hashes (properties: none; children). */
function objectHeaders(names: string[], children: Written[], table: MetaTable): OgawaData {
  const out = new Bytes();
  const meta = metadata({ schema: CURVES_SCHEMA, schemaBaseType: 'AbcGeom_GeomBase_v1', schemaObjTitle: `${CURVES_SCHEMA}:.geom` });
  for (const name of names) {
    out.string(name, 2);
    const i = table.index(meta);
    out.uint(i, 0);
    if (i === 255) out.string(meta, 2);
  }
  return new OgawaData(out.done(), new Uint8Array(16), digest(children.map((c) => c.hash)));
}

function compoundGroup(props: Prop[], table: MetaTable): Written {
  if (props.length === 0) return { group: new OgawaGroup(), hash: new Uint8Array(16) };
  const headers = new Bytes();
  const children = props.map((p) => {
    const at = headers.length;
    propertyHeader(headers, p, table);
    const w = p.kind === 'compound' ? compoundGroup(p.props, table) : sampleGroup(p);
    return { group: w.group, hash: digest([headers.bytes(at), w.hash]) };
  });
  const data = headers.done();
  return { group: new OgawaGroup([...children.map((c) => c.group), new OgawaData(data)]), hash: digest([data, ...children.map((c) => c.hash)]) };
}

/**
 * The samples: each the key (a digest of the values) and the values, written
 * here or (a run's) already; an array adds each sample's dimensions, left
 * empty as Alembic does for rank 1.
 */
function sampleGroup(p: Prop & { kind: 'scalar' | 'array' }): Written {
  if (p.run) {
    const dims = p.kind === 'array' ? [new OgawaData()] : [];
    return { group: new OgawaGroup(p.run.stored.flatMap((s) => [s, ...dims])), hash: digest(p.run.keys) };
  }
  const bytes = bytesOf(p.values);
  const key = digest([bytes]);
  // An empty array is the shared empty block, keyless (AwImpl seeds its sample map so).
  const sample = bytes.length === 0 ? new OgawaData() : new OgawaData(key, bytes);
  return { group: new OgawaGroup(p.kind === 'array' ? [sample, new OgawaData()] : [sample]), hash: key };
}

/**
 * WritePropertyInfo's packing: a u32 of bit fields (property type, size hint,
 * POD, extent, metadata index, and how the samples change), then the sample
 * count, the first and last changed samples where they are not the obvious
 * ones, the time sampling where it is not the default, the name and inline
 * metadata, in 1, 2 or 4 bytes as the hint says.
 */
function propertyHeader(out: Bytes, p: Prop, table: MetaTable): void {
  const run = p.kind === 'compound' ? undefined : p.run;
  const samples = p.kind === 'compound' ? 0 : run?.count ?? 1, first = run?.firstChanged ?? 0, last = run?.lastChanged ?? 0, ts = run?.timeSampling ?? 0;
  const longest = Math.max(utf8.encode(p.name).length, utf8.encode(p.meta).length, samples, ts, 1);
  const hint = longest < 256 ? 0 : longest < 65536 ? 1 : 2;
  const metaIndex = table.index(p.meta);
  let info = (hint << 2) | (metaIndex << 20);
  // Every change is explicit unless the samples are one constant (0x800) or change from sample 1 to the last.
  const changes = first === 0 && last === 0 ? 0x800 : first !== 1 || last !== samples - 1 ? 0x200 : 0;
  if (p.kind !== 'compound') {
    const scalarLike = p.kind === 'scalar' || p.values.length === p.extent;
    info |= (p.kind === 'scalar' ? 1 : 2) | (scalarLike ? 1 : 0) | (p.pod << 4) | (p.extent << 12);
    info |= 0x400 | changes | (ts !== 0 ? 0x100 : 0); // 0x400: the same size in every sample
  }
  out.uint(info >>> 0, 2);
  if (p.kind !== 'compound') {
    out.uint(samples, hint);
    if (changes === 0x200) {
      out.uint(first, hint);
      out.uint(last, hint);
    }
    if (ts !== 0) out.uint(ts, hint);
  }
  out.string(p.name, hint);
  if (metaIndex === 255) out.string(p.meta, hint);
}

const utf8 = new TextEncoder();
const fromUtf8 = new TextDecoder();

/** A growing byte string of little-endian unsigned ints (1, 2 or 4 bytes for size hints 0, 1, 2) and raw bytes. */
class Bytes {
  private buf = new Uint8Array(256);
  length = 0;
  uint(v: number, hint: number): void {
    const n = 1 << hint;
    this.grow(n);
    for (let i = 0; i < n; i++) this.buf[this.length++] = (v >>> (8 * i)) & 0xff;
  }
  raw(b: Uint8Array): void {
    this.grow(b.length);
    this.buf.set(b, this.length);
    this.length += b.length;
  }
  string(s: string, hint: number): void {
    const b = utf8.encode(s);
    this.uint(b.length, hint);
    this.raw(b);
  }
  bytes(from: number): Uint8Array {
    return this.buf.slice(from, this.length);
  }
  done(): Uint8Array {
    return this.bytes(0);
  }
  private grow(n: number): void {
    if (this.length + n <= this.buf.length) return;
    const next = new Uint8Array(Math.max(this.buf.length * 2, this.length + n));
    next.set(this.buf);
    this.buf = next;
  }
}

/**
 * A 128-bit digest: four FNV-1a lanes with their own primes, mixed at the end.
 * Alembic keys samples with MD5 and objects with SpookyHash, but readers only
 * compare keys for equality (to share samples, to spot instances), so any
 * well-spread 128 bits do; nothing recomputes them.
 */
function digest(parts: Uint8Array[]): Uint8Array {
  let a = 0x811c9dc5, b = 0x9e3779b9, c = 0x85ebca6b, d = 0xc2b2ae35;
  for (const p of parts) {
    for (let i = 0; i < p.length; i++) {
      const x = p[i];
      a = Math.imul(a ^ x, 0x01000193);
      b = Math.imul(b ^ x, 0x5bd1e995);
      c = Math.imul(c ^ x, 0x27d4eb2f);
      d = Math.imul(d ^ x, 0x165667b1);
    }
  }
  const mix = (h: number, k: number) => {
    h ^= k;
    h = Math.imul(h ^ (h >>> 16), 0x85ebca6b);
    h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35);
    return (h ^ (h >>> 16)) >>> 0;
  };
  return new Uint8Array(new Uint32Array([mix(a, d), mix(b, a), mix(c, b), mix(d, c)]).buffer);
}

// ---------------------------------------------------------------------------
// Reading

/**
 * An archive being read: its file, its indexed metadata, and what its samples
 * have cost so far. Objects may point at one data block (Alembic stores equal
 * samples once), and each copies it: the bytes and points of all objects
 * together are capped, or a small file could ask for gigabytes.
 */
interface Archive {
  o: OgawaReader;
  table: Map<string, string>[];
  /** Bytes of sample data copied out so far, and the most allowed: twice the file's size. */
  read: number;
  budget: number;
  /** Points of all curve objects so far. */
  points: number;
}

interface PropHeader {
  name: string;
  meta: Map<string, string>;
  kind: 'compound' | 'scalar' | 'array';
  pod: number;
  extent: number;
  /** Alembic's sample count, the samples that changed (0 and 0: all are one) and the time sampling's index. */
  samples: number;
  firstChanged: number;
  lastChanged: number;
  timeSampling: number;
  at: OgawaChild;
  /** The property group's children, once opened (a group is opened once). */
  kids?: OgawaChild[];
}

/** How an object's points move: their sample count and time sampling. */
export interface AlembicCurvesMotion {
  /** Time samples of the points: 1 for a static object. */
  samples: number;
  /** Seconds from one sample to the next: 1 / fps for a uniform sampling (as Coif writes), 1 for Alembic's default. */
  timePerCycle: number;
  /** Seconds of sample 0. */
  startTime: number;
}

/** An Alembic file's curves, with their motion. */
export interface AlembicCurvesArchive {
  /** Every ICurves object at sample 0, as readAlembicCurves gives them. */
  objects: AlembicCurvesObject[];
  /** How objects[i]'s points move. */
  motion: AlembicCurvesMotion[];
  /**
   * objects[i]'s points at time sample `sample` (0 to its samples - 1), read
   * out of the file now, so that a caller holds one frame at a time. Throws
   * StrandFileError on a malformed sample, RangeError on an index out of range.
   */
  positions(object: number, sample: number): Float32Array;
}

/**
 * Reads every ICurves object (schema "AbcGeom_Curve_v2") in an Alembic (Ogawa)
 * file, at sample 0: points (the control points, whatever the basis) and
 * counts, widths, root UVs (groom_root_uv, else uv), wisps (groom_clumpid),
 * colours (groom_color, per point or per curve), pigment, and the guide flag (every curve has groom_guide = 1). Values are in the file's
 * units. Throws StrandFileError naming the byte and the reason on anything malformed.
 */
export function readAlembicCurves(bytes: Uint8Array, file: string): AlembicCurvesObject[] {
  return openAlembicCurves(bytes, file).objects;
}

/** readAlembicCurves, and how each object's points move over the file's time samples, one sample at a time. */
export function openAlembicCurves(bytes: Uint8Array, file: string): AlembicCurvesArchive {
  const o = new OgawaReader(bytes, file);
  const root = o.children(o.root);
  const shape = 'DDGDDD'; // Data or Group, child by child
  if (root.length < 6 || [...shape].some((k, i) => root[i].isData !== (k === 'D'))) o.fail(o.root.pos, 'not an Alembic archive: the root group lacks versions, top object, metadata and time samplings');
  const version = new Cursor(o, root[0]);
  if (version.left() !== 4 || version.uint(2) !== 0) o.fail(root[0].pos, 'unsupported AbcCoreOgawa file version');
  const table = metaTable(o, root[5]);
  const samplings = timeSamplings(o, root[4]);
  const a: Archive = { o, table, read: 0, budget: 2 * bytes.length, points: 0 };
  const found: Found[] = [];
  walk(a, root[2], '', false, 0, found);
  const motion = found.map(({ P }): AlembicCurvesMotion => {
    // The archive's first time sampling may be left out: it is Alembic's default.
    const t = samplings[P.timeSampling] ?? (P.timeSampling === 0 ? { timePerCycle: 1, startTime: 0 } : o.fail(P.at.pos, `P refers to time sampling ${P.timeSampling}, the archive has ${samplings.length}`));
    return { samples: P.samples, ...t };
  });
  return {
    objects: found.map((f) => f.object),
    motion,
    positions(object, k) {
      if (!Number.isInteger(object) || object < 0 || object >= found.length) throw new RangeError(`alembic: object ${object} is not one of the ${found.length} curve objects`);
      const { P, object: { name, data } } = found[object];
      if (!Number.isInteger(k) || k < 0 || k >= P.samples) throw new RangeError(`alembic: sample ${k} of "${name}" is not one of its ${P.samples} samples`);
      // A sample is at most the file's size: each call gets its own budget.
      const points = sample({ ...a, read: 0 }, P, [POD.f32], 3, k) as Float32Array;
      if (points.length !== data.points.length) o.fail(P.at.pos, `"${name}": P's sample ${k} holds ${points.length / 3} points, sample 0 ${data.points.length / 3}`);
      return points;
    },
  };
}

/** A curves object read, and its points' property, for reading more of their samples. */
interface Found {
  object: AlembicCurvesObject;
  P: PropHeader;
}

/** The archive's time samplings (AwImpl: u32 most samples, f64 time per cycle, u32 n, n f64 stored times each), uniform or not: their time per cycle and first time. */
function timeSamplings(o: OgawaReader, d: OgawaChild): { timePerCycle: number; startTime: number }[] {
  const c = new Cursor(o, d);
  const out = [];
  while (c.left() > 0) {
    const at = c.at;
    c.uint(2); // the most samples a property holds on it
    const timePerCycle = c.f64(), stored = c.uint(2);
    if (stored < 1 || stored > c.left() / 8) o.fail(at, `time sampling ${out.length} claims ${stored} stored times`);
    const startTime = c.f64();
    c.skip(8 * (stored - 1));
    if (!Number.isFinite(timePerCycle) || !Number.isFinite(startTime)) o.fail(at, `time sampling ${out.length} has a time of ${timePerCycle} / ${startTime}`);
    out.push({ timePerCycle, startTime });
  }
  return out;
}

/** An object group: its own curves (if it is one), then its children, depth first. */
function walk(a: Archive, g: OgawaChild, name: string, isCurves: boolean, depth: number, out: Found[]): void {
  const o: OgawaReader = a.o; // typed, so that o.fail narrows
  if (depth > MAX_NESTING) o.fail(g.pos, `objects nest deeper than ${MAX_NESTING}`);
  const kids = o.children(g);
  if (isCurves) {
    if (kids.length === 0 || kids[0].isData) o.fail(g.pos, `ICurves "${name}" has no properties`);
    out.push(readCurves(a, kids[0], name));
  }
  if (kids.length === 0) return;
  const last = kids[kids.length - 1];
  if (!last.isData) o.fail(g.pos, 'object group does not end with its child headers');
  const c = new Cursor(o, last);
  c.end -= 32; // the properties and children hashes
  for (let i = 0; c.left() > 0; i++) {
    const child = c.text(c.uint(2), 'object name');
    const meta = c.meta(a.table, c.uint(0), 2);
    if (i + 1 >= kids.length - 1 || kids[i + 1].isData) o.fail(g.pos, `object "${child}" has no group`);
    walk(a, kids[i + 1], child, meta.get('schema') === CURVES_SCHEMA, depth + 1, out);
  }
}

function readCurves(a: Archive, propsGroup: OgawaChild, name: string): Found {
  const o: OgawaReader = a.o;
  const geomHeader = properties(a, propsGroup).get('.geom');
  if (geomHeader?.kind !== 'compound') o.fail(propsGroup.pos, `ICurves "${name}" has no .geom compound`);
  const geom = properties(a, geomHeader.at);
  const P = geom.get('P'), counts = geom.get('nVertices');
  if (!P || !counts) o.fail(geomHeader.at.pos, `ICurves "${name}" lacks P or nVertices`);
  const points = sample(a, P, [POD.f32], 3) as Float32Array;
  const nVertices = sample(a, counts, [POD.i32], 1);
  const nPoints = points.length / 3, n = nVertices.length;
  a.points += nPoints;
  if (a.points > MAX_POINTS) o.fail(P.at.pos, `the curve objects hold more than ${MAX_POINTS} points`);
  const offsets = new Uint32Array(n + 1);
  for (let i = 0; i < n; i++) {
    if (nVertices[i] < 0 || offsets[i] + nVertices[i] > nPoints) o.fail(counts.at.pos, `nVertices[${i}] = ${nVertices[i]} runs past the ${nPoints} points`);
    offsets[i + 1] = offsets[i] + nVertices[i];
  }
  if (offsets[n] !== nPoints) o.fail(counts.at.pos, `nVertices add up to ${offsets[n]} points, P holds ${nPoints}`);
  const data: StrandData = { points, offsets };
  const arb = geom.get('.arbGeomParams')?.kind === 'compound' ? properties(a, geom.get('.arbGeomParams')!.at) : new Map<string, PropHeader>();
  const width = geom.get('width') ?? arb.get('groom_width');
  if (width) data.widths = Float32Array.from(spread(a, width, 1, offsets, 'point'));
  const uv = arb.get('groom_root_uv') ?? geom.get('uv');
  if (uv) data.rootUV = Float32Array.from(spread(a, uv, 2, offsets, 'curve'));
  const clump = arb.get('groom_clumpid');
  if (clump) data.wisps = Int32Array.from(spread(a, clump, 1, offsets, 'curve'));
  const color = arb.get('groom_color');
  if (color) data.colors = Float32Array.from(spread(a, color, 3, offsets, 'point'));
  const pigment = PIGMENT_PARAMS.map((k) => arb.get(k));
  if (pigment.every((h) => h)) {
    data.pigment = new Float32Array(n * 4);
    pigment.forEach((h, k) => Array.from(spread(a, h!, 1, offsets, 'curve')).forEach((v, i) => { data.pigment![i * 4 + k] = v; }));
  }
  const guides = arb.get('groom_guide');
  return { object: { name, data, guide: n > 0 && !!guides && Array.from(spread(a, guides, 1, offsets, 'curve')).every((g) => g !== 0) }, P };
}

/**
 * A geometry parameter (plain, or indexed: a compound of .vals and .indices)
 * spread over curves or points, from one value (constant scope), one a curve
 * (uniform) or, for points, one a point (vertex, varying). The count decides:
 * the scope adds nothing a reader can trust more.
 */
function spread(a: Archive, h: PropHeader, extent: number, offsets: Uint32Array, to: 'curve' | 'point'): ArrayLike<number> {
  const o: OgawaReader = a.o;
  let values: ArrayLike<number>;
  if (h.kind === 'compound') {
    const parts = properties(a, h.at);
    const vals = parts.get('.vals'), indices = parts.get('.indices');
    if (!vals || !indices) o.fail(h.at.pos, `${h.name} is a compound without .vals and .indices`);
    const v = sample(a, vals, NUMBERS, extent), idx = sample(a, indices, [POD.u32], 1);
    const expanded = new Float64Array(idx.length * extent);
    for (let i = 0; i < idx.length; i++) {
      if (idx[i] >= v.length / extent) o.fail(indices.at.pos, `${h.name}.indices[${i}] = ${idx[i]} is beyond its ${v.length / extent} values`);
      for (let k = 0; k < extent; k++) expanded[i * extent + k] = v[idx[i] * extent + k];
    }
    values = expanded;
  } else values = sample(a, h, NUMBERS, extent);
  const count = values.length / extent, n = offsets.length - 1, points = offsets[n];
  if (count === (to === 'point' ? points : n)) return values;
  const out = new Float64Array((to === 'point' ? points : n) * extent);
  if (count === 1) {
    for (let i = 0; i < out.length; i++) out[i] = values[i % extent];
  } else if (to === 'point' && count === n) {
    for (let s = 0; s < n; s++) for (let p = offsets[s]; p < offsets[s + 1]; p++) for (let k = 0; k < extent; k++) out[p * extent + k] = values[s * extent + k];
  } else o.fail(h.at.pos, `${h.name} holds ${count} values for ${n} curves and ${points} points`);
  return out;
}

/** Sample `index` of a numeric scalar or array property, as a typed array of its own POD, `extent` numbers an element. */
function sample(a: Archive, h: PropHeader, pods: readonly number[], extent: number, index = 0): ArrayLike<number> {
  const o: OgawaReader = a.o;
  if (h.kind === 'compound' || !pods.includes(h.pod) || h.extent !== extent) o.fail(h.at.pos, `${h.name} is not a ${extent}-wide array of the expected type`);
  if (h.samples < 1) o.fail(h.at.pos, `${h.name} has no samples`);
  const kids = (h.kids ??= o.children(h.at));
  // Foundation.h's verifyIndex: samples before the first change and after the last are not stored again; an array's samples come with their dimensions.
  const { firstChanged: first, lastChanged: last } = h;
  const stored = index < first || (first === 0 && last === 0) ? 0 : index >= last ? last - first + 1 : index - first + 1;
  const child = stored * (h.kind === 'array' ? 2 : 1);
  if (child >= kids.length || !kids[child].isData) o.fail(h.at.pos, `${h.name} has no data for sample ${index}`);
  const block = o.data(kids[child]), width = POD_BYTES[h.pod] * extent;
  const Typed = POD_ARRAYS[h.pod];
  if (block.length === 0) return new Typed(0);
  if (block.length < 16 || (block.length - 16) % width !== 0) o.fail(kids[child].pos, `${h.name}'s sample is ${block.length} bytes, not a 16-byte key and whole ${width}-byte values`);
  a.read += block.length;
  if (a.read > a.budget) o.fail(kids[child].pos, `the samples read add up to more than ${a.budget} bytes, twice the file's size: objects share one sample over and over`);
  // Copied (a Buffer's slice would not be), as the view may be unaligned; Alembic is little-endian, like every host we run on.
  const values = new Typed(new Uint8Array(block.subarray(16)).buffer);
  if (h.pod === POD.f32 || h.pod === POD.f64) {
    for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) o.fail(kids[child].pos + 16 + i * POD_BYTES[h.pod], `${h.name}: value ${i} is ${values[i]}`);
  }
  return values;
}

/** The property headers of a compound property group, by name, each with its group. */
function properties({ o, table }: Archive, g: OgawaChild): Map<string, PropHeader> {
  const out = new Map<string, PropHeader>();
  const kids = o.children(g);
  if (kids.length === 0) return out;
  const last = kids[kids.length - 1];
  if (!last.isData) o.fail(g.pos, 'compound property does not end with its headers');
  const c = new Cursor(o, last);
  for (let i = 0; c.left() > 0; i++) {
    const start = c.at;
    const info = c.uint(2);
    const type = info & 3, hint = (info >> 2) & 3;
    if (hint === 3) o.fail(start, 'property header has an invalid size hint');
    if (i >= kids.length - 1 || kids[i].isData) o.fail(start, `property ${i} has no group`);
    const h: PropHeader = { name: '', meta: new Map(), kind: type === 0 ? 'compound' : type === 1 ? 'scalar' : 'array', pod: (info >> 4) & 0xf, extent: (info >> 12) & 0xff, samples: 0, firstChanged: 0, lastChanged: 0, timeSampling: 0, at: kids[i] };
    if (h.kind !== 'compound') {
      if (h.pod > 13) o.fail(start, `property header has an unknown data type ${h.pod}`);
      h.samples = c.uint(hint);
      // The changed samples are written only where they are not all one (0x800) or 1 to the last.
      if (info & 0x200) {
        h.firstChanged = c.uint(hint);
        h.lastChanged = c.uint(hint);
      } else if (!(info & 0x800)) {
        h.firstChanged = 1;
        h.lastChanged = h.samples - 1;
      }
      if (info & 0x100) h.timeSampling = c.uint(hint);
    }
    h.name = c.text(c.uint(hint), 'property name');
    h.meta = c.meta(table, (info >> 20) & 0xff, hint);
    out.set(h.name, h);
  }
  return out;
}

/** The archive's indexed metadata: entry 0 is the empty metadata, then one entry per (u8 size, string). */
function metaTable(o: OgawaReader, d: OgawaChild): Map<string, string>[] {
  const c = new Cursor(o, d);
  if (c.left() > 65536) o.fail(d.pos, 'the indexed metadata is unexpectedly big');
  const table = [new Map<string, string>()];
  while (c.left() > 0) table.push(parseMeta(c.text(c.uint(0), 'metadata')));
  return table;
}

function parseMeta(s: string): Map<string, string> {
  const m = new Map<string, string>();
  for (const pair of s.split(';')) {
    const eq = pair.indexOf('=');
    if (eq >= 0) m.set(pair.slice(0, eq), pair.slice(eq + 1));
  }
  return m;
}

/** Reads through one data block; failures name the absolute byte. */
class Cursor {
  private readonly bytes: Uint8Array;
  private readonly base: number;
  private pos = 0;
  end: number;
  constructor(private readonly o: OgawaReader, d: OgawaChild) {
    this.bytes = o.data(d);
    this.base = d.pos + 8;
    this.end = this.bytes.length;
  }
  get at(): number {
    return this.base + this.pos;
  }
  left(): number {
    return this.end - this.pos;
  }
  skip(n: number): void {
    if (n > this.left()) this.o.fail(this.at, `expected ${n} more bytes, the block ends`);
    this.pos += n;
  }
  f64(): number {
    this.skip(8);
    return new DataView(this.bytes.buffer, this.bytes.byteOffset + this.pos - 8, 8).getFloat64(0, true);
  }
  /** A little-endian unsigned int of 1, 2 or 4 bytes (size hint 0, 1 or 2). */
  uint(hint: number): number {
    const n = 1 << hint;
    this.skip(n);
    let v = 0;
    for (let i = n - 1; i >= 0; i--) v = v * 256 + this.bytes[this.pos - n + i];
    return v;
  }
  text(n: number, what: string): string {
    if (n === 0 && what !== 'metadata') this.o.fail(this.at, `empty ${what}`);
    const start = this.pos;
    this.skip(n);
    return fromUtf8.decode(this.bytes.subarray(start, start + n));
  }
  /** Metadata by table index, or inline (index 255: size, then the string). */
  meta(table: Map<string, string>[], index: number, hint: number): Map<string, string> {
    if (index === 255) return parseMeta(this.text(this.uint(hint), 'metadata'));
    if (index >= table.length) this.o.fail(this.at, `metadata index ${index} is beyond the table's ${table.length} entries`);
    return table[index];
  }
}
