/**
 * Benchmark of hair physics (issue 16) on the default hair of the mannequin and
 * the Lee Perry-Smith scan: how it drapes (spikes, face covered; drape-metrics.ts)
 * and the time each measurement takes. One JSON object per line: {"case", "ms"
 * (median over the runs), "cpuMs" (the same in CPU time), "runs", and the case's values}. Run: npm run bench:physics
 */
import { FACE_OVAL, faceCoverage, faceRaster, spikeShare } from '../src/core/drape-metrics.ts';
import { defaultHairs, type DefaultHair } from './default-hair.ts';
import { createMannequin } from '../src/core/mannequin.ts';
import { hairAreaCm2 } from '../src/core/hair-area.ts';
import { prepareHead, type HairModel, type PreparedHead } from '../src/core/hair-model.ts';
import { DEFAULT_PARAMS, resolveParams, type ModelParams } from '../src/core/params.ts';
import { growDrapedHair } from '../src/physics/grown-hair.ts';
import { bodySdf } from '../src/physics/body-sdf.ts';
import { GuideSim, LIVE_SETTINGS, SIM_DT, type SimSettings } from '../src/physics/guide-sim.ts';
import { drapeSettings, DEFAULT_DRAPE } from '../src/physics/drape.ts';
import { followGuides } from '../src/physics/follow-guides.ts';
import { LOD_STRIDES } from '../src/render/hair-lines.ts';
import { readFileSync } from 'node:fs';
import { parseStyleDocument } from '../src/style/read-style.ts';
import { StyleSession } from '../src/style/style-session.ts';
import { LivePhysics } from '../src/editor/live-physics.ts';
import { MODIFIER_KINDS, newModifier } from '../src/tools/modifiers/modifier-params.ts';

const RUNS = Number(process.env.BENCH_RUNS ?? 5);

/** A row: `measure` is timed `runs` (or RUNS) times and its last values are printed. */
interface BenchCase {
  name: string;
  runs?: number;
  measure(): Record<string, number>;
}

/** A simulation step takes milliseconds, and a loaded machine's noise needs more of them for a steady median. */
const STEP_RUNS = Math.max(RUNS, 30);

const round = (x: number, digits: number) => Math.round(x * 10 ** digits) / 10 ** digits;
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const emit = (o: Record<string, unknown>) => process.stdout.write(JSON.stringify(o) + '\n');

/** The drape of one head's hair; each call builds what it needs (the head's BVH, the face seen from the front) itself. */
const drapeCases = ({ name, head, strands }: DefaultHair, hair: string): BenchCase[] => [
  { name: `spikes ${name}${hair}`, measure: () => ({ share: round(spikeShare(head, strands), 4), strands: strands.strandCount }) },
  // The words read literally (a spike drops less than 35° below the horizontal), for comparison.
  { name: `spikes 35° ${name}${hair}`, measure: () => ({ share: round(spikeShare(head, strands, undefined, 35), 4), strands: strands.strandCount }) },
  { name: `face covered ${name}${hair}`, measure: () => ({ share: round(faceCoverage(head, strands, faceRaster(head, undefined, FACE_OVAL)), 4), strands: strands.strandCount }) },
  { name: `eyes nose mouth covered ${name}${hair}`, measure: () => ({ share: round(faceCoverage(head, strands), 4), strands: strands.strandCount }) },
];

/** The default groom grown with `strands` strands on the mannequin. */
function groomOf(prepared: PreparedHead, strands: number): { model: HairModel; params: ModelParams } {
  const params = resolveParams({ density: strands / hairAreaCm2(prepared.head, prepared.hairArea) }, DEFAULT_PARAMS);
  return { model: growDrapedHair(prepared, params).model, params };
}

/** A simulation of the groom's key hairs, run for a second of the head turning about the vertical at 90°/s, for the steps to time. */
function turningSim(prepared: PreparedHead, model: HairModel, settings: SimSettings): () => void {
  const count = model.keys.strandCount, nodes = model.keys.offsets()[1];
  const hair = new Float32Array(count).map((_, w) => model.wispOffsets[w + 1] - model.wispOffsets[w]);
  const sim = new GuideSim({ sdf: bodySdf(prepared.head), buffers: prepared.buffers }, model.keys.positions(), nodes, count, new Uint8Array(count).fill(1), hair, settings);
  let angle = 0;
  const step = () => { angle += Math.PI / 2 * SIM_DT; sim.setPose([0, Math.sin(angle / 2), 0, Math.cos(angle / 2)]); sim.step(); };
  for (let s = 0; s < 60; s++) step();
  return step;
}

