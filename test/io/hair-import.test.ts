import { describe, expect, it } from 'vitest';
import { strandsInHeadFrame } from '../../src/io/hair-import.ts';
import { StrandFileError } from '../../src/io/strand-data.ts';
import { COIF_AXES } from '../../src/core/axes.ts';

describe('strands into the head frame', () => {
  const data = { points: new Float32Array([0, 0, 0, 0, 1, 0, 0, 0, 0, 1e37, 0, 0]), offsets: new Uint32Array([0, 2, 4]) };

  it('refuses a point that metres turn into more than a float32 holds, naming the file and the point', () => {
    const e = (() => { try { strandsInHeadFrame(data, { units: 'm', axes: COIF_AXES, file: 'far.hair' }); } catch (err) { return err; } })();
    expect(e).toBeInstanceOf(StrandFileError);
    expect((e as Error).message).toBe('far.hair: point 3: in m, it lies beyond what a float32 holds in cm');
  });

  it('refuses the same through the fit of the head the strands were made on', () => {
    expect(() => strandsInHeadFrame(data, { units: 'cm', axes: COIF_AXES, madeOn: (p) => { for (let i = 0; i < p.length; i++) p[i] *= 1e3; }, file: 'far.hair' }))
      .toThrow('far.hair: point 3: fitted with the head it was made on, it lies beyond what a float32 holds in cm');
  });

  it('keeps the points that fit, scaled', () => {
    expect(Array.from(strandsInHeadFrame({ ...data, points: data.points.map((v) => Math.min(v, 2)) }, { units: 'm', axes: COIF_AXES }).points.subarray(9))).toEqual([200, 0, 0]);
  });
});
