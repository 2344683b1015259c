import { afterAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { datasetCommand } from '../../src/cli/dataset-command.ts';
import type { SampleRecord } from '../../src/cli/dataset-sample.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-dataset-render-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('coif dataset renders', () => {
  it("renders each view of each sample in its worker's Chromium, its hair where the sample's mask says, in the drawn colour", async () => {
    const recipe = join(dir, 'render.coif-recipe.json');
    writeFileSync(recipe, JSON.stringify({
      format: 'coif-recipe', version: 1, seed: 6,
      params: { density: 30, segments: 12, length: 24, settleSteps: 0 },
      colour: { melanin: { choice: [0.05, 0.95] }, redness: 0.1, variation: 0 },
      views: [{ name: 'front', distance: 55 }], render: { size: 96, filter: 1, engine: 'webgl' }, outputs: ['render', 'mask'],
    }));
    const out = join(dir, 'out');
    // Seed 6 draws blond hair for sample 0 and black for sample 1.
    expect(await datasetCommand([recipe, '-o', out, '--count', '2', '--workers', '1'], () => undefined, () => undefined)).toBe(0);
    const records: SampleRecord[] = readFileSync(join(out, 'manifest.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const hairLuminance = records.map((r) => {
      expect(r.error).toBeUndefined();
      const image = PNG.sync.read(readFileSync(join(out, 'samples', r.id, 'render-front.png')));
      const mask = PNG.sync.read(readFileSync(join(out, 'samples', r.id, 'mask-front.png')));
      expect([image.width, image.height]).toEqual([96, 96]);
      let sum = 0, n = 0, background = 0;
      for (let i = 0; i < 96 * 96; i++) {
        const l = 0.2126 * image.data[i * 4] + 0.7152 * image.data[i * 4 + 1] + 0.0722 * image.data[i * 4 + 2];
        if (mask.data[i * 4] === 255) { sum += l; n++; } else if (i < 96) background += l / 96;
      }
      expect(n).toBeGreaterThan(500);
      return { melanin: r.drawn!.colour!.melanin, hair: sum / n, background };
    });
    const light = hairLuminance.filter((h) => h.melanin === 0.05), dark = hairLuminance.filter((h) => h.melanin === 0.95);
    expect(light.length && dark.length).toBeTruthy();
    // Blond hair shows brighter than black hair where the mask puts hair.
    expect(Math.min(...light.map((h) => h.hair))).toBeGreaterThan(Math.max(...dark.map((h) => h.hair)) + 20);
  });
});
