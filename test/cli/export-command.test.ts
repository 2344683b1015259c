import { copyFileSync, mkdtempSync, readFileSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { coif, coifHere, failsHere, failureLine } from './run-coif.ts';
import { writeObjHair } from './fixture-hair.ts';
import { writeScalpedStyle } from './fixture-style.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-export-'));

/** A style on imported strands in `name`.obj, written to `name`.coif.json; returns both paths. */
async function importedStyle(name: string): Promise<{ hair: string; style: string }> {
  const hair = writeObjHair(join(dir, `${name}.obj`)), style = join(dir, `${name}.coif.json`);
  await coifHere('import', hair, '-o', style);
  return { hair, style };
}

const unchanged = (file: string, before: Buffer) => expect(readFileSync(file).equals(before)).toBe(true);

describe('coif export: never writes over what it reads', () => {
  it('refuses -o naming the style, through a symbolic link', async () => {
    const style = join(dir, 'braid.coif.json'), link = join(dir, 'braid.usda');
    copyFileSync('examples/braid.coif.json', style);
    symlinkSync(style, link);
    const before = readFileSync(style);
    const r = await failsHere('export', style, '-o', link);
    expect(r.code).toBe(1);
    expect(failureLine(r.stderr)).toMatch(/braid\.usda: this is the style .*braid\.coif\.json, which the command reads: give -o another file$/);
    unchanged(style, before);
  });

  it('refuses -o naming the strand file the style names', async () => {
    const { hair, style } = await importedStyle('main');
    const before = readFileSync(hair);
    const r = await failsHere('export', style, '-o', hair);
    expect(r.code).toBe(1);
    expect(failureLine(r.stderr)).toMatch(/main\.obj: this is the strand file .*main\.obj, which the command reads/);
    unchanged(hair, before);
  });

  it('refuses a head written beside the hair that would be the strand file, and writes none of the files', async () => {
    // -o x.usda writes the head to x.head.obj: here, the strands the style starts from.
    const { hair, style } = await importedStyle('x.head');
    const before = readFileSync(hair);
    const r = await failsHere('export', style, '-o', join(dir, 'x.usda'));
    expect(r.code).toBe(1);
    expect(failureLine(r.stderr)).toMatch(/x\.head\.obj: this is the strand file .*x\.head\.obj, which the command reads: give -o another file or --head-out none$/);
    unchanged(hair, before);
    expect(() => readFileSync(join(dir, 'x.usda'))).toThrow(/ENOENT/);
  });

  it('refuses guides written beside the strands that would be the strand file', async () => {
    const { hair, style } = await importedStyle('y.guides');
    const before = readFileSync(hair);
    const r = await failsHere('export', style, '-o', join(dir, 'y.obj'), '--all', '--head-out', 'none');
    expect(r.code).toBe(1);
    expect(failureLine(r.stderr)).toMatch(/y\.guides\.obj: this is the strand file .*y\.guides\.obj, which the command reads/);
    unchanged(hair, before);
  });

  it('writes the hair and the head beside it when nothing collides', async () => {
    const { style } = await importedStyle('fine');
    const { stdout } = await coif('export', style, '-o', join(dir, 'fine.usda'));
    expect(stdout).toMatch(/exported 8 strands to .*fine\.usda .*the head to .*fine\.head\.obj/);
    expect(readFileSync(join(dir, 'fine.head.obj'), 'utf8')).toMatch(/^v /m);
  });
});

describe('coif export --hairs', () => {
  it('names --hairs and its range in strands on this head, not the density behind it', async () => {
    const r = await failsHere('export', 'examples/braid.coif.json', '-o', join(dir, 'few.usda'), '--hairs', '300');
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toMatch(/^coif: --hairs must be between ([\d,]+) and ([\d,]+) strands on this head \([\d.]+ cm² of hair area at 1 to 1000 pores\/cm²\) \(got 300\)$/);
    const [, fewest, most, area] = /between ([\d,]+) and ([\d,]+) strands on this head \(([\d.]+) cm²/.exec(r.stderr)!.map((v) => Number(v.replaceAll(',', '')));
    expect(Math.abs(fewest - area)).toBeLessThan(1);
    expect(Math.abs(most - 1000 * area)).toBeLessThan(100);
    // The fewest is accepted.
    const { stdout } = await coif('export', 'examples/braid.coif.json', '-o', join(dir, 'fewest.usda'), '--hairs', String(fewest), '--head-out', 'none');
    expect(stdout).toMatch(/exported \d+ strands/);
  });

  it('measures it on a style\'s edited scalp, the area its hair grows on', async () => {
    const { file, areaCm2 } = writeScalpedStyle(join(dir, 'half.coif.json'));
    const few = await failsHere('export', file, '-o', join(dir, 'half.usda'), '--hairs', '200');
    expect(failureLine(few.stderr)).toMatch(new RegExp(`strands on this head \\(${areaCm2.toFixed(1)} cm² of hair area`));
    const { stdout } = await coif('export', file, '-o', join(dir, 'half.usda'), '--hairs', '3000', '--head-out', 'none');
    const strands = Number(/exported ([\d,]+) strands/.exec(stdout)![1].replaceAll(',', ''));
    expect(Math.abs(strands - 3000)).toBeLessThanOrEqual(1);
  });

  it('refuses it for a style on imported strands, which are not regrown', async () => {
    const { style } = await importedStyle('regrown');
    const r = await failsHere('export', style, '-o', join(dir, 'regrown.usda'), '--hairs', '5000');
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toBe('coif: --hairs: the style starts from the 8 strands imported from regrown.obj, which are not regrown');
  });
});
