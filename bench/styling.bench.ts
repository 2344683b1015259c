/**
 * Benchmark of the styling stage on the 144,360-strand mannequin model: the
 * median time of one brush step (one tool application over 1 cm of stroke,
 * including regrowing the strands it touched and collision) over 100 steps per
 * tool, and the time to undo and redo. One JSON object per line with "case",
 * "ms" (the median) and "threads" (regrowth's threads: BENCH_THREADS, by default
 * one per core). Run: npm run bench
 */
import { createMannequin } from '../src/core/mannequin.ts';
import { hairAreaCm2 } from '../src/core/hair-area.ts';
import { prepareHead } from '../src/core/hair-model.ts';
import { resolveParams } from '../src/core/params.ts';
import type { Vec3 } from '../src/core/vec3.ts';
import { StyleSession } from '../src/style/style-session.ts';
import { ScalpDraft } from '../src/editor/scalp-draft.ts';
import { headReference } from '../src/style/style-document.ts';
import { defaultToolParams } from '../src/tools/tool-params.ts';
import type { StrokeSettings } from '../src/tools/stroke.ts';
import type { ToolSample } from '../src/tools/tool-sample.ts';
import { startRegrowthThreads } from '../src/cli/regrowth-threads.ts';
import { availableParallelism } from 'node:os';

const STRANDS = 144_360, STEPS = Number(process.env.BENCH_STEPS ?? 100);
const stats = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const r = (x: number) => Math.round(x * 100) / 100;
  return { ms: r(s[Math.floor(s.length / 2)]), min: r(s[0]), p90: r(s[Math.floor(s.length * 0.9)]), runs: s.length };
};
const threads = Number(process.env.BENCH_THREADS ?? availableParallelism());
if (threads > 1) await startRegrowthThreads(threads - 1).ready();
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify({ ...o, threads }) + '\n');

const head = createMannequin();
const prepared0 = prepareHead(head, 256);
const params = resolveParams({ density: STRANDS / hairAreaCm2(head, prepared0.hairArea) });
const session = StyleSession.grow(prepared0, params, headReference(head));
const strands = session.model.strands.strandCount;

/** Samples 1 cm apart on a loop around the head at height y, radius r (cm), from angle `start` (0: the face), the tool pointing `dir(angle)`. */
function loop(y: number, r: number, count: number, dir: (a: number) => Vec3, start = 0): ToolSample[] {
  return Array.from({ length: count }, (_, k) => { const a = start + k / r; return { position: [r * Math.sin(a), y, r * Math.cos(a)], direction: dir(a) }; });
}
const up = (): Vec3 => [0, 1, 0];
const inward = (a: number): Vec3 => [-Math.sin(a), 0, -Math.cos(a)];
const outward = (a: number): Vec3 => [Math.sin(a), 0, Math.cos(a)];

const tools: [StrokeSettings, ToolSample[]][] = [
  [{ tool: 'comb', params: defaultToolParams('comb'), symmetry: false }, loop(-2, 11, STEPS + 1, up)],
  [{ tool: 'scissors', params: defaultToolParams('scissors'), symmetry: false }, loop(-12, 11, STEPS + 1, up)],
  [{ tool: 'curler', params: defaultToolParams('curler'), symmetry: false }, loop(-6, 11, STEPS + 1, outward)],
  // The dryer about 15 cm from the hair, then about 8 cm.
  [{ tool: 'dryer', params: defaultToolParams('dryer'), symmetry: false }, loop(0, 25, STEPS + 1, inward)],
  [{ tool: 'dryer', params: defaultToolParams('dryer'), symmetry: false }, loop(0, 18, STEPS + 1, inward)],
  [{ tool: 'brush', params: defaultToolParams('brush'), symmetry: false }, loop(-4, 11, STEPS + 1, up)],
  [{ tool: 'fluff', params: defaultToolParams('fluff'), symmetry: false }, loop(0, 11, STEPS + 1, up)],
  // Grab takes hold of the hair at the surface where the stroke starts (the back of the head) and drags it along.
  [{ tool: 'grab', params: defaultToolParams('grab'), symmetry: false }, loop(-4, 10, STEPS + 1, up, Math.PI)],
  [{ tool: 'length', params: defaultToolParams('length'), symmetry: false }, loop(-3, 11, STEPS + 1, up)],
  [{ tool: 'puff', params: defaultToolParams('puff'), symmetry: false }, loop(0, 11, STEPS + 1, up)],
  [{ tool: 'smooth', params: defaultToolParams('smooth'), symmetry: false }, loop(-4, 11, STEPS + 1, up)],
  [{ tool: 'clump', params: defaultToolParams('clump'), symmetry: false }, loop(-6, 11, STEPS + 1, up)],
];

