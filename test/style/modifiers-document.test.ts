import { describe, expect, it } from 'vitest';
import { StyleSession } from '../../src/style/style-session.ts';
import { headReference, writeStyleDocument, type StyleDocument } from '../../src/style/style-document.ts';
import { parseStyleDocument, readStyleDocument, StyleError } from '../../src/style/read-style.ts';
import type { Operation } from '../../src/style/operation.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { resolveParams } from '../../src/core/params.ts';
import { newModifier, type Modifier } from '../../src/tools/modifiers/modifier-params.ts';
import { firstDifference, mannequinPrepared, RESOLUTION } from '../tools/fixtures.ts';
import { EditorEngine } from '../../src/editor/editor-engine.ts';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { exportGroom } from '../../src/io/groom-export.ts';
import { coif } from '../cli/run-coif.ts';
import type { FromWorker, HairMessage, HairPatchMessage } from '../../src/editor/editor-protocol.ts';

const params = resolveParams({ density: 12, wispSize: 12, length: 24, segments: 24, settleSteps: 0, collisionResolution: RESOLUTION });
const head = () => headReference(mannequinPrepared().head);
const OPS: Operation[] = [
  { tool: 'set', name: 'fringe', selection: { regions: ['fringe left', 'fringe right'] } },
  { tool: 'comb', params: defaultToolParams('comb'), path: [{ position: [5, 12, 4], direction: [0, 0, 1] }, { position: [8, -2, -4], direction: [0, 0, 1] }], symmetry: true },
  { tool: 'curler', params: defaultToolParams('curler'), path: [{ position: [10, -6, -2], direction: [1, 0, 0] }], symmetry: false },
];
const MODS: Modifier[] = [
  { ...newModifier('frizz', 3), scope: { set: 'fringe', invert: true } },
  newModifier('noise', 5),
  { ...newModifier('flyaways', 9), params: { fraction: 0.1, length: 0.4, lift: 2 } } as Modifier,
];
const doc = (modifiers: Modifier[]): StyleDocument => ({ head: head(), params, operations: OPS, modifiers });
const sameArrays = (a: Float32Array, b: Float32Array) => expect(firstDifference(a, b)).toBe(-1);
const pathOf = (f: () => unknown) => { try { f(); } catch (e) { if (e instanceof StyleError) return e.path; throw e; } return 'no error'; };

