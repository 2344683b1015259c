/**
 * The editor's engine, off the main thread: the current head and the style
 * session on it. Every request either completes or leaves the session as it was
 * (a bad file, a head that fails to load, a failing stroke), and every change
 * is answered with the new hair, the history and, once the change is whole, the
 * style document for autosave.
 */
import { createMannequin } from '../core/mannequin.ts';
import { measureLandmarks } from '../core/head-frame.ts';
import { STRAND_HIDDEN, STRAND_LOCKED, STRAND_SELECTED } from '../core/strand-flags.ts';
import { prepareHead, type PreparedHead } from '../core/hair-model.ts';
import { DEFAULT_PARAMS, resolveParams, type ModelParams } from '../core/params.ts';
import { HeadFileError, parseHeadFile, readHeadFile } from '../io/head-file.ts';
import { parseStyleDocument, StyleError } from '../style/read-style.ts';
import { headReference, writeStyleDocument } from '../style/style-document.ts';
import { StyleSession, type LiveStroke } from '../style/style-session.ts';
import { exportGroom } from '../io/groom-export.ts';
import { readStrandFile, strandsInHeadFrame } from '../io/hair-import.ts';
import type { ImportedHair } from '../style/style-session.ts';
import { operationLabel } from '../style/operation-label.ts';
import { selectionMask, type RegionName, type SelectionSpec } from '../tools/selection.ts';
import { REGION_NAMES } from '../core/hair-area.ts';
import { selectionStroke } from '../tools/selection-stroke.ts';
import { hairAreaOf, paintScalp, regionPerTriangle } from '../tools/scalp-paint.ts';
import { validateGrowthDirections, type GrowthDirections } from '../core/growth-direction.ts';
import type { FromWorker, HairFileText, StyleText, ToWorker } from './editor-protocol.ts';

const scope = self as unknown as { postMessage(m: FromWorker, transfer?: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker>) => void) | null };
const mannequin = createMannequin();
const reference = measureLandmarks(mannequin.positions);
let prepared: PreparedHead | null = null;
let headFile: string | undefined;
/** The strand file the current style starts from, read into the head frame; null for grown hair. */
let hairFile: ImportedHair | null = null;
let session: StyleSession | null = null;
let stroke: LiveStroke | null = null;
let selection: SelectionSpec | undefined;
let isolate: RegionName | null = null;
/** A stroke's samples are answered once the samples queued behind them are applied. */
let pendingSend: ReturnType<typeof setTimeout> | null = null;
/** Settles when that answer is sent: the samples count as done then. */
let sampleSent: Promise<void> | null = null;
let sampleSettle: (() => void) | null = null;

function settleSamples(): void {
  sampleSettle?.();
  sampleSettle = null;
  sampleSent = null;
}
let strokeTool = '';
/** Time spent applying the stroke's samples, and how many. */
let strokeMs = 0, strokeSamples = 0;

/** The scalp being edited, per head triangle (see paintScalp); null until the first dab after a new session. */
let draftArea: Int8Array | null = null;
let draftGrowth: GrowthDirections | null = null;
/** The requests, one after another (see onmessage). */
let queue = Promise.resolve();
/** Settles once the scheduled regrowth from the edited scalp is done (requests are answered after it). */
let scalpRegrown: Promise<void> | null = null;

function sendScalp(s: StyleSession): void {
  const area = draftArea ? hairAreaOf(draftArea) : s.prepared.hairArea;
  const triangles = area.triangles.slice(), regions = area.regions.slice();
  scope.postMessage({ type: 'scalp', triangles, regions, growth: structuredClone(draftGrowth ?? s.prepared.directions) }, [triangles.buffer, regions.buffer]);
}

/** A new session: its scalp is what the next edit starts from. */
function setSession(next: { prepared: PreparedHead; session: StyleSession }): void {
  endStroke(false);
  // A regrowth still waiting was for the session being replaced.
  if (scalpTimer) { clearTimeout(scalpTimer); scalpTimer = null; settleScalp(); }
  ({ prepared, session } = next);
  draftArea = null;
  draftGrowth = null;
  sendScalp(next.session);
}