// Warm-up: JIT every tool once on a short stroke, then put the hair back.
for (const [settings, path] of tools) {
  const s = session.beginStroke(settings);
  for (const smp of path.slice(0, 6)) s.add(smp);
  s.cancel();
}

for (const [settings, path] of tools) {
  const stroke = session.beginStroke(settings);
  stroke.add(path[0]);
  const times: number[] = [];
  let touched = 0;
  for (const smp of path.slice(1)) {
    const t = performance.now();
    touched += stroke.add(smp);
    times.push(performance.now() - t);
  }
  stroke.end();
  // The hair's outer surface is about 10 cm from the head's axis at these heights.
  const r = Math.round(Math.hypot(path[0].position[0], path[0].position[2]));
  const where = settings.tool === 'dryer' ? ` ${r - 10} cm from the hair` : '';
  emit({ case: `brush step ${settings.tool}${where}`, ...stats(times), strands, changedPerStep: Math.round(touched / times.length) });
  // Undo and redo the whole 100 cm stroke, a few times.
  const undo: number[] = [], redo: number[] = [];
  for (let r = 0; r < 5; r++) {
    let t = performance.now(); session.undo(); undo.push(performance.now() - t);
    t = performance.now(); session.redo(); redo.push(performance.now() - t);
  }
  emit({ case: `undo ${settings.tool}${where} stroke of ${STEPS} cm`, ...stats(undo), strands });
  emit({ case: `redo ${settings.tool}${where} stroke of ${STEPS} cm`, ...stats(redo), strands });
}

// Undo of single steps: one-step operations, then undone one by one.
const stepTimes: number[] = [];
const comb = { tool: 'comb' as const, params: defaultToolParams('comb'), symmetry: false };
const path = loop(-2, 11, 41, up);
for (let k = 0; k + 1 < path.length; k++) session.apply({ ...comb, path: [path[k], path[k + 1]] });
for (let k = 0; k + 1 < path.length; k++) { const t = performance.now(); session.undo(); stepTimes.push(performance.now() - t); }
emit({ case: 'undo one comb step', ...stats(stepTimes), strands });

const braidTimes: number[] = [], braidUndo: number[] = [];
for (let r = 0; r < 5; r++) {
  let t = performance.now();
  session.apply({ tool: 'braid', params: defaultToolParams('braid'), clusters: [{ regions: ['back left'] }, { regions: ['nape'] }, { regions: ['back right'] }], symmetry: false });
  braidTimes.push(performance.now() - t);
  t = performance.now(); session.undo(); braidUndo.push(performance.now() - t);
}
emit({ case: 'braid (back left, nape, back right)', ...stats(braidTimes), strands });
emit({ case: 'undo braid', ...stats(braidUndo), strands });
emit({ case: 'history memory', ms: 0, steps: session.history.undoCount + session.history.redoCount, bytes: session.history.bytes });

// The scalp brushes (delete, add on the bare forehead, part): a dab or a line drafts the scalp at once; the hair then regrows
// from it (grown and draped) with the style replayed, here on a session with no operations.
const scalpSession = StyleSession.grow(prepared0, params, headReference(head));
const scalpEdits: [string, (d: ScalpDraft) => void][] = [
  ['delete hair dab', (d) => d.paint(scalpSession, 'remove', [0, 12, 2], defaultToolParams('delete').radius, undefined, {})],
  ['add hair dab', (d) => d.paint(scalpSession, 'add', [0, 8, 10], defaultToolParams('add').radius)],
  ['part line', (d) => d.part(scalpSession, { points: [[3, 11.5, 6], [3, 12, 2], [3, 11.5, -2]], reach: defaultToolParams('part').radius })],
];
for (const [name, edit] of scalpEdits) {
  const draft = new ScalpDraft();
  let t = performance.now();
  edit(draft);
  const drafted = performance.now() - t;
  t = performance.now();
  const regrown = scalpSession.withScalp(draft.edit(scalpSession));
  emit({ case: `scalp brush ${name}, drafted`, ms: Math.round(drafted * 100) / 100, strands });
  emit({ case: `scalp brush ${name}, hair regrown`, ms: Math.round(performance.now() - t), strands: regrown.model.strands.strandCount });
}
