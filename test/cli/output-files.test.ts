import { execFile, execFileSync, spawn } from 'node:child_process';
import { promisify } from 'node:util';
import { lstatSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, readlinkSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkOutputs, writeOutput } from '../../src/cli/output-files.ts';
import { coif, failsHere, failureLine } from './run-coif.ts';
import { writeObjHair } from './fixture-hair.ts';

const run = promisify(execFile);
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

describe('-o naming something other than a regular file', () => {
  const hair = writeObjHair(join(dir, 'hair.obj'));
  const isStyle = (text: string) => expect(JSON.parse(text)).toMatchObject({ format: 'coif-style', hair: { strands: 8 } });

  it('a FIFO is written into, and stays a FIFO', async () => {
    const fifo = join(dir, 'style.fifo');
    execFileSync('mkfifo', [fifo]);
    // Read by another process while coif writes; given up on if nothing ever writes to it.
    const reader = spawn('cat', [fifo]);
    let text = '';
    reader.stdout.on('data', (d: Buffer) => { text += d; });
    const read = new Promise<void>((done) => reader.on('close', () => done()));
    const killer = setTimeout(() => reader.kill(), 20_000);
    try {
      const { stdout } = await coif('import', hair, '-o', fifo);
      expect(stdout).toMatch(/wrote .*style\.fifo$/m);
      await Promise.race([read, new Promise((done) => setTimeout(done, 3000))]);
    } finally {
      clearTimeout(killer);
      reader.kill();
    }
    isStyle(text);
    expect(lstatSync(fifo).isFIFO()).toBe(true);
  });

  it('a symbolic link is followed: the link stays, its target holds the file', async () => {
    const elsewhere = join(dir, 'elsewhere');
    mkdirSync(elsewhere);
    const target = join(elsewhere, 'real.coif.json'), link = join(dir, 'link.coif.json');
    writeFileSync(target, 'earlier');
    symlinkSync(target, link);
    await coif('import', hair, '-o', link);
    expect(lstatSync(link).isSymbolicLink()).toBe(true);
    expect(readlinkSync(link)).toBe(target);
    isStyle(readFileSync(target, 'utf8'));
    expect(readdirSync(elsewhere)).toEqual(['real.coif.json']);
  });

  it('a symbolic link to a file not there yet makes that file', async () => {
    const target = join(dir, 'elsewhere-new', 'new.coif.json'), link = join(dir, 'dangling.coif.json');
    mkdirSync(join(dir, 'elsewhere-new'));
    symlinkSync(target, link);
    await coif('import', hair, '-o', link);
    expect(lstatSync(link).isSymbolicLink()).toBe(true);
    isStyle(readFileSync(target, 'utf8'));
  });

  it('/dev/null is written into and stays the device', async () => {
    const before = statSync('/dev/null');
    await coif('import', hair, '-o', '/dev/null');
    const after = lstatSync('/dev/null');
    expect(after.isCharacterDevice()).toBe(true);
    expect(after.rdev).toBe(before.rdev);
    expect(readdirSync('/dev').filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  // Node gives a child a socket as stdout; a shell's | is a pipe (a FIFO).
  it.each([['a socket', ''], ['a pipe', ' | cat']])('/dev/stdout on %s: the file goes down it under that name, the summary to stderr', async (_, pipe) => {
    const { stdout, stderr } = await run('sh', ['-c', `"${process.execPath}" bin/coif.mjs export examples/braid.coif.json -o /dev/stdout --format usd --head-out none --hairs 2000${pipe}`], { maxBuffer: 1 << 26 });
    expect(stdout).toMatch(/^#usda 1\.0\n[^]*BasisCurves/);
    expect(stdout).not.toMatch(/exported/);
    expect(stderr).toMatch(/^exported [\d,]+ strands to \/dev\/stdout \(/);
    expect(lstatSync('/dev/stdout').isSymbolicLink()).toBe(true);
    expect(readdirSync('/dev').filter((f) => f.startsWith('stdout.'))).toEqual([]);
  });

  it('a pipe or a device takes one file: export refuses the head beside it before any work', async () => {
    const r = await failsHere('export', 'examples/braid.coif.json', '-o', '/dev/null', '--format', 'usd');
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toBe('coif: -o /dev/null is a pipe or a device: it takes the hair alone; give --head-out none');
    expect(readdirSync('/dev').filter((f) => f.startsWith('null.'))).toEqual([]);
  });

  it('a socket is refused, naming it, and left as it was', async () => {
    const socket = join(dir, 'style.sock');
    const server = createServer();
    await new Promise<void>((done) => server.listen(socket, done));
    try {
      const r = await failsHere('import', hair, '-o', socket);
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(/^coif: .*style\.sock: cannot write it: it is a socket, not a file$/);
      expect(lstatSync(socket).isSocket()).toBe(true);
    } finally {
      server.close();
    }
  });
});