/** A regrowth from the edited scalp, waiting for the dabs queued behind the one that asked for it. */
let scalpTimer: ReturnType<typeof setTimeout> | null = null;
let scalpSettle: (() => void) | null = null;

function settleScalp(): void {
  scalpSettle?.();
  scalpSettle = null;
  scalpRegrown = null;
}

function regrowScalpSoon(): void {
  if (scalpTimer) return;
  scalpRegrown = new Promise<void>((resolve) => { scalpSettle = resolve; });
  scalpTimer = setTimeout(() => queue = queue.then(flushScalp), 0);
}

/**
 * Runs the pending regrowth now. Every request that reads or replaces the
 * session calls it first, so none can come between a dab and its regrowth.
 */
function flushScalp(): void {
  if (!scalpTimer) return;
  clearTimeout(scalpTimer);
  scalpTimer = null;
  try {
    const s = requireSession(), t = performance.now();
    const area = hairAreaOf(draftArea ?? regionPerTriangle(s.prepared.head, s.prepared.hairArea));
    if (!area.triangles.length) throw new Error('the hair area is empty: paint some scalp in');
    session = s.withScalp({ area: { triangles: Array.from(area.triangles), regions: Array.from(area.regions) }, growth: draftGrowth ?? s.prepared.directions });
    sendHair('scalp', performance.now() - t);
  } catch (err) {
    // The session keeps the scalp it had; the overlay goes back to it.
    draftArea = null;
    draftGrowth = null;
    if (session) sendScalp(session);
    scope.postMessage({ type: 'error', during: 'scalpPaint', message: (err as Error).message });
  } finally {
    settleScalp();
  }
}

function sendHead(p: PreparedHead): void {
  const { head } = p;
  // Copies travel, so the worker keeps its own head.
  scope.postMessage({ type: 'head', name: head.name, positions: head.positions.slice(), normals: head.normals.slice(), indices: head.indices.slice() });
}

function prepare(p: PreparedHead, params: ModelParams): PreparedHead {
  return p.bufferResolution === params.collisionResolution ? p : prepareHead(p.head, params.collisionResolution, p.hairArea, p.directions);
}

/** A strand file in the head frame, as the document will name it. */
async function readHair(h: HairFileText): Promise<ImportedHair> {
  const data = readStrandFile(h.name, new Uint8Array(h.bytes));
  const madeOn = h.madeOn ? (await readHeadFile(h.madeOn.name, h.madeOn.bytes, reference, h.axes)).toFrame : undefined;
  const strands = strandsInHeadFrame(data, { units: h.units, axes: h.axes, madeOn, file: h.name });
  return {
    ref: { file: h.name, units: h.units, up: h.axes.up, front: h.axes.front, ...(h.madeOn ? { madeOn: h.madeOn.name } : {}), strands: strands.offsets.length - 1, points: strands.points.length / 3 },
    strands,
  };
}

/** A session on `p` with fresh hair or the hair of a style document; throws before anything changes. */
function startSession(p: PreparedHead, file: string | undefined, params: ModelParams, style?: StyleText, hair: ImportedHair | null = null): { prepared: PreparedHead; session: StyleSession } {
  if (style) {
    const doc = parseStyleDocument(style.text, style.name);
    const ready = prepare(p, doc.params);
    const base = (f?: string) => f?.replace(/^.*[\\/]/, '');
    const h = doc.hair, r = hair?.ref;
    // The same file, read the same way: the strands are then where the style's operations were made on them.
    const same = !!h && !!r && base(h.file) === r.file && h.units === r.units && h.up === r.up && h.front === r.front && base(h.madeOn) === r.madeOn;
    if (h && !same) {
      throw new StyleError('hair', `this style starts from the hair in "${h.file}" (${h.units === 'auto' ? 'units guessed' : h.units}, ${h.up} up, ${h.front} front${h.madeOn ? `, made on ${h.madeOn}` : ''}): import that file so first (File → Import hair…), then open the style`);
    }
    // The document's own reference is kept, so saving the style again names the hair as it did.
    return { prepared: ready, session: StyleSession.replay(ready, doc, {}, h ? { ref: h, strands: hair!.strands } : undefined) };
  }
  const checked = resolveParams(params as unknown as Record<string, unknown>);
  const ready = prepare(p, checked);
  return { prepared: ready, session: StyleSession.grow(ready, checked, headReference(ready.head, file)) };
}

