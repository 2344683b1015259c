import { mkdtempSync, readFileSync, writeFileSync, copyFileSync, linkSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { coif, coifHere, failsHere, failureLine } from './run-coif.ts';
import { writeObjHair } from './fixture-hair.ts';
import { hasShared, PEER } from '../shared-assets.ts';
import { readUsdCurves } from '../../src/io/usd-curves.ts';
import { STYLE_VERSION } from '../../src/style/style-document.ts';
import { readStrandFile, strandsInHeadFrame } from '../../src/io/hair-import.ts';

describe.skipIf(!hasShared)('coif import: another tool\'s strands as a style', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-import-'));
  const peer = (f: string) => join(PEER, f);

  it('reads the same 100 strands and 1,165 points from the peer .hair, .data and .abc', () => {
    const sets = ['Bangs_100.hair', 'Bangs_100.data', 'Bangs_100.abc'].map((f) => readStrandFile(f, new Uint8Array(readFileSync(peer(f)))));
    for (const d of sets) {
      expect(d.offsets.length - 1).toBe(100);
      expect(d.points.length / 3).toBe(1165);
      expect(d.points).toEqual(sets[0].points);
    }
    // Millimetres, guessed from the hair's size.
    const cm = strandsInHeadFrame(sets[0], { units: 'auto', axes: { up: '+y', front: '+z' } });
    expect(cm.points[0]).toBeCloseTo(sets[0].points[0] / 10, 5);
  });

  it('imports the strands made on the peer head onto it, and the style applies, exports and replays', async () => {
    const style = join(dir, 'bangs.coif.json');
    const { stdout } = await coif('import', peer('Bangs_100.abc'), '-o', style, '--made-on', peer('Bangs_head.ply'), '--up=+x', '--front=-y', '--wisp-size', '4');
    expect(stdout).toMatch(/imported 100 strands \(1165 points\) .* as 100 strands in 25 wisps/);
    const doc = JSON.parse(readFileSync(style, 'utf8'));
    expect(doc.version).toBe(STYLE_VERSION);
    // Imported hair is the other tool's groom as it was made: it is not draped.
    expect(doc.params.settleSteps).toBe(0);
    expect(doc.hair).toMatchObject({ strands: 100, points: 1165, up: '+x', front: '-y' });
    const applied = JSON.parse((await coif('apply', style, '--json')).stdout);
    expect(applied.strands).toBe(100);
    expect(applied.nodesInside).toBe(0);
    const out = join(dir, 'combed.usda'), plain = join(dir, 'plain.usda');
    await coif('export', style, '-o', plain, '--head-out', 'none');
    const a = readUsdCurves(new Uint8Array(readFileSync(plain)), plain)[0].data;
    // A comb stroke added to the document, through the middle of the longest strand: the imported hair is styled like any other.
    let longest = 0;
    for (let s = 1; s < 100; s++) if (a.offsets[s + 1] - a.offsets[s] > a.offsets[longest + 1] - a.offsets[longest]) longest = s;
    const mid = (a.offsets[longest] + Math.floor((a.offsets[longest + 1] - a.offsets[longest]) / 2)) * 3;
    const at = [a.points[mid], a.points[mid + 1], a.points[mid + 2]];
    doc.operations.push({ tool: 'comb', params: { radius: 4, strength: 1 }, path: [[...at, 0, 0, -1], [at[0] + 4, at[1] - 2, at[2], 0, 0, -1]] });
    const combed = join(dir, 'combed.coif.json');
    writeFileSync(combed, JSON.stringify(doc));
    await coif('export', combed, '-o', out, '--head-out', 'none');
    const b = readUsdCurves(new Uint8Array(readFileSync(out)), out)[0].data;
    expect(b.offsets.length - 1).toBe(100);
    let moved = 0;
    for (let s = 0; s < 100; s++) {
      const t = (a.offsets[s + 1] - 1) * 3;
      if (Math.hypot(a.points[t] - b.points[t], a.points[t + 1] - b.points[t + 1], a.points[t + 2] - b.points[t + 2]) > 0.2) moved++;
    }
    expect(moved).toBeGreaterThan(3);
  });

  it('renders a style on imported hair: the strands travel to the render page with it', async () => {
    const style = join(dir, 'render.coif.json');
    await coif('import', peer('Bangs_100.data'), '-o', style, '--made-on', peer('Bangs_head.ply'), '--up=+x', '--front=-y');
    const { stdout } = await coif('render', style, '-o', join(dir, 'render.png'), '--size', '64', '--filter', '1', '--json');
    expect(JSON.parse(stdout).strands).toBe(100);
  });

  it('refuses a style whose imported hair file has changed, naming it', async () => {
    const style = join(dir, 'moved.coif.json');
    const hair = join(dir, 'bangs.hair');
    copyFileSync(peer('Bangs_100.hair'), hair);
    await coifHere('import', hair, '-o', style);
    writeFileSync(hair, readFileSync(peer('Bangs_100.data')).subarray(0, 200));
    const { code, stderr } = await failsHere('apply', style);
    expect(code).toBe(1);
    expect(stderr).toMatch(/bangs\.hair: byte \d+: /);
  });
});

describe('coif import: never writes over what it reads', () => {
  const dir = mkdtempSync(join(tmpdir(), 'coif-import-inputs-'));

  it.each([
    ['the strand file itself', (hair: string) => hair],
    ['the strand file spelt another way', (hair: string) => relative(process.cwd(), `${dir}//./${basename(hair)}`)],
    ['a hard link to the strand file', (hair: string) => { const l = `${hair}.link`; linkSync(hair, l); return l; }],
    ['a symbolic link to the strand file', (hair: string) => { const l = `${hair}.sym`; symlinkSync(hair, l); return l; }],
  ])('refuses -o naming %s, and leaves it byte for byte as it was', async (what, output) => {
    const hair = writeObjHair(join(dir, `${what.replaceAll(' ', '-')}.obj`));
    const before = readFileSync(hair);
    const out = output(hair);
    const r = await failsHere('import', hair, '-o', out);
    expect(r.code).toBe(1);
    expect(failureLine(r.stderr)).toMatch(/: this is the strand file .*\.obj, which the command reads: give -o another file$/);
    expect(readFileSync(hair).equals(before)).toBe(true);
  });

  it('refuses -o naming the head it styles on or the one the strands were made on', async () => {
    const hair = writeObjHair(join(dir, 'heads.obj'));
    const head = join(dir, 'head.obj');
    writeFileSync(head, readFileSync(hair));
    for (const option of ['--head', '--made-on']) {
      const r = await failsHere('import', hair, option, head, '-o', head);
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(option === '--head' ? /this is the head .*head\.obj/ : /this is the head the strands were made on .*head\.obj/);
      expect(readFileSync(head).equals(readFileSync(hair))).toBe(true);
    }
  });

  it('names --wisp-size, not the parameter behind it', async () => {
    const r = await failsHere('import', writeObjHair(join(dir, 'wisps.obj')), '-o', join(dir, 'wisps.coif.json'), '--wisp-size', '0');
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toBe('coif: --wisp-size must be an integer between 1 and 1000 strands (got "0")');
  });
});
