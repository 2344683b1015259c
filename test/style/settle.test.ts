/**
 * The settle operation and draped grown hair in style documents: a settle
 * replays bit for bit, acts on the selection only and never on locked hair,
 * undoes exactly; documents from before the drape replay as they did.
 */
import { describe, expect, it } from 'vitest';
import { StyleSession } from '../../src/style/style-session.ts';
import { headReference, STYLE_VERSION, writeStyleDocument } from '../../src/style/style-document.ts';
import { parseStyleDocument, StyleError } from '../../src/style/read-style.ts';
import { growHair } from '../../src/core/hair-model.ts';
import { DEFAULT_PARAMS, resolveParams } from '../../src/core/params.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';
import { selectionMask } from '../../src/tools/selection.ts';
import type { SettleOperation } from '../../src/style/operation.ts';
import { expectSameHair, mannequinPrepared, RESOLUTION, snapshot } from '../tools/fixtures.ts';

const params = resolveParams({ density: 20, wispSize: 8, segments: 16, collisionResolution: RESOLUTION });
const grow = (p = params) => StyleSession.grow(mannequinPrepared(), p, headReference(mannequinPrepared().head));
const settle: SettleOperation = { tool: 'settle', params: { ...defaultToolParams('settle'), steps: 30, bend: 0.05 }, selection: { regions: ['side left'] }, symmetry: false };

describe('settle', () => {
  it('drapes the selection only, leaves locked hair, replays through JSON bit for bit, and undoes exactly', () => {
    const s = grow();
    s.apply({ tool: 'lock', selection: { regions: ['back left'] }, locked: true, symmetry: false });
    const before = snapshot(s.groom);
    s.apply({ ...settle, selection: { regions: ['side left', 'back left'] } });
    const side = selectionMask(s.groom, { regions: ['side left'] }), kp = s.model.keys.positions(), ko = s.model.keys.offsets();
    let movedInside = 0, movedOutside = 0;
    for (let w = 0; w < side.length; w++) {
      let most = 0;
      for (let i = ko[w] * 3; i < ko[w + 1] * 3; i++) most = Math.max(most, Math.abs(kp[i] - before.keys[i]));
      if (side[w]) movedInside = Math.max(movedInside, most); else movedOutside = Math.max(movedOutside, most);
    }
    expect(movedInside).toBeGreaterThan(0.5);
    // Locked back hair and everything unselected hold still.
    expect(movedOutside).toBe(0);

    const text = writeStyleDocument(s.document());
    expect(JSON.parse(text).version).toBe(STYLE_VERSION);
    expectSameHair(snapshot(StyleSession.replay(mannequinPrepared(), parseStyleDocument(text, 'settled.coif.json')).groom), snapshot(s.groom));
    s.undo();
    expectSameHair(snapshot(s.groom), before);
  });

  it('refuses bad settle parameters, naming them', () => {
    const doc = JSON.parse(writeStyleDocument({ ...grow().document(), operations: [settle] }));
    doc.operations[0].params.steps = 0;
    expect(() => parseStyleDocument(JSON.stringify(doc), 'bad.coif.json')).toThrow(StyleError);
    expect(() => parseStyleDocument(JSON.stringify(doc), 'bad.coif.json')).toThrow(/operations\[0\]\.params\.steps/);
  });

  it('grows new hair draped and parted from the face, recorded in the parameters; a document from before (version 3) grows as it did', () => {
    expect(DEFAULT_PARAMS.settleSteps).toBeGreaterThan(0);
    expect(DEFAULT_PARAMS.faceClear).toBeGreaterThan(0);
    const fresh = grow();
    const old = JSON.parse(writeStyleDocument(fresh.document()));
    old.version = 3;
    delete old.params.settleSteps;
    delete old.params.faceClear;
    const doc = parseStyleDocument(JSON.stringify(old), 'old.coif.json');
    expect(doc.params.settleSteps).toBe(0);
    expect(doc.params.faceClear).toBe(0);
    const replayed = StyleSession.replay(mannequinPrepared(), doc);
    // The paper's hair, bit for bit, as it was grown before the drape existed.
    const paper = growHair(mannequinPrepared(), { ...params, settleSteps: 0, faceClear: 0 }).model;
    expect(Buffer.from(replayed.model.keys.positions().buffer).equals(Buffer.from(paper.keys.positions().buffer))).toBe(true);
    expect(Buffer.from(replayed.model.strands.positions().buffer).equals(Buffer.from(paper.strands.positions().buffer))).toBe(true);
    // And new hair is not that hair.
    expect(Buffer.from(fresh.model.keys.positions().buffer).equals(Buffer.from(paper.keys.positions().buffer))).toBe(false);
  });
});
