/**
 * The hair being styled: the model plus what styling adds to it (locks, saved
 * selection sets), and the bookkeeping that makes every change undoable. Tools
 * change key hairs, cut lengths, the wisps' length scales and clumps, locks and
 * sets only through the functions here,
 * which log the old values into the current EditRecord and mark the wisps whose
 * strands must be regrown; `finishStep` regrows them.
 */
import type { PreparedHead, HairModel } from '../core/hair-model.ts';
import type { ModelParams } from '../core/params.ts';
import type { Cluster } from '../core/cluster.ts';
import { regrowWisps, relayoutStrands } from '../core/strand-regrowth.ts';
import { shareableCopy } from '../core/strands.ts';
import { EditRecord } from './edit-record.ts';
import type { SelectionSpec } from './selection.ts';

export interface Groom {
  prepared: PreparedHead;
  params: ModelParams;
  model: HairModel;
  /** 1 per locked wisp: no tool changes it. */
  locked: Uint8Array;
  /** Saved selection sets by name. */
  sets: Map<string, SelectionSpec>;
  /** Per wisp: how far its strand roots lie from its key root, cm (never changes). */
  wispRadius: Float32Array;
  /** The key hairs as the strands were last regrown from them (a NaN root: regrow the wisp whole). */
  grownKeys: Float32Array;
  /** Where changes are logged; null while nothing records. */
  record: EditRecord | null;
  /** Internal: stamps that find first touches in O(1). */
  recordStamp: Uint32Array;
  cutStamp: Uint32Array;
  scaleStamp: Uint32Array;
  clumpStamp: Uint32Array;
  lockStamp: Uint32Array;
  recordId: number;
  dirtyStamp: Uint32Array;
  dirtyId: number;
  dirty: number[];
  /** Strands whose cut length changed since the last step. */
  recut: number[];
}

export function createGroom(prepared: PreparedHead, params: ModelParams, model: HairModel): Groom {
  const wisps = model.wispOffsets.length - 1;
  const wispRadius = new Float32Array(wisps);
  const gp = model.growth.positions;
  for (let w = 0; w < wisps; w++) {
    const c = model.pore[model.wispOffsets[w]] * 3;
    let r = 0;
    for (let i = model.wispOffsets[w]; i < model.wispOffsets[w + 1]; i++) {
      const p = model.pore[i] * 3;
      r = Math.max(r, Math.hypot(gp[p] - gp[c], gp[p + 1] - gp[c + 1], gp[p + 2] - gp[c + 2]));
    }
    wispRadius[w] = r;
  }
  return {
    prepared, params, model, locked: new Uint8Array(wisps), sets: new Map(), wispRadius, record: null,
    // Shared where it can be, as regrowth threads bring it up to date (core/regrowth-pool.ts).
    grownKeys: shareableCopy(model.keys.positions()),
    recordStamp: new Uint32Array(wisps), cutStamp: new Uint32Array(model.length.length), scaleStamp: new Uint32Array(wisps), clumpStamp: new Uint32Array(wisps), lockStamp: new Uint32Array(wisps), recordId: 0, dirtyStamp: new Uint32Array(wisps), dirtyId: 1, dirty: [], recut: [],
  };
}

/** Starts logging changes into a new record; `copyStrands` false: keep no strand copies (undo will regrow). */
export function beginRecord(groom: Groom, copyStrands = true): EditRecord {
  groom.record = new EditRecord();
  if (!copyStrands) groom.record.dropStrands();
  groom.recordId++;
  return groom.record;
}

/** Stops logging; returns the record. */
export function endRecord(groom: Groom): EditRecord {
  const r = groom.record;
  if (!r) throw new Error('endRecord: nothing is recording');
  groom.record = null;
  r.seal();
  return r;
}

function markDirty(groom: Groom, w: number): void {
  if (groom.dirtyStamp[w] !== groom.dirtyId) { groom.dirtyStamp[w] = groom.dirtyId; groom.dirty.push(w); }
}

/** Marks wisp w for a whole regrowth: its strands' cut or layout changed, not only its key hair. */
function markRecut(groom: Groom, w: number): void {
  groom.grownKeys[groom.model.keys.offsets()[w] * 3] = NaN;
  markDirty(groom, w);
}

/** Call before writing the key hair of wisp w: logs its nodes once per record and marks its strands for regrowth. */
export function touchWisp(groom: Groom, w: number): void {
  markDirty(groom, w);
  const r = groom.record;
  if (!r || groom.recordStamp[w] === groom.recordId) return;
  groom.recordStamp[w] = groom.recordId;
  const ko = groom.model.keys.offsets(), kp = groom.model.keys.positions();
  const n = (ko[w + 1] - ko[w]) * 3, at = r.wisps.length * n;
  if (r.keyNodes.length < at + n) {
    const grown = new Float32Array(Math.max(at + n, r.keyNodes.length * 2));
    grown.set(r.keyNodes);
    r.keyNodes = grown;
  }
  r.keyNodes.set(kp.subarray(ko[w] * 3, ko[w + 1] * 3), at);
  r.wisps.push(w);
  const model = groom.model, so = model.strands.offsets();
  r.keepStrands(model.strands.positions().subarray(so[model.wispOffsets[w]] * 3, so[model.wispOffsets[w + 1]] * 3));
}

/**
 * Logs `old`, the value at index i before this record, into one of the
 * record's value lists, the first time the record changes it (stamps find that
 * in O(1)); true when it did.
 */
function logValue(groom: Groom, stamp: Uint32Array, i: number, list: (r: EditRecord) => [number[], number[]], old: number): boolean {
  const r = groom.record;
  if (!r || stamp[i] === groom.recordId) return false;
  stamp[i] = groom.recordId;
  const [at, values] = list(r);
  at.push(i);
  values.push(old);
  return true;
}