function strandFlags(s: StyleSession): Uint8Array {
  const { model } = s, wo = model.wispOffsets;
  const flags = new Uint8Array(model.strands.strandCount);
  let mask: Uint8Array | null;
  try {
    mask = selection ? selectionMask(s.groom, selection) : null;
  } catch {
    // A selection naming a set that an undo removed selects nothing.
    mask = new Uint8Array(wo.length - 1);
  }
  const shown = isolate === null ? -1 : REGION_NAMES.indexOf(isolate);
  for (let w = 0; w + 1 < wo.length; w++) {
    const hidden = shown >= 0 && model.region[wo[w]] !== shown;
    const f = (mask && mask[w] ? STRAND_SELECTED : 0) | (s.groom.locked[w] ? STRAND_LOCKED : 0) | (hidden ? STRAND_HIDDEN : 0);
    if (f) flags.fill(f, wo[w], wo[w + 1]);
  }
  return flags;
}

/** The hair to the app; `ms`: what the change took. */
function sendHair(cause: string, ms: number, whole = true): void {
  if (!session) return;
  const s = session, model = s.model;
  const points = model.strands.positions().slice(), offsets = model.strands.offsets().slice();
  const keyPoints = model.keys.positions().slice(), keyOffsets = model.keys.offsets().slice(), wispOffsets = model.wispOffsets.slice();
  const flags = strandFlags(s);
  const undoable = s.history.undoCount;
  const done = s.operations.map(operationLabel);
  scope.postMessage({
    type: 'hair', points, offsets, keyPoints, keyOffsets, wispOffsets, flags, params: { ...s.params }, imported: !!s.imported,
    history: { done, undone: s.history.redoOperations().map(operationLabel), fixed: done.length - undoable },
    ...(whole ? { document: writeStyleDocument(s.document()) } : {}),
    cause, ms,
  }, [points.buffer, offsets.buffer, keyPoints.buffer, keyOffsets.buffer, wispOffsets.buffer, flags.buffer]);
}

/**
 * The hair during a stroke: only the strands of the wisps the stroke has touched
 * (a copy of 2 million points and their upload per sample would be most of its
 * cost); the whole hair where the scissors change the strand layout.
 */
function sendStrokeHair(): void {
  const s = requireSession(), record = s.groom.record;
  if (!record || strokeTool === 'scissors') { sendHair('stroke sample', strokeMs / strokeSamples, false); return; }
  const model = s.model, so = model.strands.offsets(), wo = model.wispOffsets, sp = model.strands.positions();
  const wisps = [...record.wisps].sort((a, b) => a - b);
  const ranges: number[] = [];
  let total = 0;
  for (const w of wisps) {
    const first = wo[w], count = wo[w + 1] - wo[w];
    const last = ranges.length - 2;
    if (last >= 0 && ranges[last] + ranges[last + 1] === first) ranges[last + 1] += count; else ranges.push(first, count);
    total += so[wo[w + 1]] - so[first];
  }
  const points = new Float32Array(total * 3);
  let at = 0;
  for (let k = 0; k < ranges.length; k += 2) {
    const a = so[ranges[k]] * 3, b = so[ranges[k] + ranges[k + 1]] * 3;
    points.set(sp.subarray(a, b), at);
    at += b - a;
  }
  const strands = Uint32Array.from(ranges), keyPoints = model.keys.positions().slice();
  scope.postMessage({ type: 'hairPatch', strands, points, keyPoints, ms: strokeMs / strokeSamples }, [strands.buffer, points.buffer, keyPoints.buffer]);
}

