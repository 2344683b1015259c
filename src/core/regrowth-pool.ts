/**
 * Regrowth over threads. The wisps of one regrowWisps call are shared out, a
 * few at a time, between the calling thread and workers (worker_threads in
 * Node, web workers in a cross-origin-isolated page) that write the strands in
 * place on SharedArrayBuffers. Each wisp is regrown by the same code as on one
 * thread and reads nothing another wisp writes, so the hair comes out the same
 * bit for bit whoever takes which wisp. The calling thread takes wisps too and
 * then waits for the workers with Atomics.wait (allowed in Node and in workers,
 * not on a page's main thread): a worker still starting just leaves it more to do.
 */
import type { ContourBuffers } from './contour-buffers.ts';
import type { RegrowthModel, RegrowthParams } from './strand-regrowth.ts';
import { regrowWispsHere, setWispRegrower } from './strand-regrowth.ts';
import { Strands } from './strands.ts';

/** A worker, as Node's and the web's both have it. */
export interface RegrowthPort { postMessage(message: RegrowthJob): void }

/** One regrowWisps call, as a worker gets it: every array on a SharedArrayBuffer. */
export interface RegrowthJob {
  job: number;
  control: Int32Array;
  wisps: Uint32Array;
  params: RegrowthParams;
  keys: Float32Array; keyOffsets: Uint32Array;
  strands: Float32Array; strandOffsets: Uint32Array;
  growth: Float32Array; length: Float32Array; cut: Float32Array; pore: Uint32Array; wispOffsets: Uint32Array;
  lengthScale: Float64Array; clump: Float64Array;
  grown: Float32Array | null;
  buffers: ContourBuffers;
}

// Words of the control array. CURSOR: the next wisp to take, tagged with the job (so a late worker takes none of the next job's).
const JOB = 0, CURSOR = 1, DONE = 2, BY_WORKERS = 3;
const TAG_SHIFT = 21, INDEX_MASK = (1 << TAG_SHIFT) - 1, TAG_MASK = 0x3ff;
/** Wisps taken at once. */
const CHUNK = 8;
/** Calls with fewer wisps stay on the calling thread: waking the workers would cost more. */
const MIN_WISPS = 4 * CHUNK;

type Typed = Float32Array | Float64Array | Uint32Array;
const isShared = (a: Typed) => typeof SharedArrayBuffer === 'function' && a.buffer instanceof SharedArrayBuffer;

function sharedLike<T extends Typed>(a: T, length: number): T {
  const make = a.constructor as new (b: SharedArrayBuffer) => T;
  return new make(new SharedArrayBuffer(length * a.BYTES_PER_ELEMENT));
}

/** Copies of arrays that never change in place (offsets, roots, the contour buffers), made once per array. */
const constant = new WeakMap<object, Typed>();
function shareConstant<T extends Typed>(a: T): T {
  if (isShared(a)) return a;
  let s = constant.get(a) as T | undefined;
  if (!s) { s = sharedLike(a, a.length); s.set(a); constant.set(a, s); }
  return s;
}
const sharedBuffers = new WeakMap<ContourBuffers, ContourBuffers>();
function shareBuffers(b: ContourBuffers): ContourBuffers {
  let s = sharedBuffers.get(b);
  if (!s) {
    s = { ...b, min: [...b.min], dims: [...b.dims], up: shareConstant(b.up), left: shareConstant(b.left), right: shareConstant(b.right), front: shareConstant(b.front), back: shareConstant(b.back), occupied: shareConstant(b.occupied) };
    sharedBuffers.set(b, s);
  }
  return s;
}

/** Takes CHUNK wisps at a time of job `job` and regrows them; returns how many it took. */
function takeWisps(m: RegrowthJob, model: RegrowthModel): number {
  const c = m.control, tag = (m.job & TAG_MASK) << TAG_SHIFT, total = m.wisps.length;
  let taken = 0;
  for (;;) {
    const v = Atomics.load(c, CURSOR);
    if ((v & ~INDEX_MASK) !== tag || (v & INDEX_MASK) >= total) return taken;
    if (Atomics.compareExchange(c, CURSOR, v, v + CHUNK) !== v) continue;
    const a = v & INDEX_MASK, b = Math.min(total, a + CHUNK);
    regrowWispsHere(model, m.wisps.subarray(a, b), m.params, m.buffers, m.grown ?? undefined);
    taken += b - a;
  }
}

