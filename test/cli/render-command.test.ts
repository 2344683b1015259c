import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { coif, fails, failsWith } from './run-coif.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-render-'));

describe('coif render', () => {
  it('renders the default hairstyle to a PNG of exactly the size asked, reporting progress', async () => {
    const out = join(dir, 'default.png');
    const { stdout, stderr } = await coif('render', '-o', out, '--size', '96', '--filter', '2', '--hairs', '8000', '--lights', 'backlit', '--json');
    const stats = JSON.parse(stdout);
    expect(stats).toMatchObject({ width: 96, height: 96, filter: 2 });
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

  it('refuses bad options and missing files with clear messages', async () => {
    expect((await fails('render', '--size', '96')).stderr).toMatch(/give the PNG to write with -o/);
    expect((await fails('render', '-o', 'x.png', '--size', 'big')).stderr).toMatch(/--size must be an integer between 16 and 4096 \(got "big"\)/);
    expect((await fails('render', '-o', 'x.png', '--filter', '3')).stderr).toMatch(/--filter must be 1, 2 or 4/);
    expect((await fails('render', '-o', 'x.png', '--lights', 'disco')).stderr).toMatch(/--lights must be one of studio, backlit, key/);
    const missing = await fails('render', join(dir, 'none.coif.json'), '-o', 'x.png');
    expect(missing.code).toBe(1);
    expect(missing.stderr).toMatch(/none\.coif\.json: file not found/);
    const noBrowser = await failsWith({ CHROMIUM_PATH: '/no/such/chromium' }, 'render', '-o', join(dir, 'x.png'));
    expect(noBrowser.code).toBe(1);
    expect(noBrowser.stderr).toMatch(/no Chromium at \/no\/such\/chromium: install the Debian package "chromium" or set CHROMIUM_PATH/);
  });
});
