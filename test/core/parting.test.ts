import { describe, expect, it } from 'vitest';
import { Ray, Vector3 } from 'three';
import { createMannequin } from '../../src/core/mannequin.ts';
import { headBvh } from '../../src/core/head-bvh.ts';
import { defaultGrowthDirections } from '../../src/core/growth-direction.ts';
import { prepareHead } from '../../src/core/hair-model.ts';
import { growDrapedHair } from '../../src/physics/grown-hair.ts';
import { readStyleDocument } from '../../src/style/read-style.ts';
import { headReference, writeStyleDocument } from '../../src/style/style-document.ts';
import { resolveParams } from '../../src/core/params.ts';
import { nearestOnParting, partingSide, type Parting } from '../../src/core/parting.ts';
import type { Vec3 } from '../../src/core/vec3.ts';
import { mannequinPrepared, RESOLUTION } from '../tools/fixtures.ts';

/** A part line straight back over the top at x = X, from the hairline to the crown, on the mannequin's scalp. */
const X = 2;
function scalpLine(): Vec3[] {
  const bvh = headBvh(createMannequin()), points: Vec3[] = [];
  for (let z = 9; z >= -3; z -= 0.5) {
    const hit = bvh.raycastFirst(new Ray(new Vector3(X, 40, z), new Vector3(0, -1, 0)), 2);
    if (hit) points.push([hit.point.x, hit.point.y, hit.point.z]);
  }
  return points;
}

describe('parting', () => {
  it('finds the nearest point, the tangent and whether it lies beside the line', () => {
    const part: Parting = { points: [[0, 0, 0], [0, 0, 10]], reach: 3 };
    const out = nearestOnParting(part, 1, 0, 4, new Float64Array(8));
    expect([...out.subarray(0, 8)]).toEqual([0, 0, 4, 0, 0, 1, 1, 1]);
    expect(nearestOnParting(part, 1, 0, 12, out)[7]).toBe(0);
    // Up is the scalp normal: +x and -x are the two sides; beyond the reach, neither.
    expect(partingSide(part, 1, 0, 4, 0, 1, 0)).not.toBe(partingSide(part, -1, 0, 4, 0, 1, 0));
    expect(partingSide(part, 5, 0, 4, 0, 1, 0)).toBe(0);
    const away = new Float64Array(7);
    partingSide(part, -1, 0, 4, 0, 1, 0, away);
    expect([...away]).toEqual([-1, 0, 0, 1, 0, 0, 1]);
  });

  it('is saved with the scalp and checked by JSON path when read', () => {
    const growth = { ...defaultGrowthDirections(), parts: [{ points: [[1, 10, 5], [1, 11, 0]] as Vec3[], reach: 3 }] };
    const doc = { head: headReference(createMannequin()), params: resolveParams({}), scalp: { growth }, operations: [] };
    const back = readStyleDocument(JSON.parse(writeStyleDocument(doc)));
    expect(back.scalp?.growth?.parts).toEqual(growth.parts);
    const bad = (f: (g: Record<string, unknown>) => void) => {
      const json = JSON.parse(writeStyleDocument(doc));
      f(json.scalp.growth.parts[0]);
      return () => readStyleDocument(json);
    };
    expect(bad((p) => { p.reach = 0; })).toThrow(/^scalp\.growth\.parts\[0\]\.reach: /);
    expect(bad((p) => { p.points = [[1, 2, 3]]; })).toThrow(/^scalp\.growth\.parts\[0\]\.points: /);
    expect(bad((p) => { (p.points as unknown[])[1] = [1, 'x', 3]; })).toThrow(/^scalp\.growth\.parts\[0\]\.points\[1\]/);
  });

  it('hair on each side flows away from the line and never crosses it', () => {
    const line = scalpLine();
    expect(line.length).toBeGreaterThan(15);
    const reach = 4;
    const base = mannequinPrepared();
    const prepared = prepareHead(base.head, RESOLUTION, base.hairArea, { ...defaultGrowthDirections(), parts: [{ points: line, reach }] });
    const params = resolveParams({ density: 40, wispSize: 12, length: 25, segments: 25, collisionResolution: RESOLUTION });
    // Grown as the app grows hair: draped under its weight.
    const { model } = growDrapedHair(prepared, params);
    const gp = model.growth.positions, gd = model.growth.directions;
    const so = model.strands.offsets(), sp = model.strands.positions();
    let beside = 0, crossed = 0, away = 0;
    for (let i = 0; i < model.strands.strandCount; i++) {
      const p = model.pore[i] * 3, rx = gp[p], rz = gp[p + 2];
      // Strands rooted beside the line, clear of its ends.
      if (Math.abs(rx - X) < 0.3 || Math.abs(rx - X) > reach / 2 || rz > 8 || rz < -2) continue;
      beside++;
      const side = Math.sign(rx - X);
      if (Math.sign(gd[p]) === side) away++;
      for (let k = so[i]; k < so[i + 1]; k++) if (Math.sign(sp[k * 3] - X) !== side) { crossed++; break; }
    }
    expect(beside).toBeGreaterThan(200);
    expect(away / beside).toBeGreaterThan(0.99);
    expect(crossed).toBe(0);
  });
});