function jobModel(m: RegrowthJob): RegrowthModel {
  return {
    keys: new Strands(m.keys, m.keyOffsets), strands: new Strands(m.strands, m.strandOffsets), growth: { positions: m.growth },
    length: m.length, cut: m.cut, pore: m.pore, wispOffsets: m.wispOffsets, lengthScale: m.lengthScale, clump: m.clump,
  };
}

/** A worker's part of a job (its entry calls this for each message). */
export function serveRegrowth(m: RegrowthJob): void {
  const c = m.control;
  // A job already finished (the calling thread did it all) leaves nothing to take.
  if (Atomics.load(c, JOB) !== m.job) return;
  const n = takeWisps(m, jobModel(m));
  if (n === 0) return;
  Atomics.add(c, BY_WORKERS, n);
  Atomics.add(c, DONE, n);
  Atomics.notify(c, DONE);
}

export class RegrowthPool {
  private readonly control = new Int32Array(new SharedArrayBuffer(16));
  private job = 0;
  /** Copies of the arrays that change in place but are not shared (reused from call to call). */
  private readonly mirrors = new Map<string, Typed>();
  /** Wisps the workers (not the calling thread) have regrown, all calls together. */
  workerWisps = 0;

  /** `ports`: the workers, each running serveRegrowth on every message. */
  constructor(private readonly ports: readonly RegrowthPort[]) {}

  /** Threads a regrowth runs on: the workers and the calling thread. */
  get threads(): number { return this.ports.length + 1; }

  /** Makes every regrowWisps use the pool (until uninstall). */
  install(): this { setWispRegrower(this.regrow); return this; }
  uninstall(): void { setWispRegrower(null); }

  private mirror<T extends Typed>(name: string, a: T): T {
    if (isShared(a)) return a;
    let m = this.mirrors.get(name) as T | undefined;
    if (!m || m.constructor !== a.constructor || m.length < a.length) { m = sharedLike(a, a.length); this.mirrors.set(name, m); }
    const view = m.subarray(0, a.length) as T;
    view.set(a);
    return view;
  }

  /** The WispRegrower: false (nothing done) where the strands are not shared or there is too little to share out. */
  readonly regrow = (model: RegrowthModel, wisps: ArrayLike<number>, params: RegrowthParams, buffers: ContourBuffers, grown?: Float32Array): boolean => {
    const sp = model.strands.positionsForWrite();
    if (this.ports.length === 0 || wisps.length < MIN_WISPS || wisps.length > INDEX_MASK - CHUNK || !isShared(sp)) return false;
    const list = this.mirror('wisps', wisps instanceof Uint32Array ? wisps : Uint32Array.from(wisps));
    const sharedGrown = grown ? this.mirror('grown', grown) : null;
    const job = this.job = (this.job + 1) & 0x7fffffff, c = this.control;
    const m: RegrowthJob = {
      job, control: c, wisps: list,
      params: { length: params.length, segments: params.segments, clumpDegree: params.clumpDegree, clumpRate: params.clumpRate },
      keys: this.mirror('keys', model.keys.positions()), keyOffsets: shareConstant(model.keys.offsets()),
      strands: sp, strandOffsets: shareConstant(model.strands.offsets()),
      growth: shareConstant(model.growth.positions), length: shareConstant(model.length), pore: shareConstant(model.pore), wispOffsets: shareConstant(model.wispOffsets),
      cut: this.mirror('cut', model.cut), lengthScale: this.mirror('lengthScale', model.lengthScale), clump: this.mirror('clump', model.clump),
      grown: sharedGrown, buffers: shareBuffers(buffers),
    };
    Atomics.store(c, DONE, 0);
    Atomics.store(c, BY_WORKERS, 0);
    // The cursor before the job number: a worker that sees the job sees its cursor.
    Atomics.store(c, CURSOR, (job & TAG_MASK) << TAG_SHIFT);
    Atomics.store(c, JOB, job);
    for (const p of this.ports) p.postMessage(m);
    Atomics.add(c, DONE, takeWisps(m, jobModel(m)));
    for (let d = Atomics.load(c, DONE); d < list.length; d = Atomics.load(c, DONE)) {
      if (Atomics.wait(c, DONE, d, 60_000) === 'timed-out') throw new Error('regrowth: a worker took a minute over its wisps');
    }
    if (grown && sharedGrown !== grown) grown.set(sharedGrown!);
    this.workerWisps += Atomics.load(c, BY_WORKERS);
    return true;
  };
}
