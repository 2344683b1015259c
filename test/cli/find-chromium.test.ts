import { describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { CHROMIUM_PLACES, findChromium, missingChromium, requireChromium } from '../../src/cli/find-chromium.ts';

describe('finding the Chromium to drive', () => {
  it('takes CHROMIUM_PATH as given, and names it when it is not there', () => {
    expect(findChromium({ CHROMIUM_PATH: '/no/such/chromium' })).toBe('/no/such/chromium');
    expect(() => requireChromium({ CHROMIUM_PATH: '/no/such/chromium' })).toThrow('no Chromium at /no/such/chromium: install the Debian package "chromium" or set CHROMIUM_PATH');
  });

  it('else finds the first of the usual places that exists, or says what to install', () => {
    const first = CHROMIUM_PLACES.find((p) => existsSync(p));
    expect(findChromium({})).toBe(first);
    if (first) expect(requireChromium({})).toBe(first);
    else expect(() => requireChromium({})).toThrow(missingChromium({}));
    expect(missingChromium({})).toMatch(/^no Chromium found .*install the Debian package "chromium"/);
  });
});
