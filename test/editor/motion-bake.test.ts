import { describe, expect, it } from 'vitest';
import { EditorEngine } from '../../src/editor/editor-engine.ts';
import type { FromWorker } from '../../src/editor/editor-protocol.ts';
import { BAKE_BUDGET_BYTES, type MotionBakeOptions } from '../../src/editor/motion-bake.ts';
import { resolveParams } from '../../src/core/params.ts';
import { openAlembicCurves } from '../../src/io/alembic-curves.ts';
import { bake } from '../../src/physics/bake.ts';
import { BUILTIN_MOTIONS, writeHeadMotion } from '../../src/physics/head-motion.ts';
import { RESOLUTION } from '../tools/fixtures.ts';

const PARAMS = resolveParams({ density: 12, wispSize: 8, length: 24, segments: 16, collisionResolution: RESOLUTION });
const GUIDES: MotionBakeOptions = { motion: 'turntable', seconds: 0.25, fps: 12, curves: 'guides' };

async function started() {
  const out: FromWorker[] = [];
  const engine = new EditorEngine((m) => out.push(m));
  await engine.request({ type: 'init', params: PARAMS });
  out.length = 0;
  return { engine, out };
}
const of = <T extends FromWorker['type']>(out: FromWorker[], type: T) => out.filter((m): m is Extract<FromWorker, { type: T }> => m.type === type);

describe('animated Alembic from the editor (bake)', () => {
  it('bakes the guides through a motion into an archive with a sample a frame, each the bake\'s own frame, reporting each frame', async () => {
    const { engine, out } = await started();
    await engine.request({ type: 'bake', id: 1, base: 'coif-groom', options: GUIDES });
    expect(of(out, 'error')).toEqual([]);
    expect(of(out, 'bakeProgress').map((m) => [m.frame, m.frames])).toEqual([[1, 3], [2, 3], [3, 3]]);
    const [file] = of(out, 'exported')[0].files;
    expect(file.name).toBe('coif-groom-turntable.abc');
    const abc = openAlembicCurves(file.bytes, file.name);
    const groom = engine.session!.groom;
    expect(abc.objects).toHaveLength(1);
    expect(abc.objects[0]).toMatchObject({ name: 'Guides', guide: true });
    expect(abc.objects[0].data.offsets.length - 1).toBe(groom.model.keys.strandCount);
    expect(abc.motion[0]).toMatchObject({ samples: 3, timePerCycle: 1 / 12 });
    expect(file.what).toBe(`3 frames of ${groom.model.keys.strandCount.toLocaleString('en')} guides through turntable`);
    // Every frame as the bake made it (it reuses its points: the archive must not end up with the last frame three times).
    const expected = Array.from(bake(groom, { motion: BUILTIN_MOTIONS.turntable, fps: 12, frames: 3, guides: true }), (f) => f.points.slice());
    for (let k = 0; k < 3; k++) expect(abc.positions(0, k)).toEqual(expected[k]);
    expect(abc.positions(0, 2)).not.toEqual(abc.positions(0, 0));
  });

  it('bakes every strand through a recorded motion', async () => {
    const { engine, out } = await started();
    const text = writeHeadMotion([{ t: 0, q: [0, 0, 0, 1], p: [0, 0, 0] }, { t: 0.1, q: [0, Math.sin(0.2), 0, Math.cos(0.2)], p: [0, 0, 0] }]);
    await engine.request({ type: 'bake', id: 1, base: 'g', options: { motion: { name: 'head-motion.json', text }, seconds: 1 / 6, fps: 12, curves: 'strands' } });
    const [file] = of(out, 'exported')[0].files;
    expect(file.name).toBe('g-motion.abc');
    const abc = openAlembicCurves(file.bytes, file.name);
    expect(abc.objects[0]).toMatchObject({ name: 'Strands', guide: false });
    expect(abc.objects[0].data.points.length).toBe(engine.session!.model.strands.positions().length);
    expect(abc.motion[0].samples).toBe(2);
  });

  it('refuses a bake over the budget before any work, saying why and what fits, and a bad recorded motion naming its file', async () => {
    const { engine, out } = await started();
    const history = engine.session!.document();
    await engine.request({ type: 'bake', id: 1, base: 'g', options: { motion: 'nod', seconds: 30, fps: 24, curves: 'strands' } });
    const [budget] = of(out, 'error');
    expect(budget.during).toBe('bake');
    expect(budget.message).toMatch(new RegExp(`^720 frames of every strand \\([\\d.]+ MB a frame\\) is about [\\d,]+ MB, more than the ${BAKE_BUDGET_BYTES / 1e6} MB an export in the browser may hold: choose Guides \\(about [\\d,]+ MB\\), or at most [\\d.]+ s at 24 fps, or bake every strand with coif simulate$`));
    expect(of(out, 'bakeProgress')).toEqual([]);
    await engine.request({ type: 'bake', id: 1, base: 'g', options: { motion: 'nod', seconds: 600, fps: 240, curves: 'guides' } });
    expect(of(out, 'error')[1].message).toMatch(/frames of the guides .* choose at most [\d.]+ s at 240 fps, or bake it with coif simulate/);

    await engine.request({ type: 'bake', id: 1, base: 'g', options: { ...GUIDES, motion: { name: 'spin.json', text: '{"format":"coif-head-motion","version":1,"samples":[]}' } } });
    expect(of(out, 'error')[2].message).toBe('spin.json: samples: no samples: a motion needs at least one');
    expect(of(out, 'exported')).toEqual([]);
    expect(engine.session!.document()).toEqual(history);
  });

  it('stops a bake when cancelled, between frames, or before its first frame when cancelled while it waits; a later bake goes on', async () => {
    const { engine, out } = await started();
    const baking = engine.request({ type: 'bake', id: 1, base: 'g', options: { ...GUIDES, seconds: 2 } });
    while (of(out, 'bakeProgress').length === 0) await new Promise((r) => setTimeout(r, 0));
    engine.cancelBake(1);
    await baking;
    expect(of(out, 'error')).toMatchObject([{ during: 'bake', message: 'the bake was cancelled' }]);
    expect(of(out, 'bakeProgress').length).toBeLessThan(24);

    out.length = 0;
    const waiting = [engine.request({ type: 'undo' }), engine.request({ type: 'bake', id: 2, base: 'g', options: GUIDES })];
    engine.cancelBake(2);
    await Promise.all(waiting);
    expect(of(out, 'error')).toMatchObject([{ during: 'bake', message: 'the bake was cancelled' }]);
    expect(of(out, 'bakeProgress')).toEqual([]);
    await engine.request({ type: 'bake', id: 3, base: 'g', options: GUIDES });
    expect(of(out, 'exported')).toHaveLength(1);
  });
});
