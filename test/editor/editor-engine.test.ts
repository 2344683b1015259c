import { describe, expect, it } from 'vitest';
import { EditorEngine } from '../../src/editor/editor-engine.ts';
import type { FromWorker, HairMessage, HairPatchMessage, ScalpMessage, ToWorker } from '../../src/editor/editor-protocol.ts';
import { resolveParams } from '../../src/core/params.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import type { Operation } from '../../src/style/operation.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import type { StrokeSettings } from '../../src/tools/stroke.ts';
import { COIF_AXES } from '../../src/core/axes.ts';
import { writeStyleDocument } from '../../src/style/style-document.ts';
import { newModifier } from '../../src/tools/modifiers/modifier-params.ts';
import { firstDifference, RESOLUTION } from '../tools/fixtures.ts';

const PARAMS = resolveParams({ density: 12, wispSize: 8, length: 24, segments: 16, collisionResolution: RESOLUTION });
const line = (from: Vec3, to: Vec3, n: number, direction: Vec3 = [0, 0, 1]) =>
  Array.from({ length: n + 1 }, (_, k) => ({ position: from.map((v, i) => v + (to[i] - v) * k / n) as Vec3, direction }));
const COMB: StrokeSettings = { tool: 'comb', params: defaultToolParams('comb'), symmetry: false };
const combOp = (from: Vec3, to: Vec3): Operation => ({ ...COMB, path: line(from, to, 6) } as Operation);
/** A dab that leaves the crown bare. */
const BARE: ToWorker = { type: 'scalpPaint', mode: 'remove', centre: [0, 12, 2], radius: 4 };

/** An engine on the mannequin, and every message it sent. */
async function started() {
  const out: FromWorker[] = [];
  const engine = new EditorEngine((m) => out.push(m));
  await engine.request({ type: 'init', params: PARAMS });
  return { engine, out };
}
const of = <T extends FromWorker['type']>(out: FromWorker[], type: T) => out.filter((m): m is Extract<FromWorker, { type: T }> => m.type === type);
const lastHair = (out: FromWorker[]) => of(out, 'hair').at(-1)!;
const samePoints = (a: HairMessage, b: HairMessage) => firstDifference(a.points, b.points) === -1 && firstDifference(a.offsets, b.offsets) === -1;