function requirePrepared(): PreparedHead {
  if (!prepared) throw new Error('no head loaded yet');
  return prepared;
}

function requireSession(): StyleSession {
  if (!session) throw new Error('no hair yet');
  return session;
}

function endStroke(commit: boolean): void {
  if (pendingSend) { clearTimeout(pendingSend); pendingSend = null; settleSamples(); }
  const live = stroke;
  stroke = null;
  if (!live) return;
  if (commit) live.end(); else live.cancel();
  sendHair(commit ? 'stroke' : 'cancel', strokeMs / Math.max(1, strokeSamples));
}

async function handle(msg: ToWorker): Promise<void> {
  if (msg.type !== 'scalpPaint' && msg.type !== 'scalpGrowth' && msg.type !== 'select') flushScalp();
  const t = performance.now();
  switch (msg.type) {
    case 'init': {
      const hair = msg.hair ? await readHair(msg.hair) : null;
      const next = startSession(prepareHead(mannequin, msg.params.collisionResolution), undefined, msg.params, msg.style, hair);
      headFile = undefined;
      hairFile = hair;
      sendHead(next.prepared);
      setSession(next);
      sendHair(msg.style ? 'restore' : 'grow', performance.now() - t);
      return;
    }
    case 'loadHead': {
      const head = await parseHeadFile(msg.name, msg.bytes, reference);
      let next;
      try {
        next = startSession(prepareHead(head, msg.params.collisionResolution), msg.name, msg.params, msg.style, msg.hair ? await readHair(msg.hair) : null);
      } catch (err) {
        throw msg.style ? err : new HeadFileError(msg.name, (err as Error).message);
      }
      headFile = msg.name;
      hairFile = next.session.imported ?? null;
      sendHead(next.prepared);
      setSession(next);
      sendHair(msg.style ? 'restore' : 'grow', performance.now() - t);
      return;
    }
    case 'importHair': {
      const p = requirePrepared();
      const hair = await readHair(msg.hair);
      const checked = resolveParams(msg.params as unknown as Record<string, unknown>);
      const ready = prepare(p, checked);
      const next = { prepared: ready, session: StyleSession.importHair(ready, checked, headReference(ready.head, headFile), hair) };
      hairFile = hair;
      setSession(next);
      sendHair('import', performance.now() - t);
      return;
    }
    case 'new': {
      if (!prepared) throw new Error('no head loaded yet');
      hairFile = null;
      setSession(startSession(prepared, headFile, msg.params));
      sendHair('new', performance.now() - t);
      return;
    }
    case 'open': {
      if (!prepared) throw new Error('no head loaded yet');
      const next = startSession(requirePrepared(), headFile, DEFAULT_PARAMS, msg.style, hairFile);
      // A style on grown hair leaves the imported file behind.
      hairFile = next.session.imported ?? null;
      setSession(next);
      sendHair('open', performance.now() - t);
      return;
    }
    case 'params': {
      const checked = resolveParams(msg.params as unknown as Record<string, unknown>);
      endStroke(true);
      const s = requireSession();
      // `prepared` is the head as proposed; the session's own scalp edit is in its document.
      const ready = prepare(requirePrepared(), checked);
      session = StyleSession.replay(ready, { ...s.document(), params: checked }, {}, s.imported);
      prepared = ready;
      sendHair('params', performance.now() - t);
      return;
    }
    case 'strokeBegin':
      endStroke(true);
      stroke = requireSession().beginStroke(msg.settings);
      strokeTool = msg.settings.tool;
      strokeMs = 0;
      strokeSamples = 0;
      return;
    case 'strokeSample':
      if (!stroke) return;
      stroke.add(msg.sample);
      strokeMs += performance.now() - t;
      strokeSamples++;
      if (!pendingSend) {
        sampleSent = new Promise<void>((resolve) => { sampleSettle = resolve; });
        pendingSend = setTimeout(() => { pendingSend = null; sendStrokeHair(); settleSamples(); }, 0);
      }
      return;
    case 'strokeEnd':
      endStroke(msg.commit);
      return;
    case 'apply':
      endStroke(true);
      requireSession().apply(msg.operation);
      sendHair(msg.operation.tool, performance.now() - t);
      return;
    case 'applyToSelection': {
      endStroke(true);
      const s = requireSession();
      s.apply(selectionStroke(s.groom, msg.settings));
      sendHair(msg.settings.tool, performance.now() - t);
      return;
    }
    case 'undo':
    case 'redo': {
      endStroke(true);
      const s = requireSession();
      if (msg.type === 'undo' ? s.undo() : s.redo()) sendHair(msg.type, performance.now() - t);
      return;
    }
    case 'goto': {
      endStroke(true);
      const s = requireSession();
      let moved = false;
      while (s.operations.length > msg.done && s.undo()) moved = true;
      while (s.operations.length < msg.done && s.redo()) moved = true;
      if (moved) sendHair('history', performance.now() - t);
      return;
    }
    case 'scalpPaint': {
      endStroke(true);
      const s = requireSession();
      draftArea ??= regionPerTriangle(s.prepared.head, s.prepared.hairArea);
      if (paintScalp(s.prepared.head, draftArea, msg.mode, msg.centre, msg.radius, msg.region)) {
        sendScalp(s);
        regrowScalpSoon();
      }
      return;
    }
    case 'scalpGrowth': {
      endStroke(true);
      const s = requireSession();
      if (!(msg.region >= 0 && msg.region < REGION_NAMES.length)) throw new Error(`no region ${msg.region}`);
      // Checked on a copy: a bad direction leaves the draft as it was.
      const next = structuredClone(draftGrowth ?? s.prepared.directions);
      next.regions[msg.region] = { dir: msg.dir, weight: 0.9 };
      validateGrowthDirections(next);
      if (!(Math.hypot(...msg.dir) > 0)) throw new Error('a growth direction must not be zero');
      draftGrowth = next;
      sendScalp(s);
      regrowScalpSoon();
      return;
    }
    case 'scalpReset': {
      endStroke(true);
      const s = requireSession();
      const p = requirePrepared();
      session = StyleSession.replay(p, { ...s.document(), scalp: undefined }, {}, s.imported);
      draftArea = null;
      draftGrowth = null;
      sendScalp(session);
      sendHair('scalp', performance.now() - t);
      return;
    }
    case 'export': {
      endStroke(true);
      const s = requireSession();
      const files = exportGroom(s.model, requirePrepared().head, msg.base, msg.options);
      scope.postMessage({ type: 'exported', files, ms: performance.now() - t }, files.map((f) => f.bytes.buffer));
      return;
    }
    case 'select': {
      selection = msg.selection;
      isolate = msg.isolate;
      if (!session) return;
      const flags = strandFlags(session);
      scope.postMessage({ type: 'flags', flags }, [flags.buffer]);
      return;
    }
  }
}

// One request at a time, in order: a head still loading holds the strokes behind it.
// A request is answered done once its effect is whole: a scalp dab after the regrowth
// it led to, which the dabs queued meanwhile join; a stroke sample once its hair is sent.
scope.onmessage = (e) => {
  const msg = e.data;
  queue = queue.then(() => handle(msg)).catch((err: unknown) => {
    // A failed sample rolls its whole stroke back.
    if (msg.type === 'strokeSample') endStroke(false);
    scope.postMessage({ type: 'error', during: msg.type, message: (err as Error).message ?? String(err) });
  });
  void queue.then(() => scalpRegrown ?? sampleSent ?? undefined).then(() => scope.postMessage({ type: 'done' }));
};
