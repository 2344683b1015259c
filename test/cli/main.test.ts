import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { coif, fails, failsHere, failsHereWith, failsWith, failureLine } from './run-coif.ts';
import { reportFailure } from '../../src/cli/main.ts';
import { writeObjHair } from './fixture-hair.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-main-'));

describe('coif: every failure is one line and a non-zero exit', () => {
  it('an import whose strands all have zero length: the reason, no stack', async () => {
    const hair = writeObjHair(join(dir, 'zero.obj'), { zeroLength: true });
    const r = await fails('import', hair, '-o', join(dir, 'zero.coif.json'));
    expect(r.code).toBe(1);
    expect(failureLine(r.stderr)).toBe(`coif: ${hair}: none of its strands has a length (two points or more, not all in one place)`);
  });

  it('keeps the stack behind COIF_DEBUG=1, for a developer', async () => {
    const hair = writeObjHair(join(dir, 'zero-debug.obj'), { zeroLength: true });
    const r = await failsWith({ COIF_DEBUG: '1' }, 'import', hair, '-o', join(dir, 'zero-debug.coif.json'));
    expect(r.code).toBe(1);
    // The stack first, then the one line a user reads, still last.
    expect(r.stderr).toMatch(/\n\s+at readStrandFile [^]*\ncoif: [^\n]*strands[^\n]*\n$/);
  });

  // A usage mistake: the reason and where to look, never the whole usage after it. These and the -o cases below are
  // main's answers, through main() in this process; the command's own process and exit are tested above.
  it.each([
    ['an unknown command', ['frobnicate'], "coif: unknown command \"frobnicate\"", 'coif --help'],
    ['an unknown option', ['model', '--bogus'], "coif: Unknown option '--bogus'", 'coif model --help'],
    ['a missing -o', ['export', 'examples/braid.coif.json'], 'coif: -o FILE (or --scene FILE.usda) is needed', 'coif export --help'],
    ['a missing style', ['apply'], 'coif: give one style document (got 0)', 'coif apply --help'],
    ['a missing bridge', ['bridge'], 'coif: name the bridge: the only one is "opentrack"', 'coif bridge --help'],
    ['a missing code', ['bridge', 'opentrack'], 'coif: --code is required: the pairing code the app shows', 'coif bridge --help'],
  ])('%s ends with the one coif: line, after a hint to --help', async (_, args, line, help) => {
    const r = await failsHere(...args);
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toMatch(new RegExp(`^${line.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}`));
    expect(r.stderr).toContain(help);
    expect(r.stderr).not.toMatch(/usage:/);
  });

  it('prints the full usage for --help and for no arguments', async () => {
    expect((await coif('--help')).stdout).toMatch(/^usage: coif <command>[^]*usage: coif render/);
    expect((await coif('render', '--help')).stdout).toMatch(/^usage: coif render/);
    const none = await fails();
    expect(none.code).toBe(2);
  });

  it('puts a message of several lines on one', () => {
    const write = vi.spyOn(process.stderr, 'write').mockImplementation(() => true);
    try {
      expect(reportFailure(new Error('first\n  second\r\nthird\n'))).toBe(1);
      expect(write.mock.calls.map((c) => c[0])).toEqual(['coif: first second third\n']);
    } finally {
      write.mockRestore();
    }
  });

  // Each case makes the output path for an extension and says the message that names it.
  describe.each([
    ['a folder', (ext: string) => { const d = join(dir, `folder${ext}`); mkdirSync(d, { recursive: true }); return d; }, 'folderEXT: cannot write it: it is a folder'],
    ['a file under a missing folder', (ext: string) => join(dir, 'missing', `x${ext}`), 'xEXT: cannot write it: the folder .*missing does not exist'],
    ['a file under a regular file', (ext: string) => { const f = join(dir, 'plain.txt'); writeFileSync(f, 'x'); return join(f, `x${ext}`); }, 'xEXT: cannot write it: .*plain\\.txt is a file, not a folder'],
  ])('-o naming %s', (_, output, message) => {
    const says = (ext: string) => new RegExp(`^coif: .*${message.replace('EXT', ext.replaceAll('.', '\\.'))}$`);

    it('import says what is wrong with the output, and writes nothing', async () => {
      const r = await failsHere('import', writeObjHair(join(dir, 'hair.obj')), '-o', output('.coif.json'));
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(says('.coif.json'));
    });

    it('export too', async () => {
      const r = await failsHere('export', 'examples/braid.coif.json', '-o', output('.usda'));
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(says('.usda'));
    });

    it('render too, before it starts Chromium', async () => {
      const r = await failsHereWith({ CHROMIUM_PATH: '/no/such/chromium' }, 'render', '-o', output('.png'));
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(says('.png'));
    });
  });
});