/** Simulation speed: one step of the 144,360-strand groom's key hairs, live and draping; strands following them on the 80,100-strand groom at each level of detail. */
function speedCases(): BenchCase[] {
  const prepared = prepareHead(createMannequin(), DEFAULT_PARAMS.collisionResolution);
  const big = groomOf(prepared, 144_360), usual = groomOf(prepared, 80_100);
  const guides = big.model.keys.strandCount, nodes = big.params.segments + 1;
  const live = turningSim(prepared, big.model, LIVE_SETTINGS), drape = turningSim(prepared, big.model, drapeSettings(DEFAULT_DRAPE, big.params.gravity));
  const keys = usual.model.keys.positions(), out = new Float32Array(usual.model.strands.positions().length);
  return [
    { name: `simulation step live, 144,360-strand groom, one core`, runs: STEP_RUNS, measure: () => { live(); return { guides, nodes }; } },
    // The drape meets the hair grid every other step: two steps, halved.
    { name: `simulation step drape, 144,360-strand groom, one core`, runs: STEP_RUNS, measure: () => { drape(); drape(); return { guides, nodes, stepsTimed: 2 }; } },
    ...LOD_STRIDES.map((stride) => {
      const which = Uint32Array.from({ length: Math.ceil(usual.model.strands.strandCount / stride) }, (_, k) => k * stride);
      return { name: `strands follow the guides, 80,100 strands, every ${stride}`, measure: () => { followGuides(usual.model, keys, usual.params, which, out); return { strands: which.length }; } };
    }),
  ];
}

/**
 * A frame of the editor's live physics (LivePhysics.frame: a step, the followed
 * strands, the style's modifiers on them) on the 80,100-strand groom, the head
 * turning at 90°/s, every 4th strand (the app's stride in motion): without
 * modifiers, and with every kind on.
 */
function liveFrameCases(prepared: PreparedHead): BenchCase[] {
  const params = resolveParams({ density: 80_100 / hairAreaCm2(prepared.head, prepared.hairArea) }, DEFAULT_PARAMS);
  const head = { name: 'mannequin', vertices: prepared.head.positions.length / 3, triangles: prepared.head.indices.length / 3 };
  return [[], MODIFIER_KINDS.map((kind, k) => newModifier(kind, k + 1))].map((modifiers) => {
    const session = StyleSession.grow(prepared, params, head, { limit: 1, strandBudget: 0 });
    session.setModifiers(modifiers);
    const physics = new LivePhysics();
    let time = 0, angle = 0;
    const frame = () => {
      time += SIM_DT * 1000; angle += Math.PI / 2 * SIM_DT;
      return physics.frame(session, { type: 'pose', q: [0, Math.sin(angle / 2), 0, Math.cos(angle / 2)], time, stride: 4 }).message;
    };
    for (let f = 0; f < 30; f++) frame();
    return {
      name: `live physics frame, 80,100 strands, every 4, ${modifiers.length ? 'all modifiers' : 'no modifiers'}`, runs: STEP_RUNS,
      measure: () => { const m = frame(); return { followMs: round(m.ms.followMs, 1), points: (m.points?.length ?? 0) / 3 }; },
    };
  });
}

/** A styled groom (examples/braid.coif.json) with physics on and the head still for 5 s: the most any key node moves. */
function sagCase(prepared: PreparedHead): BenchCase {
  const file = new URL('../examples/braid.coif.json', import.meta.url);
  const doc = parseStyleDocument(readFileSync(file, 'utf8'), 'examples/braid.coif.json');
  const model = StyleSession.replay(prepared, doc, { limit: 1, strandBudget: 0 }).model;
  const count = model.keys.strandCount, nodes = model.keys.offsets()[1], rest = model.keys.positions();
  const hair = new Float32Array(count).map((_, w) => model.wispOffsets[w + 1] - model.wispOffsets[w]);
  return {
    name: 'styled groom still for 5 s, physics on (examples/braid.coif.json)',
    measure: () => {
      const sim = new GuideSim({ sdf: bodySdf(prepared.head), buffers: prepared.buffers }, rest, nodes, count, new Uint8Array(count).fill(1), hair, LIVE_SETTINGS);
      for (let s = 0; s < 5 / SIM_DT; s++) sim.step();
      let most = 0;
      for (let i = 0; i < rest.length; i += 3) most = Math.max(most, Math.hypot(sim.x[i] - rest[i], sim.x[i + 1] - rest[i + 1], sim.x[i + 2] - rest[i + 2]));
      return { largestMoveMm: round(most * 10, 4), guides: count, nodes };
    },
  };
}

// The paper's hair (neither parted from the face nor draped, as before issue 16) beside the default hair.
const cases: BenchCase[] = [
  ...speedCases(),
  ...liveFrameCases(prepareHead(createMannequin(), DEFAULT_PARAMS.collisionResolution)),
  sagCase(prepareHead(createMannequin(), DEFAULT_PARAMS.collisionResolution)),
  ...(await defaultHairs({ settleSteps: 0, faceClear: 0 })).flatMap((h) => drapeCases(h, ' paper')),
  ...(await defaultHairs()).flatMap((h) => drapeCases(h, '')),
];
for (const c of cases) {
  c.measure(); // warm-up: JIT
  const times: number[] = [], cpu: number[] = [];
  let values: Record<string, number> = {};
  const runs = c.runs ?? RUNS;
  for (let r = 0; r < runs; r++) {
    const t = performance.now(), u = process.cpuUsage();
    values = c.measure();
    times.push(performance.now() - t);
    const used = process.cpuUsage(u);
    cpu.push((used.user + used.system) / 1000);
  }
  // A case that times several steps at once reports one. cpuMs: the process's CPU time (all its threads), which a
  // loaded machine inflates less than the wall clock's ms.
  const per = values.stepsTimed ?? 1;
  emit({ case: c.name, ms: round(median(times) / per, 1), cpuMs: round(median(cpu) / per, 1), runs, ...values });
}
