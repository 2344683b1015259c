import { describe, expect, it } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { findChromium, missingChromium, requireChromium } from '../../src/cli/find-chromium.ts';

describe('finding the Chromium to drive', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-chromium-'));
  const a = join(dir, 'chromium'), b = join(dir, 'chrome');
  writeFileSync(a, '');
  writeFileSync(b, '');

  it('takes CHROMIUM_PATH as given, and names it when it is not there', () => {
    expect(findChromium({ CHROMIUM_PATH: '/no/such/chromium' }, [a])).toBe('/no/such/chromium');
    expect(() => requireChromium({ CHROMIUM_PATH: '/no/such/chromium' }, [a])).toThrow('no Chromium at /no/such/chromium: install the Debian package "chromium" or set CHROMIUM_PATH');
  });

  it('else takes the first of the usual places that exists', () => {
    expect(findChromium({}, [join(dir, 'none'), b, a])).toBe(b);
    expect(findChromium({ CHROMIUM_PATH: '' }, [join(dir, 'none'), a])).toBe(a);
    expect(requireChromium({}, [a])).toBe(a);
  });

  it('else says what to install, in one line', () => {
    expect(findChromium({}, [join(dir, 'none')])).toBeUndefined();
    expect(() => requireChromium({}, [join(dir, 'none')])).toThrow(missingChromium({}));
    expect(missingChromium({})).toMatch(/^no Chromium found \(CHROMIUM_PATH, \/usr\/bin\/chromium or the usual places\): install the Debian package "chromium" \(apt-get install chromium\) or set CHROMIUM_PATH$/);
  });
});