/** Sets the kept length of strand i, cm. */
export function setCut(groom: Groom, i: number, kept: number): void {
  const model = groom.model;
  if (model.cut[i] === kept) return;
  // The strand layout changes, so copied strands no longer fit it.
  if (logValue(groom, groom.cutStamp, i, (r) => [r.cutStrands, r.cutValues], model.cut[i])) groom.record!.dropStrands();
  model.cut[i] = kept;
  groom.recut.push(i);
  markRecut(groom, model.wisp[i]);
}

/** Sets the length scale of wisp w (HairModel.lengthScale); its strands are regrown whole. The caller lays its key hair out anew. */
export function setLengthScale(groom: Groom, w: number, scale: number): void {
  const model = groom.model;
  if (model.lengthScale[w] === scale) return;
  logValue(groom, groom.scaleStamp, w, (r) => [r.scaleWisps, r.scaleValues], model.lengthScale[w]);
  model.lengthScale[w] = scale;
  markRecut(groom, w);
}

/** Sets the clump of wisp w (HairModel.clump); its strands are regrown whole. */
export function setClump(groom: Groom, w: number, clump: number): void {
  const model = groom.model;
  if (model.clump[w] === clump) return;
  logValue(groom, groom.clumpStamp, w, (r) => [r.clumpWisps, r.clumpValues], model.clump[w]);
  model.clump[w] = clump;
  markRecut(groom, w);
}

export function setLocked(groom: Groom, w: number, locked: boolean): void {
  const v = locked ? 1 : 0;
  if (groom.locked[w] === v) return;
  logValue(groom, groom.lockStamp, w, (r) => [r.lockWisps, r.lockValues], groom.locked[w]);
  groom.locked[w] = v;
}

export function setSelectionSet(groom: Groom, name: string, spec: SelectionSpec | undefined): void {
  if (groom.record && !groom.record.sets.has(name)) groom.record.sets.set(name, groom.sets.get(name));
  if (spec) groom.sets.set(name, spec); else groom.sets.delete(name);
}

export function setClusters(groom: Groom, clusters: Cluster[]): void {
  if (groom.record && groom.record.clusters === null) groom.record.clusters = groom.model.clusters;
  groom.model.clusters = clusters;
}

/** Regrows the strands of every wisp changed since the last call (after a new layout if cut lengths changed). */
export function finishStep(groom: Groom): void {
  const { model, params } = groom;
  if (groom.recut.length > 0) {
    for (const i of relayoutStrands(model, params.segments, groom.recut)) markRecut(groom, model.wisp[i]);
    groom.recut = [];
  }
  if (groom.dirty.length > 0) regrowWisps(model, groom.dirty, params, groom.prepared.buffers, groom.grownKeys);
  groom.dirty = [];
  groom.dirtyId++;
}

/**
 * Puts the values a record holds back into the model and the model's current
 * values into the record, then regrows: applied once it undoes, applied again it redoes.
 */
export function swapRecord(groom: Groom, r: EditRecord): void {
  const model = groom.model;
  const ko = model.keys.offsets(), kp = model.keys.positionsForWrite();
  const copied = r.strandPoints !== null && r.cutStrands.length === 0 ? r.strandPoints : null;
  const sp = model.strands.positionsForWrite(), so = model.strands.offsets();
  // Before the key hairs: a wisp whose strands come back copied needs no regrowth.
  swapWispValues(groom, model.lengthScale, r.scaleWisps, r.scaleValues);
  swapWispValues(groom, model.clump, r.clumpWisps, r.clumpValues);
  let at = 0, atStrand = 0;
  for (const w of r.wisps) {
    const a = ko[w] * 3, n = ko[w + 1] * 3 - a;
    swapRange(kp, a, r.keyNodes, at, n);
    at += n;
    if (copied) {
      // The copied strands come back with their key hair: nothing to regrow.
      const b = so[model.wispOffsets[w]] * 3, m = so[model.wispOffsets[w + 1]] * 3 - b;
      swapRange(sp, b, copied, atStrand, m);
      atStrand += m;
      groom.grownKeys.set(kp.subarray(a, a + n), a);
    } else {
      markDirty(groom, w);
    }
  }
  // Each value is logged once per record, so the order of the swaps does not matter.
  for (let k = 0; k < r.cutStrands.length; k++) {
    const i = r.cutStrands[k], t = model.cut[i];
    model.cut[i] = r.cutValues[k]; r.cutValues[k] = t;
    groom.recut.push(i);
    markRecut(groom, model.wisp[i]);
  }
  for (let k = 0; k < r.lockWisps.length; k++) {
    const w = r.lockWisps[k], t = groom.locked[w];
    groom.locked[w] = r.lockValues[k]; r.lockValues[k] = t;
  }
  for (const [name, spec] of r.sets) {
    const now = groom.sets.get(name);
    if (spec) groom.sets.set(name, spec); else groom.sets.delete(name);
    r.sets.set(name, now);
  }
  if (r.clusters !== null) { const t = model.clusters; model.clusters = r.clusters; r.clusters = t; }
  finishStep(groom);
}

function swapWispValues(groom: Groom, values: Float64Array, wisps: number[], logged: number[]): void {
  for (let k = 0; k < wisps.length; k++) {
    const w = wisps[k], t = values[w];
    values[w] = logged[k]; logged[k] = t;
    markRecut(groom, w);
  }
}

function swapRange(a: Float32Array, ai: number, b: Float32Array, bi: number, n: number): void {
  for (let k = 0; k < n; k++) { const t = a[ai + k]; a[ai + k] = b[bi + k]; b[bi + k] = t; }
}