describe('modifiers in the style document', () => {
  const styled = StyleSession.replay(mannequinPrepared(), doc(MODS));

  it('re-evaluate bit for bit like a replay: editing a parameter gives the strands replaying the whole document gives', () => {
    const s = StyleSession.replay(mannequinPrepared(), doc(MODS));
    const base = s.model.strands.positions().slice(), steps = s.done.length;
    const edited = structuredClone(MODS);
    (edited[1].params as { amount: number }).amount = 2.5;
    edited[0].seed = 11;
    expect(s.setModifiers(edited)).toBe(true);
    // The tools' result stays as it was; no operation ran again.
    sameArrays(s.model.strands.positions(), base);
    expect(s.operations).toHaveLength(OPS.length);
    expect(s.done).toHaveLength(steps + 1);
    const replayed = StyleSession.replay(mannequinPrepared(), doc(edited));
    sameArrays(s.shownModel().strands.positions(), replayed.shownModel().strands.positions());
    sameArrays(s.shownPoints(), replayed.shownModel().strands.positions());
    // And the edit showed: the strands differ from before it.
    expect(firstDifference(s.shownPoints(), styled.shownPoints())).toBeGreaterThanOrEqual(0);
  });

  it('continues the stack from the modifiers before an edit, bit for bit, and not once the tools\' result changed', () => {
    const s = StyleSession.replay(mannequinPrepared(), doc(MODS));
    s.shownPoints();
    const lift = (lift: number) => { const m = structuredClone(s.modifiers) as Modifier[]; (m[2].params as { lift: number }).lift = lift; return m; };
    for (const l of [4, 6]) {
      s.setModifiers(lift(l), true);
      // Only the last modifier ran again, from the first two's result; a replay runs them all.
      sameArrays(s.shownPoints(), StyleSession.replay(mannequinPrepared(), doc(lift(l))).shownPoints());
    }
    // After a tool's step only the wisps it changed are evaluated again, the same as all of them.
    s.apply(OPS[1]);
    sameArrays(s.shownPoints(), s.shownModel().strands.positions());
    const stroke = s.beginStroke({ tool: 'comb', params: defaultToolParams('comb'), symmetry: false });
    for (let k = 0; k < 4; k++) stroke.add({ position: [-5, 12 - 3 * k, 4 - 2 * k], direction: [0, 0, 1] });
    stroke.end();
    sameArrays(s.shownPoints(), s.shownModel().strands.positions());
    s.apply({ tool: 'scissors', params: { radius: 16, blade: 'sweep' }, path: [{ position: [0, -4, -16], direction: [1, 0, 0] }, { position: [0, -4, 16], direction: [1, 0, 0] }], symmetry: false });
    sameArrays(s.shownPoints(), s.shownModel().strands.positions());
    for (let k = 0; k < 3; k++) { expect(s.undo()).toBe(true); sameArrays(s.shownPoints(), s.shownModel().strands.positions()); }
    // And the lifts' step: the list as the document has it.
    expect(s.undo()).toBe(true);
    sameArrays(s.shownPoints(), StyleSession.replay(mannequinPrepared(), doc(MODS)).shownPoints());
  });

  it('writes the list and reads it back the same', () => {
    const text = writeStyleDocument(styled.document());
    const read = parseStyleDocument(text, 'style.coif.json');
    expect(read.modifiers).toEqual(MODS);
    sameArrays(StyleSession.replay(mannequinPrepared(), read).shownPoints(), styled.shownPoints());
    // No list, no field.
    expect(JSON.parse(writeStyleDocument(doc([])))).not.toHaveProperty('modifiers');
  });

  it('refuses a bad modifier by its JSON path', () => {
    const json = JSON.parse(writeStyleDocument(styled.document()));
    const bad = (change: (m: Record<string, unknown>[]) => void) => { const j = structuredClone(json); change(j.modifiers); return pathOf(() => readStyleDocument(j)); };
    expect(bad((m) => { m[1].kind = 'perm'; })).toBe('modifiers[1].kind');
    expect(bad((m) => { (m[2].params as Record<string, unknown>).fraction = 2; })).toBe('modifiers[2].params.fraction');
    expect(bad((m) => { (m[1].params as Record<string, unknown>).twirl = 1; })).toBe('modifiers[1].params.twirl');
    expect(bad((m) => { m[0].scope = { regions: ['chin'] }; })).toBe('modifiers[0].scope.regions[0]');
    expect(bad((m) => { m[0].seed = 1.5; })).toBe('modifiers[0].seed');
    expect(bad((m) => { m[0].enabled = 'yes'; })).toBe('modifiers[0].enabled');
    expect(bad((m) => { m[2].colour = 'red'; })).toBe('modifiers[2].colour');
    expect(pathOf(() => readStyleDocument({ ...json, modifiers: {} }))).toBe('modifiers');
    // The session checks a list from code as it checks a document's.
    expect(pathOf(() => styled.setModifiers([{ ...MODS[0], params: { amount: -1, start: 0 } } as Modifier]))).toBe('modifiers[0].params.amount');
  });

  it('undoes and redoes a modifier edit as a change of the list, between operations', () => {
    const s = StyleSession.grow(mannequinPrepared(), params, head());
    s.apply(OPS[0]);
    const plain = s.shownPoints().slice();
    expect(s.setModifiers([MODS[1]])).toBe(true);
    const noised = s.shownPoints().slice();
    // A dragged slider: one step for all its changes.
    const drag = (amount: number) => s.setModifiers([{ ...MODS[1], params: { ...MODS[1].params, amount } } as Modifier], true);
    drag(1); drag(1.5); drag(2);
    expect(s.done.map((d) => (d.tool === 'modifiers' ? d.label : d.tool))).toEqual(['set', 'Add noise', 'Noise · amount']);
    const dragged = s.shownPoints().slice();
    s.apply(OPS[1]);
    expect(s.undo()).toBe(true);
    sameArrays(s.shownPoints(), dragged);
    expect(s.undo()).toBe(true);
    expect(s.modifiers).toEqual([MODS[1]]);
    sameArrays(s.shownPoints(), noised);
    expect(s.undo()).toBe(true);
    expect(s.modifiers).toEqual([]);
    sameArrays(s.shownPoints(), plain);
    expect(s.operations).toHaveLength(1);
    expect(s.redo() && s.redo()).toBe(true);
    sameArrays(s.shownPoints(), dragged);
    expect(s.history.redoCount).toBe(1);
    // No change, no step.
    expect(s.setModifiers(s.modifiers)).toBe(false);
  });
});

