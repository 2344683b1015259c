/**
 * Files a user gives or a document names (a head, a strand file, the head the
 * strands were made on, the document itself) are read only where they are
 * regular files under a size cap: a FIFO or /dev/zero is refused at once,
 * naming the file and why, never waited on or read without end.
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { readInputFile } from '../../src/io/read-input-file.ts';
import { HeadFileError } from '../../src/io/head-file.ts';
import { StrandFileError } from '../../src/io/strand-data.ts';
import { StyleError } from '../../src/style/read-style.ts';
import { loadHead, loadImportedHair, loadStyle } from '../../src/cli/load-head.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-input-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const fifo = join(dir, 'head.fifo.obj');
execFileSync('mkfifo', [fifo]);
const folder = join(dir, 'folder.obj');
mkdirSync(folder);

async function reason(read: Promise<unknown>): Promise<string> {
  const start = performance.now();
  try {
    await read;
  } catch (e) {
    expect(performance.now() - start).toBeLessThan(1000);
    return (e as Error).message;
  }
  throw new Error('expected a refusal');
}

const plain = (reason: string) => new Error(reason);

describe('readInputFile', () => {
  it('reads a regular file whole', async () => {
    const file = join(dir, 'ok.txt');
    writeFileSync(file, 'twelve bytes');
    expect(new TextDecoder().decode(await readInputFile(file, 12, plain))).toBe('twelve bytes');
  });

  it('refuses a FIFO, a device, a folder, a missing file and one over the cap, saying which', async () => {
    expect(await reason(readInputFile(fifo, 100, plain))).toBe('is not a regular file (it is a FIFO)');
    expect(await reason(readInputFile('/dev/zero', 100, plain))).toBe('is not a regular file (it is a device)');
    expect(await reason(readInputFile(folder, 100, plain))).toBe('is a directory, not a file');
    expect(await reason(readInputFile(join(dir, 'none.obj'), 100, plain))).toBe('file not found');
    const file = join(dir, 'big.txt');
    writeFileSync(file, 'thirteen bytes'.slice(0, 13));
    expect(await reason(readInputFile(file, 12, plain))).toBe('is 13 bytes, more than the 12 this reads');
  });
});

describe('every file the CLI opens goes through it', () => {
  it('--head and a document\'s head.file', async () => {
    const e = await reason(loadHead('/dev/zero'));
    expect(e).toBe('/dev/zero: is not a regular file (it is a device)');
    await expect(loadHead(fifo)).rejects.toThrow(HeadFileError);
    const doc = join(dir, 'style.coif.json');
    writeFileSync(doc, JSON.stringify({ format: 'coif-style', version: 3, head: { name: 'h', file: 'head.fifo.obj', vertices: 10, triangles: 10 }, params: {}, operations: [] }));
    const { headFile } = await loadStyle(doc);
    expect(await reason(loadHead(headFile))).toBe(`${fifo}: is not a regular file (it is a FIFO)`);
  });

  it('the document itself', async () => {
    await expect(loadStyle(fifo)).rejects.toThrow(StyleError);
    expect(await reason(loadStyle(fifo))).toBe(`${fifo}: is not a regular file (it is a FIFO)`);
  });

  it('a document\'s hair.file and madeOn', async () => {
    const hairFifo = join(dir, 'hair.fifo.hair');
    execFileSync('mkfifo', [hairFifo]);
    const ref = { file: 'hair.fifo.hair', units: 'cm', up: '+y', front: '+z', strands: 1, points: 2 } as const;
    await expect(loadImportedHair(ref, join(dir, 'style.coif.json'))).rejects.toThrow(StrandFileError);
    expect(await reason(loadImportedHair(ref, join(dir, 'style.coif.json')))).toBe(`${hairFifo}: is not a regular file (it is a FIFO)`);
    // A readable strand file, made on a head that is a FIFO.
    writeFileSync(join(dir, 'ok.obj'), 'v 0 0 0\nv 0 1 0\nl 1 2\n');
    const madeOn = loadImportedHair({ ...ref, file: 'ok.obj', madeOn: 'head.fifo.obj' }, join(dir, 'style.coif.json'));
    await expect(madeOn).rejects.toThrow(HeadFileError);
    expect(await reason(loadImportedHair({ ...ref, file: 'ok.obj', madeOn: 'head.fifo.obj' }, join(dir, 'style.coif.json')))).toBe(`${fifo}: is not a regular file (it is a FIFO)`);
  });
});