describe('editor engine', () => {
  it('answers requests in order, each once its hair is sent, a failed one with its error', async () => {
    const out: FromWorker[] = [];
    const engine = new EditorEngine((m) => out.push(m));
    const requests: ToWorker[] = [
      { type: 'new', params: PARAMS },
      { type: 'init', params: PARAMS },
      { type: 'apply', operation: combOp([5, 12, 4], [8, -2, -4]) },
      { type: 'apply', operation: combOp([-5, 12, 4], [-8, -2, -4]) },
      { type: 'undo' },
      { type: 'redo' },
      { type: 'goto', done: 0 },
    ];
    const answered: [number, string[]][] = [];
    await Promise.all(requests.map((r, i) => engine.request(r).then(() => answered.push([i, out.map((m) => m.type === 'hair' ? m.cause : m.type)]))));
    expect(answered.map(([i]) => i)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    // The first failed (no head yet), the rest each sent its hair; each is answered only once its own messages are out.
    const sent = ['error', 'head', 'scalp', 'grow', 'comb', 'comb', 'undo', 'redo', 'history'];
    expect(answered.at(-1)![1]).toEqual(sent);
    const through = [1, 4, 5, 6, 7, 8, 9];
    answered.forEach(([i, at]) => expect(at.length, `request ${i}`).toBeGreaterThanOrEqual(through[i]));
    expect(of(out, 'error')[0]).toMatchObject({ during: 'new', message: 'no head loaded yet' });
    expect(lastHair(out).history).toEqual({ done: [], undone: ['Comb', 'Comb'], fixed: 0 });
  });

  it('coalesces the samples that come while one is applied, to the hair of applying them all', async () => {
    const samples = line([5, 12, 4], [9, -4, -6], 24);
    // One at a time: every sample answered with its own patch.
    const one = await started();
    await one.engine.request({ type: 'strokeBegin', settings: COMB });
    for (const sample of samples) await one.engine.request({ type: 'strokeSample', sample });
    await one.engine.request({ type: 'strokeEnd', commit: true });
    expect(of(one.out, 'hairPatch')).toHaveLength(samples.length);
    // All at once: the samples queued behind the first join its answer.
    const all = await started();
    const answers = [all.engine.request({ type: 'strokeBegin', settings: COMB }), ...samples.map((sample) => all.engine.request({ type: 'strokeSample', sample }))];
    await Promise.all(answers);
    const patches = of(all.out, 'hairPatch');
    expect(patches.length).toBeGreaterThan(0);
    expect(patches.length).toBeLessThan(samples.length / 4);
    // The last patch already holds the hair of every sample.
    const last: HairPatchMessage = patches.at(-1)!, oneLast = of(one.out, 'hairPatch').at(-1)!;
    expect(firstDifference(last.points, oneLast.points)).toBe(-1);
    expect(firstDifference(last.strands, oneLast.strands)).toBe(-1);
    // Only the touched wisps' key hairs travel, and they are the ones the whole hair then shows.
    expect(firstDifference(last.keyPoints, oneLast.keyPoints)).toBe(-1);
    const whole = lastHair(one.out);
    expect(last.keyPoints.length).toBeLessThan(whole.keyPoints.length / 2);
    for (let k = 0, at = 0; k < last.wisps.length; k += 2) {
      const a = whole.keyOffsets[last.wisps[k]] * 3, b = whole.keyOffsets[last.wisps[k] + last.wisps[k + 1]] * 3;
      expect(firstDifference(last.keyPoints.subarray(at, at + b - a), whole.keyPoints.subarray(a, b))).toBe(-1);
      at += b - a;
    }
    await all.engine.request({ type: 'strokeEnd', commit: true });
    const a = lastHair(all.out), b = lastHair(one.out);
    expect(a.cause).toBe('stroke');
    expect(samePoints(a, b)).toBe(true);
    expect(a.document).toBe(b.document);
  });

  it('leaves the session, the selection and the scalp as they were when a request fails, and says why', async () => {
    const { engine, out } = await started();
    await engine.request({ type: 'apply', operation: combOp([5, 12, 4], [8, -2, -4]) });
    await engine.request({ type: 'select', selection: { regions: ['fringe left'] }, isolate: 'fringe left' });
    await engine.request({ type: 'scalpGrowth', region: 0, dir: [1, 0.2, 0] });
    const session = engine.session!, document = lastHair(out).document!, flags = of(out, 'flags').at(-1)!.flags;
    const scalp = of(out, 'scalp').at(-1)!;
    expect(lastHair(out).cause).toBe('scalp');
    const failing: [ToWorker, RegExp][] = [
      [{ type: 'open', style: { name: 'broken.coif.json', text: '{"format": "coif-style", "version": 3' } }, /broken\.coif\.json/],
      [{ type: 'open', style: { name: 'other.coif.json', text: document.replace(/"vertices": */, '$&1') } }, /made on head "mannequin" \(118500 vertices/],
      [{ type: 'loadHead', name: 'bad.obj', bytes: new TextEncoder().encode('v 0 0 nope\nf 1 2 3\n').buffer, params: PARAMS }, /bad\.obj/],
      [{ type: 'params', params: { ...PARAMS, density: -3 } }, /density/],
      [{ type: 'scalpGrowth', region: 0, dir: [0, 0, 0] }, /zero/],
      [{ type: 'scalpGrowth', region: 17, dir: [1, 0, 0] }, /region 17/],
      [{ type: 'apply', operation: { ...combOp([0, 0, 0], [1, 1, 1]), params: { radius: -1 } } as Operation }, /radius/],
    ];
    for (const [request, reason] of failing) {
      const sent = out.length;
      await engine.request(request);
      expect(out.slice(sent).map((m) => m.type), request.type).toEqual(['error']);
      expect(out.at(-1)).toMatchObject({ type: 'error', during: request.type, message: expect.stringMatching(reason) });
      expect(engine.session).toBe(session);
    }
    // The same hair, groom and scalp; the selection as chosen; the draft as it was (the next edit starts from it).
    expect(writeStyleDocument(session.document())).toBe(document);
    await engine.request({ type: 'undo' });
    await engine.request({ type: 'redo' });
    expect(lastHair(out).document).toBe(document);
    expect(firstDifference(lastHair(out).flags, flags)).toBe(-1);
    await engine.request({ type: 'scalpGrowth', region: 1, dir: [0, 0.3, 1] });
    const after: ScalpMessage = of(out, 'scalp').at(-1)!;
    expect(after.growth.regions[0]).toEqual(scalp.growth.regions[0]);
    expect(firstDifference(after.triangles, scalp.triangles)).toBe(-1);
  });

  it('keeps the imported hair a style starts from when New fails', async () => {
    const { engine, out } = await started();
    await engine.request({ type: 'export', base: 'grown', options: { format: 'hair', curves: 'strands', head: 'none', units: 'cm', up: 'y' } });
    const [file] = of(out, 'exported')[0].files;
    await engine.request({ type: 'importHair', hair: { name: file.name, bytes: file.bytes.slice().buffer, units: 'cm', axes: COIF_AXES }, params: PARAMS });
    await engine.request({ type: 'apply', operation: combOp([5, 12, 4], [8, -2, -4]) });
    const styled = lastHair(out);
    expect(styled.imported).toBe(true);
    await engine.request({ type: 'new', params: { ...PARAMS, length: -1 } });
    expect(out.at(-1)).toMatchObject({ type: 'error', during: 'new', message: expect.stringMatching(/length/) });
    // Opening the style again finds the hair it starts from.
    await engine.request({ type: 'open', style: { name: 'styled.coif.json', text: styled.document! } });
    expect(lastHair(out)).toMatchObject({ cause: 'open', imported: true, document: styled.document });
    expect(samePoints(lastHair(out), styled)).toBe(true);
  });

  it('settles a scalp dab only once the hair has regrown from it, the dabs queued with it joining that regrowth', async () => {
    const { engine, out } = await started();
    const sent = out.length;
    const causesAt: string[][] = [];
    const dabs = [BARE, { ...BARE, centre: [1, 12, 0] as Vec3 }, { ...BARE, centre: [-1, 12, 0] as Vec3 }];
    await Promise.all(dabs.map((d) => engine.request(d).then(() => causesAt.push(out.slice(sent).map((m) => m.type === 'hair' ? m.cause : m.type)))));
    // Each dab's scalp at once, one regrowth for the three, and every answer after it.
    const expected = ['scalp', 'scalp', 'scalp', 'scalp'];
    for (const causes of causesAt) expect(causes).toEqual(expected);
    expect(lastHair(out).document).toContain('"scalp"');
    expect(lastHair(out).history.done).toEqual(['Delete hair']);
    // A dab that changes nothing regrows nothing, and is answered at once.
    const quiet = out.length;
    await engine.request({ ...BARE, centre: [0, 60, 0], radius: 1 });
    expect(out.length).toBe(quiet);
  });

  it('makes a dragged scalp brush one step of the history, however often the hair regrew during the drag', async () => {
    const { engine, out } = await started();
    await engine.request({ type: 'apply', operation: combOp([5, 12, 4], [8, -2, -4]) });
    const before = lastHair(out);
    // One drag: each dab awaited, so the hair regrows after each; those after the first go on it.
    const drag = (centres: Vec3[], mode: 'remove' | 'add') => centres.reduce((p, centre, k) =>
      p.then(() => engine.request({ type: 'scalpPaint', mode, centre, radius: 3, ...(k > 0 ? { joins: true } : {}) })), Promise.resolve());
    const regrowths = of(out, 'hair').length;
    await drag([[0, 12, 2], [2, 12, 0], [4, 11, -2]], 'remove');
    expect(of(out, 'hair').length - regrowths, 'a regrowth per dab').toBe(3);
    const dragged = lastHair(out);
    expect(dragged.history).toEqual({ done: ['Comb', 'Delete hair'], undone: [], fixed: 0 });
    // A second drag is a step of its own, even one that dabs where the first left off.
    await drag([[4, 11, -2], [6, 10, -4]], 'remove');
    expect(lastHair(out).history.done).toEqual(['Comb', 'Delete hair', 'Delete hair']);
    await engine.request({ type: 'undo' });
    expect(samePoints(lastHair(out), dragged)).toBe(true);
    // One undo takes the whole first drag back, to the hair before it.
    await engine.request({ type: 'undo' });
    expect(samePoints(lastHair(out), before)).toBe(true);
    expect(lastHair(out).document).toBe(before.document);
    expect(lastHair(out).history).toEqual({ done: ['Comb'], undone: ['Delete hair', 'Delete hair'], fixed: 0 });
    await engine.request({ type: 'redo' });
    expect(samePoints(lastHair(out), dragged)).toBe(true);
    // A dab that goes on a drag after another step (the redo) is a step of its own.
    await engine.request({ type: 'scalpPaint', mode: 'add', centre: [0, 12, 2], radius: 3, joins: true });
    expect(lastHair(out).history.done).toEqual(['Comb', 'Delete hair', 'Add hair']);
  });

  it('undoes and redoes a scalp edit as one step, and the steps around it', async () => {
    const { engine, out } = await started();
    await engine.request({ type: 'apply', operation: combOp([5, 12, 4], [8, -2, -4]) });
    const before = lastHair(out);
    await engine.request(BARE);
    const regrown = lastHair(out);
    expect(regrown.history.done).toEqual(['Comb', 'Delete hair']);
    expect(regrown.points.length).toBeLessThan(before.points.length);
    await engine.request({ type: 'apply', operation: combOp([-5, 12, 4], [-8, -2, -4]) });
    const combed = lastHair(out);
    await engine.request({ type: 'undo' });
    expect(samePoints(lastHair(out), regrown)).toBe(true);
    expect(lastHair(out).document).toBe(regrown.document);
    // Nothing done since the regrowth: the next undo takes the scalp edit back, whole.
    const scalps = of(out, 'scalp').length;
    await engine.request({ type: 'undo' });
    expect(samePoints(lastHair(out), before)).toBe(true);
    expect(lastHair(out).document).toBe(before.document);
    expect(lastHair(out).document).not.toContain('"scalp"');
    expect(of(out, 'scalp').length).toBe(scalps + 1);
    await engine.request({ type: 'undo' });
    expect(lastHair(out).history.done).toEqual([]);
    // Redo comes forward through the comb, the scalp edit and the comb after it.
    for (const expected of [before, regrown, combed]) {
      await engine.request({ type: 'redo' });
      expect(samePoints(lastHair(out), expected)).toBe(true);
      expect(lastHair(out).document).toBe(expected.document);
    }
    // A new step after undoing the scalp edit leaves nothing to redo into.
    await engine.request({ type: 'undo' });
    await engine.request({ type: 'undo' });
    await engine.request({ type: 'apply', operation: combOp([0, 12, 6], [0, 0, 10]) });
    const fresh = lastHair(out);
    await engine.request({ type: 'redo' });
    expect(lastHair(out)).toBe(fresh);
    expect(fresh.document).not.toContain('"scalp"');
  });

  it('undoes a parting line drawn on the scalp', async () => {
    const { engine, out } = await started();
    const grown = lastHair(out);
    await engine.request({ type: 'scalpPart', points: [[2, 11, 8], [2, 12, 2], [2, 11.5, -3]], reach: 3 });
    const parted = lastHair(out);
    expect(parted.document).toContain('"parts"');
    expect(samePoints(parted, grown)).toBe(false);
    await expect(engine.request({ type: 'scalpPart', points: [[2, 11, 8]], reach: 3 })).resolves.toBeUndefined();
    expect(of(out, 'error').at(-1)!.message).toMatch(/parts\[1\]\.points must hold 2/);
    expect(lastHair(out)).toBe(parted);
    await engine.request({ type: 'undo' });
    expect(samePoints(lastHair(out), grown)).toBe(true);
    await engine.request({ type: 'redo' });
    expect(samePoints(lastHair(out), parted)).toBe(true);
    await engine.request({ type: 'scalpPartsClear' });
    expect(lastHair(out).document).toContain('"parts": []');
  });

  it('lists every step in the history, scalp edits and colour changes among the operations, and goes to each as it was', async () => {
    const { engine, out } = await started();
    const after: HairMessage[] = [lastHair(out)], scalps: ScalpMessage[] = [of(out, 'scalp').at(-1)!];
    const steps: ToWorker[] = [
      { type: 'apply', operation: combOp([5, 12, 4], [8, -2, -4]) },
      { type: 'scalpPart', points: [[2, 11, 8], [2, 12, 2], [2, 11.5, -3]], reach: 3 },
      BARE,
      { type: 'colour', colour: { melanin: 0.3, redness: 0.6, variation: 0.1, seed: 0 } },
      { type: 'modifiers', modifiers: [newModifier('frizz')] },
      { type: 'apply', operation: combOp([-5, 12, 4], [-8, -2, -4]) },
    ];
    for (const step of steps) {
      await engine.request(step);
      after.push(lastHair(out));
      scalps.push(of(out, 'scalp').at(-1)!);
    }
    const labels = ['Comb', 'Part', 'Delete hair', 'Style colour', 'Add frizz', 'Comb'];
    expect(lastHair(out).history).toEqual({ done: labels, undone: [], fixed: 0 });
    // Each the state right after its step: hair, document (scalp, colour, modifiers), the scalp shown and the history.
    for (const done of [3, 0, 6, 2, 1, 5, 4, 2, 6]) {
      await engine.request({ type: 'goto', done });
      const h = lastHair(out);
      expect(h.history, `goto ${done}`).toEqual({ done: labels.slice(0, done), undone: labels.slice(done), fixed: 0 });
      expect(samePoints(h, after[done]), `goto ${done}`).toBe(true);
      expect(h.document, `goto ${done}`).toBe(after[done].document);
      const scalp = of(out, 'scalp').at(-1)!;
      expect(firstDifference(scalp.triangles, scalps[done].triangles), `goto ${done}`).toBe(-1);
      expect(scalp.growth, `goto ${done}`).toEqual(scalps[done].growth);
    }
    // Undo and redo step through the same entries, one each.
    await engine.request({ type: 'goto', done: 3 });
    await engine.request({ type: 'undo' });
    expect(lastHair(out).history.done).toEqual(labels.slice(0, 2));
    await engine.request({ type: 'redo' });
    await engine.request({ type: 'redo' });
    expect(lastHair(out).history.done).toEqual(labels.slice(0, 4));
    expect(samePoints(lastHair(out), after[4])).toBe(true);
  });
});

