import { copyFileSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { coif, coifHere, failsHere, failsHereWith, failureLine } from './run-coif.ts';
import { writeObjHair } from './fixture-hair.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-render-'));

describe('coif render', () => {
  it('renders the default hairstyle to a PNG of exactly the size asked, reporting progress', async () => {
    const out = join(dir, 'default.png');
    const { stdout, stderr } = await coif('render', '-o', out, '--size', '96', '--filter', '2', '--hairs', '8000', '--lights', 'backlit', '--json');
    const stats = JSON.parse(stdout);
    expect(stats).toMatchObject({ width: 96, height: 96, filter: 2 });
    // The default engine is auto: WebGPU, as headless Chromium gives an adapter here (SwiftShader where there is no GPU).
    expect(stats.engine).toBe('webgpu');
    expect(Math.abs(stats.strands - 8000)).toBeLessThanOrEqual(1);
    expect(stats.passes.map((p: { pass: string }) => p.pass)).toEqual(['geometry', 'light maps', 'head', 'hair', 'filter']);
    expect(stderr).toMatch(/starting the render page…\ngrowing the default hair and rendering 96×96 with a 2×2 filter…/);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([96, 96]);
    // Not a blank image: the head and hair differ from the background.
    let other = 0;
    for (let i = 0; i < png.data.length; i += 4) if (Math.abs(png.data[i] - png.data[0]) > 20) other++;
    expect(other).toBeGreaterThan(96 * 96 * 0.1);
  });

  // The colour on the default engine, WebGPU, at a quarter of the default density: the hair is told by the pixels the
  // two colours tell apart, as it is partly the scalp behind at that density (strands are drawn at their real width).
  // (Each render costs seconds of shader compiling under SwiftShader; that both engines draw the groom in the same
  // place is webgpu-engine.test.ts's.)
  it('takes the hair colour, background and camera from the command line', async () => {
    const render = async (colour: string[]) => {
      const out = join(dir, `${colour[1].slice(1)}.png`);
      const { stdout } = await coif('render', '-o', out, '--size', '64', '--filter', '1', '--engine', 'webgpu', '--background', '#204060', '--camera', '0,4,90', '--target', '0,2,0', '--hairs', '20000', ...colour, '--json');
      expect(JSON.parse(stdout)).toMatchObject({ engine: 'webgpu', width: 64, height: 64 });
      const p = PNG.sync.read(readFileSync(out));
      // The backdrop is the colour asked for, exactly as a display colour.
      for (const [v, want] of [[p.data[0], 0x20], [p.data[1], 0x40], [p.data[2], 0x60]]) expect(Math.abs(v - want)).toBeLessThanOrEqual(1);
      return p;
    };
    const dark = await render(['--hair-color', '#201008']);
    const blonde = await render(['--hair-color', '#e0c080', '--tip-color', '#f0d8a0']);
    const luma = (p: PNG, i: number) => p.data[i * 4] + p.data[i * 4 + 1] + p.data[i * 4 + 2];
    // The hair: what the two colours tell apart (the head and the backdrop are the same in both), the crown among it
    // where the camera asked for sees it (rows 20 to 27); there blonde is far brighter (2.3 times here).
    const hair = [...Array(64 * 64).keys()].filter((i) => Math.abs(luma(blonde, i) - luma(dark, i)) > 24);
    expect(hair.length).toBeGreaterThan(64 * 64 * 0.05);
    expect(hair.filter((i) => i >= 20 * 64 && i < 27 * 64).length).toBeGreaterThan(60);
    const mean = (p: PNG) => hair.reduce((s, i) => s + luma(p, i), 0) / hair.length;
    expect(mean(blonde)).toBeGreaterThan(mean(dark) * 1.8);
  }, 240_000);

  // Refusals, through main() in this process: each answer is main's, and needs no process of its own.
  it('refuses bad options and missing files with clear messages', async () => {
    expect((await failsHere('render', '-o', 'x.png', '--hair-color', 'brown')).stderr).toMatch(/--hair-color must be a colour written #rrggbb \(got "brown"\)/);
    expect((await failsHere('render', '-o', 'x.png', '--camera', '1,2')).stderr).toMatch(/--camera must be three numbers X,Y,Z in cm \(got "1,2"\)/);
    expect((await failsHere('render', '-o', 'x.png', '--fov', '0')).stderr).toMatch(/--fov must be a number of degrees between 1 and 170/);
    expect((await failsHere('render', '-o', 'x.png', '--melanin', 'dark')).stderr).toMatch(/--melanin must be a number \(got "dark"\)/);
    expect((await failsHere('render', '-o', 'x.png', '--roughness', '1.5')).stderr).toMatch(/--roughness must be .*1/);
    expect((await failsHere('render', '-o', 'x.png', '--tip-melanin', '0.5')).stderr).toMatch(/--tip-melanin needs melanin/);
    expect((await failsHere('render', '--size', '96')).stderr).toMatch(/give the PNG to write with -o/);
    expect((await failsHere('render', '-o', 'x.png', '--size', 'big')).stderr).toMatch(/--size must be an integer between 16 and 4096 \(got "big"\)/);
    expect((await failsHere('render', '-o', 'x.png', '--filter', '3')).stderr).toMatch(/--filter must be 1, 2 or 4/);
    expect((await failsHere('render', '-o', 'x.png', '--lights', 'disco')).stderr).toMatch(/--lights must be one of studio, backlit, key/);
    expect((await failsHere('render', '-o', 'x.png', '--engine', 'vulkan')).stderr).toMatch(/--engine must be one of auto, webgpu, webgl \(got "vulkan"\)/);
    const missing = await failsHere('render', join(dir, 'none.coif.json'), '-o', 'x.png');
    expect(missing.code).toBe(1);
    expect(missing.stderr).toMatch(/none\.coif\.json: file not found/);
    // --hairs is checked against the mannequin's hair area the page grows on, not clamped there.
    const few = await failsHereWith({ CHROMIUM_PATH: '/no/such/chromium' }, 'render', '-o', join(dir, 'x.png'), '--hairs', '300');
    expect(few.code).toBe(2);
    expect(few.stderr).toMatch(/--hairs must be between [\d,]+ and [\d,]+ strands on this head \([\d.]+ cm² of hair area at 1 to 1000 pores\/cm²\) \(got 300\)/);
    const noBrowser = await failsHereWith({ CHROMIUM_PATH: '/no/such/chromium' }, 'render', '-o', join(dir, 'x.png'));
    expect(noBrowser.code).toBe(1);
    expect(noBrowser.stderr).toMatch(/no Chromium at \/no\/such\/chromium: install the Debian package "chromium" or set CHROMIUM_PATH/);
  });

  // Refused before Chromium starts: these need none.
  describe('never writes over what it reads', () => {
    const noChromium = { CHROMIUM_PATH: '/no/such/chromium' };

    it('refuses -o naming the style, and leaves it as it was', async () => {
      const style = join(dir, 'braid.coif.json');
      copyFileSync('examples/braid.coif.json', style);
      const before = readFileSync(style);
      const r = await failsHereWith(noChromium, 'render', style, '-o', style);
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(/braid\.coif\.json: this is the style .*braid\.coif\.json, which the command reads: give -o another file$/);
      expect(readFileSync(style).equals(before)).toBe(true);
    });

    it('refuses -o naming the strand file the style names', async () => {
      const hair = writeObjHair(join(dir, 'hair.obj')), style = join(dir, 'imported.coif.json');
      await coifHere('import', hair, '-o', style);
      const before = readFileSync(hair);
      const r = await failsHereWith(noChromium, 'render', style, '-o', hair);
      expect(r.code).toBe(1);
      expect(failureLine(r.stderr)).toMatch(/hair\.obj: this is the strand file .*hair\.obj, which the command reads/);
      expect(readFileSync(hair).equals(before)).toBe(true);
    });
  });
});
