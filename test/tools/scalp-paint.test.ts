/** Editing the hair area by brush, and hair grown from the edited scalp through the style document. */
import { describe, expect, it } from 'vitest';
import { hairAreaOf, heldTriangles, paintScalp, regionPerTriangle } from '../../src/tools/scalp-paint.ts';
import { setLocked } from '../../src/tools/groom.ts';
import { selectionMask, type RegionName } from '../../src/tools/selection.ts';
import { REGION_NAMES } from '../../src/core/hair-area.ts';
import { resolveParams } from '../../src/core/params.ts';
import { defaultGrowthDirections } from '../../src/core/growth-direction.ts';
import { StyleSession } from '../../src/style/style-session.ts';
import { headReference, writeStyleDocument } from '../../src/style/style-document.ts';
import { parseStyleDocument, StyleError } from '../../src/style/read-style.ts';
import { expectSameHair, mannequinPrepared, RESOLUTION, snapshot } from './fixtures.ts';

const params = resolveParams({ density: 25, wispSize: 16, length: 20, segments: 16, collisionResolution: RESOLUTION });

/** Strand roots within `r` of `c`. */
function rootsNear(s: StyleSession, c: [number, number, number], r: number): number {
  const p = s.model.strands.positions(), o = s.model.strands.offsets();
  let n = 0;
  for (let i = 0; i + 1 < o.length; i++) if (Math.hypot(p[o[i] * 3] - c[0], p[o[i] * 3 + 1] - c[1], p[o[i] * 3 + 2] - c[2]) < r) n++;
  return n;
}

