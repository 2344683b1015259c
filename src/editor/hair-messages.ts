/**
 * What the engine tells the app about the head, the scalp and the hair, as
 * messages with the buffers they hand over (copies: the engine keeps its own).
 */
import type { PreparedHead } from '../core/hair-model.ts';
import type { GrowthDirections } from '../core/growth-direction.ts';
import type { HairArea } from '../core/hair-area.ts';
import { REGION_NAMES } from '../core/hair-area.ts';
import { STRAND_HIDDEN, STRAND_LOCKED, STRAND_SELECTED } from '../core/strand-flags.ts';
import { writeStyleDocument } from '../style/style-document.ts';
import type { StyleSession } from '../style/style-session.ts';
import { selectionMask, type RegionName, type SelectionSpec } from '../tools/selection.ts';
import type { FromWorker, HistoryState } from './editor-protocol.ts';

/** Where the engine's messages go; `transfer`: buffers the message hands over. */
export type Send = (message: FromWorker, transfer?: ArrayBuffer[]) => void;

/** The selection highlighted and the region shown alone (null: all). */
export interface View { selection: SelectionSpec | undefined; isolate: RegionName | null }

export function sendHead(send: Send, { head }: PreparedHead): void {
  const positions = head.positions.slice(), normals = head.normals.slice(), indices = head.indices.slice();
  send({ type: 'head', name: head.name, positions, normals, indices }, [positions.buffer, normals.buffer, indices.buffer]);
}

export function sendScalp(send: Send, area: HairArea, growth: GrowthDirections): void {
  const triangles = area.triangles.slice(), regions = area.regions.slice();
  send({ type: 'scalp', triangles, regions, growth: structuredClone(growth) }, [triangles.buffer, regions.buffer]);
}

/** Per strand, the flags of core/strand-flags.ts for `view`. */
export function strandFlags(s: StyleSession, view: View): Uint8Array<ArrayBuffer> {
  const { model } = s, wo = model.wispOffsets;
  const flags = new Uint8Array(model.strands.strandCount);
  let mask: Uint8Array | null;
  try {
    mask = view.selection ? selectionMask(s.groom, view.selection) : null;
  } catch {
    // A selection naming a set that an undo removed selects nothing.
    mask = new Uint8Array(wo.length - 1);
  }
  const shown = view.isolate === null ? -1 : REGION_NAMES.indexOf(view.isolate);
  for (let w = 0; w + 1 < wo.length; w++) {
    const hidden = shown >= 0 && model.region[wo[w]] !== shown;
    const f = (mask && mask[w] ? STRAND_SELECTED : 0) | (s.groom.locked[w] ? STRAND_LOCKED : 0) | (hidden ? STRAND_HIDDEN : 0);
    if (f) flags.fill(f, wo[w], wo[w + 1]);
  }
  return flags;
}

export function sendFlags(send: Send, s: StyleSession, view: View): void {
  const flags = strandFlags(s, view);
  send({ type: 'flags', flags }, [flags.buffer]);
}

/** The whole hair as shown (the modifiers applied), with the history as the panel lists it; `ms`: what the change took; `whole`: the change is done (the document goes with it, for autosave). */
export function sendHair(send: Send, s: StyleSession, view: View, history: HistoryState, cause: string, ms: number, whole = true): void {
  const model = s.model;
  const points = s.shownPoints().slice(), offsets = model.strands.offsets().slice();
  const keyPoints = model.keys.positions().slice(), keyOffsets = model.keys.offsets().slice(), wispOffsets = model.wispOffsets.slice();
  const flags = strandFlags(s, view);
  send({
    type: 'hair', points, offsets, keyPoints, keyOffsets, wispOffsets, flags, params: { ...s.params }, imported: !!s.imported, modifiers: structuredClone([...s.modifiers]),
    history,
    ...(s.colour ? { colour: s.colour } : {}),
    ...(whole ? { document: writeStyleDocument(s.document()) } : {}),
    cause, ms,
  }, [points.buffer, offsets.buffer, keyPoints.buffer, keyOffsets.buffer, wispOffsets.buffer, flags.buffer]);
}

/**
 * The hair during a stroke: only the strands of the wisps the stroke has touched
 * (a copy of 2 million points and their upload per sample would be most of its
 * cost); the whole hair where the stroke changes the strand layout (`layoutChanges`: the scissors).
 */
export function sendStrokeHair(send: Send, s: StyleSession, view: View, history: HistoryState, ms: number, layoutChanges: boolean): void {
  const record = s.groom.record;
  if (!record || layoutChanges) { sendHair(send, s, view, history, 'stroke sample', ms, false); return; }
  const model = s.model, wo = model.wispOffsets;
  const wisps = [...record.wisps].sort((a, b) => a - b);
  const wispRanges = runsOf(wisps);
  // A run of wisps is a run of their strands.
  const strandRanges = new Uint32Array(wispRanges.length);
  for (let k = 0; k < wispRanges.length; k += 2) { strandRanges[k] = wo[wispRanges[k]]; strandRanges[k + 1] = wo[wispRanges[k] + wispRanges[k + 1]] - wo[wispRanges[k]]; }
  const points = pointsOf(s.shownPoints(strandRanges), model.strands.offsets(), strandRanges);
  const keyPoints = pointsOf(model.keys.positions(), model.keys.offsets(), wispRanges);
  send({ type: 'hairPatch', strands: strandRanges, points, wisps: wispRanges, keyPoints, ms }, [strandRanges.buffer, points.buffer, wispRanges.buffer, keyPoints.buffer]);
}

/** Ascending indices as (first, count) runs. */
function runsOf(sorted: number[]): Uint32Array<ArrayBuffer> {
  const runs: number[] = [];
  for (const i of sorted) {
    const last = runs.length - 2;
    if (last >= 0 && runs[last] + runs[last + 1] === i) runs[last + 1]++; else runs.push(i, 1);
  }
  return Uint32Array.from(runs);
}

/** The points of polylines in (first, count) runs, one after another. */
function pointsOf(all: Float32Array, offsets: Uint32Array, runs: Uint32Array): Float32Array<ArrayBuffer> {
  let total = 0;
  for (let k = 0; k < runs.length; k += 2) total += offsets[runs[k] + runs[k + 1]] - offsets[runs[k]];
  const out = new Float32Array(total * 3);
  let at = 0;
  for (let k = 0; k < runs.length; k += 2) {
    const a = offsets[runs[k]] * 3, b = offsets[runs[k] + runs[k + 1]] * 3;
    out.set(all.subarray(a, b), at);
    at += b - a;
  }
  return out;
}
