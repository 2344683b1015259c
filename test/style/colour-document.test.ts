import { describe, expect, it } from 'vitest';
import { parseStyleDocument, readStyleDocument, StyleError } from '../../src/style/read-style.ts';
import { headReference, writeStyleDocument } from '../../src/style/style-document.ts';
import { StyleSession } from '../../src/style/style-session.ts';
import { DEFAULT_PARAMS, resolveParams } from '../../src/core/params.ts';
import { strandPigments, type HairColour } from '../../src/core/hair-colour.ts';
import { mannequinPrepared, RESOLUTION } from '../tools/fixtures.ts';
import { EditorEngine } from '../../src/editor/editor-engine.ts';
import type { FromWorker, HairMessage } from '../../src/editor/editor-protocol.ts';

const colour: HairColour = {
  melanin: 0.7, redness: 0.2, tipMelanin: 0.3, tipRedness: 0.6, variation: 0.15, seed: 42,
  paint: [{ centre: [0, 10, 0], radius: 3, melanin: 0.1, redness: 0.9, strength: 0.8 }],
};
const doc = (c: unknown) => ({
  format: 'coif-style', version: 5, head: { name: 'mannequin', vertices: 18000, triangles: 36000 }, params: { ...DEFAULT_PARAMS }, colour: c, operations: [],
});
function errorOf(c: unknown): StyleError {
  try {
    readStyleDocument(JSON.parse(JSON.stringify(doc(c))));
  } catch (e) {
    expect(e).toBeInstanceOf(StyleError);
    return e as StyleError;
  }
  throw new Error('expected the document to be refused');
}

describe('the colour in a style document', () => {
  it('reads back as it was written', () => {
    const read = readStyleDocument(doc(colour));
    expect(read.colour).toEqual(colour);
    expect(readStyleDocument(JSON.parse(writeStyleDocument(read)))).toEqual(read);
    // A version 4 document (before colour) reads without one.
    expect(readStyleDocument({ ...doc(undefined), version: 4 }).colour).toBeUndefined();
    expect(writeStyleDocument(read)).toContain('"colour"');
    expect(writeStyleDocument({ ...read, colour: undefined })).not.toContain('"colour"');
  });

  it('names a bad field by its JSON path', () => {
    expect(errorOf({ ...colour, melanin: 1.5 }).path).toBe('colour.melanin');
    expect(errorOf({ ...colour, tipRedness: -0.1 }).path).toBe('colour.tipRedness');
    expect(errorOf({ ...colour, seed: 1.5 }).path).toBe('colour.seed');
    expect(errorOf({ ...colour, variation: undefined }).path).toBe('colour.variation');
    expect(errorOf({ ...colour, hue: 3 }).path).toBe('colour.hue');
    expect(errorOf({ ...colour, paint: [colour.paint![0], { ...colour.paint![0], strength: 2 }] }).path).toBe('colour.paint[1].strength');
    expect(errorOf({ ...colour, paint: [{ ...colour.paint![0], centre: [0, 'a', 0] }] }).path).toBe('colour.paint[0].centre[1]');
    expect(errorOf({ ...colour, paint: [{ ...colour.paint![0], radius: 0 }] }).path).toBe('colour.paint[0].radius');
    expect(errorOf('brown').path).toBe('colour');
  });

  it('stays with the session through regrowth, and its paint colours the strands rooted under it', () => {
    const prepared = mannequinPrepared();
    const params = resolveParams({ density: 8, wispSize: 8, length: 10, segments: 8, settleSteps: 0, collisionResolution: RESOLUTION });
    const s = StyleSession.grow(prepared, params, headReference(prepared.head));
    expect(() => s.setColour({ ...colour, redness: 2 })).toThrow(StyleError);
    // Paint round the first strand's root.
    const p = s.model.strands.positions(), o = s.model.strands.offsets();
    const dab = { centre: [p[0], p[1], p[2]] as [number, number, number], radius: 2, melanin: 0.05, redness: 1, strength: 1 };
    s.setColour({ ...colour, variation: 0, paint: [dab] });
    const pig = strandPigments(s.colour!, p, o);
    expect(pig.melanin[0]).toBeCloseTo(0.05, 5);
    const regrown = s.withParams({ ...params, density: 12 });
    expect(regrown.colour).toEqual(s.colour);
    const rp = regrown.model.strands.positions(), ro = regrown.model.strands.offsets();
    const after = strandPigments(regrown.colour!, rp, ro);
    for (let i = 0; i + 1 < ro.length; i++) {
      const r = Math.hypot(rp[ro[i] * 3] - dab.centre[0], rp[ro[i] * 3 + 1] - dab.centre[1], rp[ro[i] * 3 + 2] - dab.centre[2]);
      if (r >= 2) expect(after.melanin[i]).toBe(Math.fround(0.7));
      else expect(after.melanin[i]).toBeLessThan(0.7);
    }
    const replayed = StyleSession.replay(prepared, parseStyleDocument(writeStyleDocument(regrown.document()), 'c.coif.json'));
    expect(replayed.colour).toEqual(regrown.colour);
  });
});

describe('colour edits in the history', () => {
  it('are steps the editor undoes and redoes, between operations, labelled by what changed', async () => {
    const out: FromWorker[] = [];
    const engine = new EditorEngine((m) => out.push(m));
    const hair = () => out.filter((m): m is HairMessage => m.type === 'hair').at(-1)!;
    await engine.request({ type: 'init', params: resolveParams({ density: 8, wispSize: 8, length: 10, segments: 8, settleSteps: 0, collisionResolution: RESOLUTION }) });
    const brown = { ...colour, paint: [] };
    await engine.request({ type: 'colour', colour: brown });
    await engine.request({ type: 'apply', operation: { tool: 'lock', locked: true, symmetry: false } });
    await engine.request({ type: 'colour', colour: { ...brown, melanin: 0.2 } });
    await engine.request({ type: 'colour', colour: { ...brown, melanin: 0.2, paint: colour.paint } });
    const sent = out.length;
    // The same colour again is no step, and nothing is sent.
    await engine.request({ type: 'colour', colour: { ...brown, melanin: 0.2, paint: colour.paint } });
    expect(out.length).toBe(sent);
    expect(hair().history.done).toEqual(['Style colour', 'Lock', 'Colour', 'Paint colour']);
    expect(parseStyleDocument(hair().document!, 'autosave').colour).toEqual({ ...brown, melanin: 0.2, paint: colour.paint });
    await engine.request({ type: 'undo' });
    expect(hair().colour).toEqual({ ...brown, melanin: 0.2 });
    await engine.request({ type: 'undo' });
    expect(hair().colour).toEqual(brown);
    await engine.request({ type: 'undo' });
    await engine.request({ type: 'undo' });
    expect(hair().colour).toBeUndefined();
    expect(hair().history).toMatchObject({ done: [], undone: ['Style colour', 'Lock', 'Colour', 'Paint colour'] });
    await engine.request({ type: 'goto', done: 3 });
    expect(hair().colour).toEqual({ ...brown, melanin: 0.2 });
    // A new colour after an undo drops what could be redone.
    await engine.request({ type: 'colour', colour: null });
    expect(hair().history).toMatchObject({ done: ['Style colour', 'Lock', 'Colour', 'No style colour'], undone: [] });
    expect(hair().colour).toBeUndefined();
  });
});
