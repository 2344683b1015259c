import { mkdirSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkOutputs, writeOutput } from '../../src/cli/output-files.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-output-'));

describe('writeOutput: a failed write names the file and the reason, and leaves nothing behind', () => {
  // Past checkOutputs (a folder made or removed meanwhile), the write itself fails: these are its errors.
  it.each([
    ['onto a folder', () => { const d = join(dir, 'folder.png'); mkdirSync(d); return d; }, /folder\.png: cannot write it: it is a folder$/],
    ['into a missing folder', () => join(dir, 'missing', 'x.png'), /x\.png: cannot write it: the folder .*missing does not exist$/],
    ['under a regular file', () => { const f = join(dir, 'plain.txt'); writeFileSync(f, 'x'); return join(f, 'x.png'); }, /x\.png: cannot write it: a part of .*plain\.txt is a file, not a folder$/],
  ])('%s', async (_, file, message) => {
    await expect(writeOutput(file(), 'bytes')).rejects.toThrow(message);
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('replaces an earlier file whole', async () => {
    const f = join(dir, 'again.txt');
    writeFileSync(f, 'earlier, and longer');
    await writeOutput(f, 'new');
    expect(readFileSync(f, 'utf8')).toBe('new');
  });
});

describe('checkOutputs', () => {
  it('lets an output through that is no input, and skips inputs that do not exist', async () => {
    const input = join(dir, 'in.txt');
    writeFileSync(input, 'x');
    await expect(checkOutputs([{ file: join(dir, 'out.txt') }], [{ file: input, what: 'the input' }, { file: join(dir, 'none'), what: 'a missing one' }])).resolves.toBeUndefined();
    await expect(checkOutputs([{ file: input, remedy: 'try again' }], [{ file: input, what: 'the input' }])).rejects.toThrow(/in\.txt: this is the input .*in\.txt, which the command reads: try again$/);
  });
});
