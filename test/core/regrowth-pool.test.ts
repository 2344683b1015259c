import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { regrowWisps } from '../../src/core/strand-regrowth.ts';
import type { RegrowthPool } from '../../src/core/regrowth-pool.ts';
import { startRegrowthThreads } from '../../src/cli/regrowth-threads.ts';
import { Stroke, type StrokeSettings } from '../../src/tools/stroke.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { setCut, finishStep, type Groom } from '../../src/tools/groom.ts';
import { expectSameHair, headGroom, snapshot } from '../tools/fixtures.ts';

let pool: RegrowthPool;
beforeAll(async () => {
  const started = startRegrowthThreads(1);
  pool = started.pool;
  pool.uninstall();
  await started.ready();
});
afterAll(() => pool.uninstall());

/** Runs `f` with regrowth over the pool; returns how many wisps the worker regrew. */
function onThreads(f: () => void): number {
  const before = pool.workerWisps;
  pool.install();
  try { f(); } finally { pool.uninstall(); }
  return pool.workerWisps - before;
}

const strokes: [StrokeSettings, number][] = [
  [{ tool: 'dryer', params: defaultToolParams('dryer'), symmetry: false }, 18],
  [{ tool: 'fluff', params: defaultToolParams('fluff'), symmetry: false }, 11],
];

function style(g: Groom): void {
  // Cut strands too: they take the other path of regrowth.
  for (let i = 0; i < g.model.cut.length; i += 7) setCut(g, i, g.model.length[i] * 0.6);
  finishStep(g);
  for (const [settings, r] of strokes) {
    const stroke = new Stroke(g, settings);
    for (let k = 0; k < 8; k++) {
      const a = k / r;
      stroke.add({ position: [r * Math.sin(a), 0, r * Math.cos(a)], direction: settings.tool === 'dryer' ? [-Math.sin(a), 0, -Math.cos(a)] : [0, 1, 0] });
    }
  }
}

describe('regrowth over threads', () => {
  it('regrows whole hair bit for bit as one thread does, the worker taking a share', () => {
    const one = headGroom(), two = headGroom();
    const all = Uint32Array.from({ length: one.model.wispOffsets.length - 1 }, (_, w) => w);
    // Scramble the strands so that regrowth has everything to redo.
    for (const g of [one, two]) g.model.strands.positionsForWrite().fill(1);
    regrowWisps(one.model, all, one.params, one.prepared.buffers);
    const byWorker = onThreads(() => regrowWisps(two.model, all, two.params, two.prepared.buffers));
    expect(byWorker).toBeGreaterThan(0);
    expect(byWorker).toBeLessThan(all.length);
    expectSameHair(snapshot(one), snapshot(two));
  });

  it('styles bit for bit as one thread does: cuts, the dryer and fluffing', () => {
    const one = headGroom(), two = headGroom();
    style(one);
    const byWorker = onThreads(() => style(two));
    expect(byWorker).toBeGreaterThan(0);
    expectSameHair(snapshot(one), snapshot(two));
    expect(two.grownKeys).toEqual(one.grownKeys);
  });

  it('leaves hair on plain (not shared) arrays to the calling thread', () => {
    const g = headGroom();
    const sp = g.model.strands.positions();
    g.model.strands.replace(sp.slice(), g.model.strands.offsets());
    const all = Uint32Array.from({ length: g.model.wispOffsets.length - 1 }, (_, w) => w);
    expect(pool.regrow(g.model, all, g.params, g.prepared.buffers)).toBe(false);
  });
});