describe('scalp painting', () => {
  const prepared = mannequinPrepared();
  const head = prepared.head;
  const top: [number, number, number] = [0, 11.5, 0];

  it('paints triangles out of and into the hair area, in the given region, and only within the brush', () => {
    const per = regionPerTriangle(head, prepared.hairArea);
    const before = per.slice();
    expect(paintScalp(head, per, 'remove', top, 2)).toBeGreaterThan(5);
    const p = head.positions, idx = head.indices;
    per.forEach((r, t) => {
      const c = [0, 1, 2].map((k) => (p[idx[t * 3] * 3 + k] + p[idx[t * 3 + 1] * 3 + k] + p[idx[t * 3 + 2] * 3 + k]) / 3);
      const inside = Math.hypot(c[0] - top[0], c[1] - top[1], c[2] - top[2]) <= 2;
      expect(r).toBe(inside ? -1 : before[t]);
    });
    // Painted back in as the crown; then the region brush moves them to the nape.
    expect(paintScalp(head, per, 'add', top, 2, 4)).toBeGreaterThan(5);
    expect(paintScalp(head, per, 'region', top, 2, 9)).toBeGreaterThan(5);
    expect(paintScalp(head, per, 'region', top, 2, 9)).toBe(0);
    // Without a region, each triangle goes back to the region its place on the head gives it.
    expect(paintScalp(head, per, 'region', top, 2)).toBeGreaterThan(5);
    expect(paintScalp(head, per, 'region', top, 2, 9)).toBeGreaterThan(5);
    const area = hairAreaOf(per);
    expect(Array.from(area.triangles)).toEqual([...area.triangles].sort((a, b) => a - b));
    expect(area.regions.filter((r) => r === REGION_NAMES.indexOf('nape')).length).toBeGreaterThan(5);
  });

  it('grows no hair where the scalp was painted out, keeps the groom, and replays the edit from its document bit for bit', () => {
    const s = StyleSession.grow(prepared, params, headReference(head));
    s.apply({ tool: 'comb', params: { radius: 3, strength: 0.8, falloff: 'smooth' }, path: [{ position: [6, 8, 8], direction: [0, 0, 1] }, { position: [8, 2, 4], direction: [0, 0, 1] }], symmetry: false });
    expect(rootsNear(s, top, 2)).toBeGreaterThan(0);
    const per = regionPerTriangle(head, prepared.hairArea);
    paintScalp(head, per, 'remove', top, 2.5);
    const area = hairAreaOf(per);
    const growth = defaultGrowthDirections();
    growth.regions[REGION_NAMES.indexOf('fringe left')] = { dir: [1, 0, 0.3], weight: 0.9 };
    const edited = s.withScalp({ area: { triangles: Array.from(area.triangles), regions: Array.from(area.regions) }, growth });
    expect(rootsNear(edited, top, 2)).toBe(0);
    expect(edited.model.strands.strandCount).toBeLessThan(s.model.strands.strandCount);
    expect(edited.operations).toHaveLength(1);
    const text = writeStyleDocument(edited.document());
    expect(JSON.parse(text).scalp.area.triangles).toHaveLength(area.triangles.length);
    const replayed = StyleSession.replay(prepared, parseStyleDocument(text, 'scalp.coif.json'));
    expectSameHair(snapshot(replayed.groom), snapshot(edited.groom));
    expect(writeStyleDocument(replayed.document())).toBe(text);
  });

  it('leaves the scalp under locked hair, and under unselected hair, when a delete dab takes hair away', () => {
    const s = StyleSession.grow(prepared, params, headReference(head));
    const g = s.groom, m = g.model, wisps = m.wispOffsets.length - 1;
    // Lock every wisp rooted right of the mid plane near the top.
    const rootOf = (w: number) => m.growth.positions.subarray(m.pore[m.wispOffsets[w]] * 3, m.pore[m.wispOffsets[w]] * 3 + 3);
    for (let w = 0; w < wisps; w++) if (rootOf(w)[0] > 0) setLocked(g, w, true);
    const triangles = head.indices.length / 3;
    const held = heldTriangles(g, triangles);
    const per = regionPerTriangle(head, prepared.hairArea);
    expect(paintScalp(head, per, 'remove', top, 4, undefined, held)).toBeGreaterThan(5);
    let kept = 0, gone = 0;
    for (let i = 0; i < m.strands.strandCount; i++) {
      const t = m.growth.triangle[m.pore[i]];
      if (Math.hypot(...[0, 1, 2].map((k) => m.growth.positions[m.pore[i] * 3 + k] - top[k])) > 3) continue;
      if (g.locked[m.wisp[i]]) { expect(per[t]).toBeGreaterThanOrEqual(0); kept++; } else if (per[t] < 0) gone++;
    }
    expect(kept).toBeGreaterThan(10);
    expect(gone).toBeGreaterThan(10);
    // With a selection, the hair outside it is held too: every triangle rooting an unselected or locked wisp.
    const spec = { regions: ['fringe right', 'top right', 'side right', 'back right'] as RegionName[] };
    const right = heldTriangles(g, triangles, spec), selected = selectionMask(g, spec);
    let outside = 0, free = 0;
    for (let i = 0; i < m.strands.strandCount; i++) {
      const w = m.wisp[i], t = m.growth.triangle[m.pore[i]];
      if ((!selected[w] || g.locked[w]) && !right[t]) outside++;
      if (selected[w] && !g.locked[w] && !right[t]) free++;
    }
    expect(outside).toBe(0);
    expect(free).toBeGreaterThan(10);
  });

  it('refuses a scalp edit naming triangles the head lacks, out of order, or an empty area', () => {
    const doc = JSON.parse(writeStyleDocument(StyleSession.grow(prepared, params, headReference(head)).document()));
    const bad = (scalp: unknown) => {
      try {
        StyleSession.replay(prepared, parseStyleDocument(JSON.stringify({ ...doc, scalp }), 'bad.coif.json'));
      } catch (e) {
        expect(e).toBeInstanceOf(StyleError);
        return (e as StyleError).message;
      }
      throw new Error('expected a refusal');
    };
    expect(bad({ area: { triangles: [5, 3], regions: [0, 0] } })).toMatch(/^scalp\.area\.triangles\[1\]: .*ascending/);
    expect(bad({ area: { triangles: [head.indices.length], regions: [0] } })).toMatch(/^scalp\.area\.triangles\[0\]: must be between 0 and/);
    expect(bad({ area: { triangles: [1, 2], regions: [0, 12] } })).toMatch(/^scalp\.area\.regions\[1\]: must be between 0 and 9/);
    expect(bad({ area: { triangles: [], regions: [] } })).toMatch(/^scalp\.area\.triangles: must hold 1 to/);
    expect(bad({ growth: { whorl: [0, 1, 0], twist: 0, parting: { enabled: false, x: 0 }, regions: [] } })).toMatch(/^scalp\.growth\.regions: must hold 10 entries/);
  });
});
