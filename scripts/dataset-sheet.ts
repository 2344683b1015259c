/**
 * A contact sheet of a dataset: one image of each sample side by side, from its
 * folder's manifest. Run: npx tsx scripts/dataset-sheet.ts DIR FILE_PREFIX OUT.png [--columns C] [--tile PX]
 * (FILE_PREFIX: a per-sample image, e.g. render-front or orientation-side).
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { PNG } from 'pngjs';

const { positionals, values } = parseArgs({ allowPositionals: true, options: { columns: { type: 'string', default: '8' }, tile: { type: 'string', default: '160' } } });
const [dir, image, out] = positionals;
if (!dir || !image || !out) throw new Error('usage: dataset-sheet.ts DIR FILE_PREFIX OUT.png [--columns C] [--tile PX]');
const columns = Number(values.columns), tile = Number(values.tile);
const records = readFileSync(join(dir, 'manifest.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l) as { id: string; files: { name: string }[]; error?: string });
const rows = Math.ceil(records.length / columns);
const sheet = new PNG({ width: columns * tile, height: rows * tile });
sheet.data.fill(0);
records.forEach((r, k) => {
  const file = r.files.find((f) => f.name === `${image}.png`);
  if (!file) return;
  const src = PNG.sync.read(readFileSync(join(dir, 'samples', r.id, file.name)));
  const ox = (k % columns) * tile, oy = Math.floor(k / columns) * tile, scale = src.width / tile;
  // A box filter: each tile pixel is the mean of the source pixels under it.
  for (let y = 0; y < tile; y++) for (let x = 0; x < tile; x++) {
    const sum = [0, 0, 0];
    let n = 0;
    for (let sy = Math.floor(y * scale); sy < Math.floor((y + 1) * scale); sy++) for (let sx = Math.floor(x * scale); sx < Math.floor((x + 1) * scale); sx++) {
      const i = (sy * src.width + sx) * 4;
      sum[0] += src.data[i]; sum[1] += src.data[i + 1]; sum[2] += src.data[i + 2]; n++;
    }
    const o = ((oy + y) * sheet.width + ox + x) * 4;
    for (let c = 0; c < 3; c++) sheet.data[o + c] = n ? Math.round(sum[c] / n) : 0;
    sheet.data[o + 3] = 255;
  }
});
writeFileSync(out, PNG.sync.write(sheet));
console.log(`wrote ${out}: ${records.length} samples, ${columns} x ${rows}`);
