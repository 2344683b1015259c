import { describe, expect, it } from 'vitest';
import { paramsFromAddress } from '../../src/app/address-params.ts';
import { DEFAULT_PARAMS } from '../../src/core/params.ts';

describe('parameters from the address', () => {
  it('takes the parameters it names, checked, and leaves other keys alone', () => {
    expect(paramsFromAddress('?density=34&xr=emulate', DEFAULT_PARAMS)).toEqual({ params: { ...DEFAULT_PARAMS, density: 34 } });
    expect(paramsFromAddress('', DEFAULT_PARAMS).params).toBe(DEFAULT_PARAMS);
    expect(paramsFromAddress('?constructor=1', DEFAULT_PARAMS).params).toBe(DEFAULT_PARAMS);
  });

  it('keeps the defaults, saying why, for a value out of range or not a number', () => {
    for (const q of ['?density=-3', '?density=lots']) {
      const r = paramsFromAddress(q, DEFAULT_PARAMS);
      expect(r.params).toBe(DEFAULT_PARAMS);
      expect(r.error).toMatch(/^in the address, density must be/);
    }
  });
});
