import { mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { coif } from './run-coif.ts';
import { simulateCommand } from '../../src/cli/simulate-command.ts';
import { UsageError } from '../../src/cli/usage-error.ts';
import { HeadMotionError } from '../../src/physics/head-motion.ts';
import { openAlembicCurves } from '../../src/io/alembic-curves.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-simulate-'));
const simulate = (...args: string[]) => simulateCommand(args, () => undefined);

describe('coif simulate', () => {
  it('writes an animated Alembic file of the strands, a sample a frame, and prints what it did', async () => {
    const out = join(dir, 'nod.abc');
    const { stdout } = await coif('simulate', 'examples/braid.coif.json', '--motion', 'nod', '--seconds', '0.25', '--fps', '12', '--hairs', '1500', '-o', out, '--json');
    const summary = JSON.parse(stdout);
    expect(summary).toMatchObject({ output: out, motion: 'nod', frames: 3, fps: 12, frame: 'world', units: 'cm' });
    const abc = openAlembicCurves(new Uint8Array(readFileSync(out)), out);
    expect(abc.objects.map((o) => [o.name, o.guide, o.data.offsets.length - 1, o.data.points.length / 3])).toEqual([['Strands', false, summary.strands, summary.points]]);
    expect(abc.motion[0]).toEqual({ samples: 3, timePerCycle: 1 / 12, startTime: 1 / 12 });
    const frames = [0, 1, 2].map((k) => abc.positions(0, k));
    expect(frames[1]).not.toEqual(frames[0]);
    expect(frames[2]).not.toEqual(frames[1]);
    expect(frames[0].length).toBe(summary.points * 3);
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it.each([
    [['--seconds', '0'], /^--seconds must be above 0 and at most 600/],
    [['--seconds', '601'], /^--seconds must be above 0 and at most 600/],
    [['--fps', '0.5'], /^--fps must be 1 to 240/],
    [['--fps', 'fast'], /^--fps must be 1 to 240 \(frames a second\) \(got "fast"\)/],
    [['--seconds', '600', '--fps', '240'], /^--seconds 600 at --fps 240 is 144,000 frames, more than the 14,400 a bake may take/],
    [['--motion', 'spin'], /^--motion must be turntable, nod or a recorded head motion FILE\.json \(got "spin"\)/],
    [['-o', join(dir, 'x.usda')], /coif simulate writes Alembic, OUT\.abc$/],
    [['-o', '/dev/null'], /is a pipe or a device/],
  ])('refuses %j, naming the option', async (args, message) => {
    const run = simulate('examples/braid.coif.json', '-o', join(dir, 'refused.abc'), ...args);
    await expect(run).rejects.toThrow(UsageError);
    await expect(simulate('examples/braid.coif.json', '-o', join(dir, 'refused.abc'), ...args)).rejects.toThrow(message);
  });

  it('refuses a bake that would write more than the point samples allowed, before it starts', async () => {
    const out = join(dir, 'long.abc');
    await expect(simulate('examples/braid.coif.json', '--seconds', '600', '--fps', '24', '--hairs', '1500', '-o', out))
      .rejects.toThrow(/^14,400 frames of [\d,]+ points is more than the 500,000,000 point samples a bake may write: lower --seconds or --fps, or give --hairs or --guides$/);
    expect(readdirSync(dir).filter((f) => f.includes('long.abc'))).toEqual([]);
  });

  it('refuses a bad head motion file naming the file and the JSON path, and leaves the output as it was', async () => {
    const motion = join(dir, 'bad.json'), out = join(dir, 'kept.abc');
    writeFileSync(motion, JSON.stringify({ format: 'coif-head-motion', version: 1, samples: [{ t: 0, q: [0, 0, 0, 1] }, { t: 0, q: [0, 0, 0, 1] }] }));
    writeFileSync(out, 'earlier');
    await expect(simulate('examples/braid.coif.json', '--motion', motion, '-o', out)).rejects.toThrow(HeadMotionError);
    await expect(simulate('examples/braid.coif.json', '--motion', motion, '-o', out)).rejects.toThrow(`${motion}: samples[1].t: 0 s does not come after the sample before (0 s)`);
    await expect(simulate('examples/braid.coif.json', '--motion', join(dir, 'missing.json'), '-o', out)).rejects.toThrow(/missing\.json: file not found/);
    expect(readFileSync(out, 'utf8')).toBe('earlier');
  });
});
