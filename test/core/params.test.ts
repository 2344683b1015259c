import { describe, expect, it } from 'vitest';
import { DEFAULT_PARAMS, ParamError, PARAM_RANGES, resolveParams } from '../../src/core/params.ts';

describe('parameters', () => {
  it('defaults are within their own ranges', () => {
    expect(resolveParams({ ...DEFAULT_PARAMS })).toEqual(DEFAULT_PARAMS);
  });

  it('refuses values out of range, naming the parameter and its range', () => {
    expect(() => resolveParams({ clumpDegree: 1.5 })).toThrow('clumpDegree must be between -1 and 1 (got 1.5)');
    expect(() => resolveParams({ density: 0 })).toThrow(/density must be between 1 and 1000 pores\/cm²/);
    expect(() => resolveParams({ segments: 2.5 })).toThrow(/segments must be an integer between 1 and 256/);
    expect(() => resolveParams({ length: 'long' })).toThrow(/length must be/);
    expect(() => resolveParams({ gravity: Number.NaN })).toThrow(/gravity must be/);
    expect(() => resolveParams({ colour: 1 })).toThrow(ParamError);
  });

  it('accepts numeric strings from the command line and keeps the rest', () => {
    const p = resolveParams({ seed: '42' });
    expect(p.seed).toBe(42);
    expect(p.length).toBe(DEFAULT_PARAMS.length);
  });

  it('takes the ends of each range and refuses just past them', () => {
    for (const [name, r] of Object.entries(PARAM_RANGES)) {
      const step = r.integer ? 1 : 1e-6 * Math.max(1, Math.abs(r.max - r.min));
      expect(resolveParams({ [name]: r.min })[name as keyof typeof DEFAULT_PARAMS]).toBe(r.min);
      expect(resolveParams({ [name]: r.max })[name as keyof typeof DEFAULT_PARAMS]).toBe(r.max);
      expect(() => resolveParams({ [name]: r.min - step }), name).toThrow(ParamError);
      expect(() => resolveParams({ [name]: r.max + step }), name).toThrow(ParamError);
    }
  });
});
