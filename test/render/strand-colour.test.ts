/**
 * The groom's colour strand by strand, through the render page in real
 * Chromium (SwiftShader), on both engines: a dab of red paint on one half of a
 * sheet of hair reddens that half of the image, the colour's seed shows, a
 * colour of one pigment draws as the uniform colour did, and a request's own
 * colour setting still wins over the groom's.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { openRenderPage } from '../../src/cli/render-page-host.ts';
import { requireChromium } from '../../src/cli/find-chromium.ts';
import type { RenderRequest } from '../../src/render/render-request.ts';
import { melaninColour, type HairColour } from '../../src/core/hair-colour.ts';

const OUT = 'test-output';
const SIZE = 96;
interface Image { width: number; height: number; data: Buffer }

/** 8 cm wide sheets of strands hanging from roots along y = 4 (x from -4 to 4), three deep, as the render page takes strands. */
function sheet(perCm = 60): NonNullable<RenderRequest['strands']> {
  const n = 9, count = 8 * perCm * 3;
  const points = new Float32Array(count * n * 3), offsets = new Uint32Array(count + 1);
  let seed = 777;
  const random = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32;
  for (let s = 0; s < count; s++) {
    const x = -4 + 8 * random(), z = -0.6 * random();
    offsets[s + 1] = (s + 1) * n;
    for (let k = 0; k < n; k++) points.set([x + 0.05 * k * Math.sin(s), 4 - k, z], (s * n + k) * 3);
  }
  return { points: Buffer.from(points.buffer).toString('base64'), offsets: Buffer.from(offsets.buffer).toString('base64') };
}

/** Ash brown, one pigment root to tip, no variation. */
const ASH: HairColour = { melanin: 0.6, redness: 0, variation: 0, seed: 0 };
/** Red-brown: the same melanin, all pheomelanin. */
const RED: HairColour = { ...ASH, redness: 1 };
/** Ash with a dab of RED painted on the roots of the right half (x > 0; at least 2/3 of it from x = 2 cm). */
const PAINTED: HairColour = { ...ASH, paint: [{ centre: [3.5, 4, 0], radius: 3.5, melanin: RED.melanin, redness: RED.redness, strength: 1 }] };

/** Redness of a pixel: red over green, display values. */
const redness = (im: Image, i: number) => (im.data[i * 4] + 1) / (im.data[i * 4 + 1] + 1);
const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
/** Pixels in columns x0 .. x1 - 1 of the rows the sheet covers. */
function pixels(x0: number, x1: number): number[] {
  const out: number[] = [];
  for (let y = 20; y < 76; y++) for (let x = x0; x < x1; x++) out.push(y * SIZE + x);
  return out;
}
function maxDiff(a: Image, b: Image): number {
  let m = 0;
  for (let i = 0; i < a.data.length; i++) if ((i & 3) !== 3) m = Math.max(m, Math.abs(a.data[i] - b.data[i]));
  return m;
}

let host: Awaited<ReturnType<typeof openRenderPage>>;
beforeAll(async () => {
  mkdirSync(OUT, { recursive: true });
  host = await openRenderPage(requireChromium());
}, 180_000);
afterAll(async () => { await host?.close(); });

describe.each(['webgl', 'webgpu'] as const)('the groom\'s colour strand by strand (%s)', (engine) => {
  const strands = sheet();
  async function render(name: string, req: Partial<RenderRequest>): Promise<Image> {
    const reply = await host.render({
      engine, strands, noHead: true, ...req,
      settings: { width: SIZE, height: SIZE, filter: 2, camera: { position: [0, 0.5, 24], target: [0, 0.5, 0], fov: 28 }, ...req.settings },
    });
    expect(reply.notices).toEqual([]);
    expect(reply.engine).toBe(engine);
    const png = new PNG({ width: reply.width, height: reply.height });
    png.data = Buffer.from(reply.pixels, 'base64');
    writeFileSync(`${OUT}/strand-colour-${engine}-${name}.png`, PNG.sync.write(png));
    return { width: reply.width, height: reply.height, data: png.data };
  }

  it('draws the painted half in the paint, redder than the other, which stays as the unpainted groom', async () => {
    const painted = await render('painted', { colour: PAINTED });
    const plain = await render('plain', { colour: ASH });
    const red = await render('red', { colour: RED });
    // The left quarter and the right quarter of the sheet (about x from -4 to -2 cm and from 2 to 4 cm, 8 pixels a cm).
    const left = pixels(18, 30), right = pixels(66, 78);
    const r = (im: Image, px: number[]) => mean(px.map((i) => redness(im, i)));
    console.log(`${engine} red / green: painted left ${r(painted, left).toFixed(3)} right ${r(painted, right).toFixed(3)}; ash ${r(plain, left).toFixed(3)} ${r(plain, right).toFixed(3)}; red ${r(red, left).toFixed(3)} ${r(red, right).toFixed(3)}`);
    // Red-brown hair is distinctly redder than ash, and the same on both halves.
    expect(r(red, right)).toBeGreaterThan(1.06 * r(plain, right));
    expect(Math.abs(r(plain, right) - r(plain, left))).toBeLessThan(0.03 * r(plain, left));
    // The painted half is near the red groom (the dab fades toward its rim), the other as ash as the unpainted groom.
    const gap = r(red, right) - r(plain, right);
    expect(r(painted, right)).toBeGreaterThan(r(plain, right) + 0.6 * gap);
    expect(Math.abs(r(painted, left) - r(plain, left))).toBeLessThan(0.1 * gap);
  }, 120_000);

  it('draws a groom of one pigment as the settings of its melanin did, and a request\'s own colour wins over the groom\'s', async () => {
    const groom = await render('one-pigment', { colour: ASH });
    const base = melaninColour(ASH.melanin, ASH.redness);
    const uniform = await render('uniform', { settings: { hairBase: base, hairTip: base, melanin: ASH.melanin, redness: ASH.redness, melaninVariation: 0 } });
    expect(maxDiff(groom, uniform)).toBeLessThanOrEqual(2);
    // Settings that give a colour: the painted groom is drawn in it, bit for bit as without the groom's colour.
    const own = { hairBase: [0.6, 0.5, 0.2] as [number, number, number], hairTip: [0.6, 0.5, 0.2] as [number, number, number] };
    const over = await render('own-colour', { colour: PAINTED, settings: own });
    const alone = await render('own-colour-alone', { settings: own });
    expect(over.data.equals(alone.data)).toBe(true);
  }, 120_000);

  it('shows the colour\'s seed: another seed varies other strands', async () => {
    const varied: HairColour = { ...ASH, variation: 0.6 };
    const a = await render('seed-0', { colour: varied });
    const b = await render('seed-9', { colour: { ...varied, seed: 9 } });
    const again = await render('seed-9-again', { colour: { ...varied, seed: 9 } });
    expect(again.data.equals(b.data)).toBe(true);
    expect(maxDiff(a, b)).toBeGreaterThan(20);
  }, 120_000);
});