describe('modifiers in the editor', () => {
  it('shows, patches and documents the strands with the modifiers applied; goto crosses modifier steps', async () => {
    const out: FromWorker[] = [];
    const engine = new EditorEngine((m) => out.push(m));
    const hair = () => out.filter((m): m is HairMessage => m.type === 'hair').at(-1)!;
    await engine.request({ type: 'init', params });
    const plain = hair();
    expect(plain.modifiers).toEqual([]);
    await engine.request({ type: 'modifiers', modifiers: [MODS[1]] });
    const noised = hair();
    expect(noised).toMatchObject({ cause: 'modifiers', modifiers: [MODS[1]], history: { done: ['Add noise'], undone: [], fixed: 0 } });
    expect(firstDifference(noised.points, plain.points)).toBeGreaterThanOrEqual(0);
    sameArrays(noised.points, engine.session!.shownModel().strands.positions());
    expect(parseStyleDocument(noised.document!, 'autosave').modifiers).toEqual([MODS[1]]);
    // A stroke's patches carry its strands with the modifiers applied.
    await engine.request({ type: 'strokeBegin', settings: { tool: 'comb', params: defaultToolParams('comb'), symmetry: false } });
    await Promise.all([0, 1, 2, 3].map((k) => engine.request({ type: 'strokeSample', sample: { position: [5, 12 - 3 * k, 4 - 2 * k], direction: [0, 0, 1] } })));
    const patch = out.filter((m): m is HairPatchMessage => m.type === 'hairPatch').at(-1)!;
    const shown = engine.session!.shownModel().strands, so = shown.offsets();
    let at = 0;
    for (let r = 0; r < patch.strands.length; r += 2) {
      const a = so[patch.strands[r]] * 3, b = so[patch.strands[r] + patch.strands[r + 1]] * 3;
      sameArrays(patch.points.subarray(at, at + b - a), shown.positions().subarray(a, b));
      at += b - a;
    }
    expect(at).toBe(patch.points.length);
    expect(at).toBeGreaterThan(0);
    await engine.request({ type: 'strokeEnd', commit: true });
    expect(hair().history.done).toEqual(['Add noise', 'Comb']);
    await engine.request({ type: 'goto', done: 0 });
    expect(hair()).toMatchObject({ modifiers: [], history: { done: [], undone: ['Add noise', 'Comb'] } });
    sameArrays(hair().points, plain.points);
  });
});

describe('modifiers in coif export', () => {
  it('exports the strands with the modifiers applied', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'coif-modifiers-')), style = join(dir, 'frizzed.coif.json'), out = join(dir, 'frizzed.ply');
    writeFileSync(style, writeStyleDocument(doc(MODS)));
    await coif('export', style, '-o', out, '--head-out', 'none');
    const s = StyleSession.replay(mannequinPrepared(), doc(MODS));
    const options = { format: 'ply', units: 'cm', up: 'y', curves: 'strands', head: 'none' } as const;
    const file = readFileSync(out);
    expect(file.equals(Buffer.from(exportGroom(s.shownModel(), mannequinPrepared().head, 'frizzed', options)[0].bytes))).toBe(true);
    expect(file.equals(Buffer.from(exportGroom(s.model, mannequinPrepared().head, 'frizzed', options)[0].bytes))).toBe(false);
  });
});
