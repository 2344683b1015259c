/**
 * Pictures of the default hair's drape (issue 16) on both heads, from the
 * front, the side (+X) and the back, side by side in that order:
 * docs/drape-SUFFIX-mannequin.png and docs/drape-SUFFIX-lee-perry-smith.png.
 * Run: npx tsx bench/drape-views.ts before   (or after)
 *
 * The mannequin is drawn by `coif render` (WebGL2, as the README's pictures).
 * `coif render` draws only the mannequin, so the scan is drawn here instead:
 * an orthographic view of the same frame (49 cm high, like render's camera at
 * 78 cm with its 35° field of view), the head shaded and z-buffered, each hair
 * segment a line at twice the size, filtered down.
 *
 * View space: `u` right, `v` up (the head frame's Y), `depth` toward the viewer, cm.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import type { HeadMesh } from '../src/core/head-mesh.ts';
import type { Strands } from '../src/core/strands.ts';
import { writeAtomicallySync } from '../src/io/write-atomically.ts';
import { defaultHairs } from './default-hair.ts';

const SIZE = 384, SUPERSAMPLE = 2;
/** The point every view looks at and the height it spans, head frame cm. */
const TARGET_Y = -4, DISTANCE = 78, SPAN = 2 * DISTANCE * Math.tan((17.5 * Math.PI) / 180);

/** A view: where its camera is (unit, from the target) and its right-hand direction, both level. */
interface View { name: string; toCamera: [number, number, number]; right: [number, number, number] }
const VIEWS: View[] = [
  { name: 'front', toCamera: [0, 0, 1], right: [1, 0, 0] },
  { name: 'side', toCamera: [1, 0, 0], right: [0, 0, -1] },
  { name: 'back', toCamera: [0, 0, -1], right: [-1, 0, 0] },
];

const ROOT = fileURLToPath(new URL('..', import.meta.url));

const suffix = process.argv[2];
if (!suffix || !/^[a-z0-9-]+$/.test(suffix)) {
  console.error('usage: tsx bench/drape-views.ts SUFFIX   (before, after: lower-case letters, digits and dashes; names docs/drape-SUFFIX-HEAD.png)');
  process.exit(2);
}

for (const { name, head, strands } of await defaultHairs()) {
  const views = name === 'mannequin' ? renderMannequin() : VIEWS.map((view) => drawOrthographic(head, strands, view));
  const out = join(ROOT, 'docs', `drape-${suffix}-${name}.png`);
  writeAtomicallySync(out, PNG.sync.write(sideBySide(views)));
  console.log(`wrote ${out}: ${VIEWS.map((v) => v.name).join(' | ')}`);
}

/** The three views of the default hair on the mannequin, each by `coif render`. */
function renderMannequin(): PNG[] {
  const dir = mkdtempSync(join(tmpdir(), 'coif-drape-'));
  try {
    return VIEWS.map((view) => {
      const file = join(dir, `${view.name}.png`);
      const camera = view.toCamera.map((c, k) => c * DISTANCE + (k === 1 ? TARGET_Y : 0)).join(',');
      execFileSync(process.execPath, [join(ROOT, 'bin/coif.mjs'), 'render', '-o', file, '--size', String(SIZE), '--engine', 'webgl', '--camera', camera, '--target', `0,${TARGET_Y},0`], { stdio: 'inherit' });
      return PNG.sync.read(readFileSync(file));
    });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

function sideBySide(views: PNG[]): PNG {
  const out = new PNG({ width: SIZE * views.length, height: SIZE });
  views.forEach((v, i) => PNG.bitblt(v, out, 0, 0, SIZE, SIZE, i * SIZE, 0));
  return out;
}

/** The head and the hair seen along -toCamera, orthographically. */
function drawOrthographic(head: HeadMesh, strands: Strands, view: View): PNG {
  const n = SIZE * SUPERSAMPLE, pixel = SPAN / n;
  const [cx, cy, cz] = view.toCamera, [rx, , rz] = view.right;
  // Pixel coordinates (column, row from the top) and depth of a head-frame point.
  const col = (x: number, z: number) => (x * rx + z * rz) / pixel + n / 2;
  const row = (y: number) => (TARGET_Y - y) / pixel + n / 2;
  const depthOf = (x: number, y: number, z: number) => x * cx + y * cy + z * cz;
  const depth = new Float32Array(n * n).fill(-Infinity);
  const rgb = new Float32Array(n * n * 3);
  for (let i = 0; i < n * n; i++) rgb.set([0.13, 0.15, 0.2], i * 3);
  // A light from above the viewer's left shoulder.
  const lx = cx - 0.4 * rx, ly = 0.6, lz = cz - 0.4 * rz, ll = Math.hypot(lx, ly, lz);

  const p = head.positions, idx = head.indices;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const shade = 0.3 + 0.75 * Math.abs(nx * lx + ny * ly + nz * lz) / (Math.hypot(nx, ny, nz) * ll || 1);
    const x0 = col(p[a], p[a + 2]), y0 = row(p[a + 1]), x1 = col(p[b], p[b + 2]), y1 = row(p[b + 1]), x2 = col(p[c], p[c + 2]), y2 = row(p[c + 1]);
    const d0 = depthOf(p[a], p[a + 1], p[a + 2]), d1 = depthOf(p[b], p[b + 1], p[b + 2]), d2 = depthOf(p[c], p[c + 1], p[c + 2]);
    const area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if (area === 0) continue;
    const i0 = Math.max(0, Math.floor(Math.min(x0, x1, x2))), i1 = Math.min(n - 1, Math.ceil(Math.max(x0, x1, x2)));
    const j0 = Math.max(0, Math.floor(Math.min(y0, y1, y2))), j1 = Math.min(n - 1, Math.ceil(Math.max(y0, y1, y2)));
    for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) {
      const px = i + 0.5, py = j + 0.5;
      // Barycentric weights of b and c; inside when all three are non-negative.
      const wb = ((px - x0) * (y2 - y0) - (x2 - x0) * (py - y0)) / area;
      const wc = ((x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)) / area;
      if (wb < 0 || wc < 0 || wb + wc > 1) continue;
      const d = d0 + (d1 - d0) * wb + (d2 - d0) * wc, v = i + n * j;
      if (d <= depth[v]) continue;
      depth[v] = d;
      rgb.set([0.8 * shade, 0.74 * shade, 0.68 * shade], v * 3);
    }
  }

  // Hair: the nearest strand wins a pixel, shaded by how its tangent meets the light (Kajiya-Kay's diffuse term).
  const hp = strands.positions(), o = strands.offsets();
  for (let s = 0; s < strands.strandCount; s++) for (let k = o[s] + 1; k < o[s + 1]; k++) {
    const a = (k - 1) * 3, b = k * 3;
    const tx = hp[b] - hp[a], ty = hp[b + 1] - hp[a + 1], tz = hp[b + 2] - hp[a + 2], tl = Math.hypot(tx, ty, tz) || 1;
    const cos = (tx * lx + ty * ly + tz * lz) / (tl * ll);
    const shade = (0.25 + 0.75 * Math.sqrt(Math.max(0, 1 - cos * cos))) * (0.7 + 0.3 * ((k - o[s]) / (o[s + 1] - o[s])));
    const xa = col(hp[a], hp[a + 2]), ya = row(hp[a + 1]), xb = col(hp[b], hp[b + 2]), yb = row(hp[b + 1]);
    const da = depthOf(hp[a], hp[a + 1], hp[a + 2]), db = depthOf(hp[b], hp[b + 1], hp[b + 2]);
    const steps = Math.ceil(Math.hypot(xb - xa, yb - ya) * 2) + 1;
    for (let q = 0; q <= steps; q++) {
      const f = q / steps, i = Math.floor(xa + (xb - xa) * f), j = Math.floor(ya + (yb - ya) * f);
      if (i < 0 || j < 0 || i >= n || j >= n) continue;
      const v = i + n * j, d = da + (db - da) * f;
      if (d <= depth[v]) continue;
      depth[v] = d;
      rgb.set([0.5 * shade, 0.35 * shade, 0.22 * shade], v * 3);
    }
  }

  // Box filter down to SIZE; the colours are display values.
  const png = new PNG({ width: SIZE, height: SIZE });
  for (let j = 0; j < SIZE; j++) for (let i = 0; i < SIZE; i++) for (let ch = 0; ch < 3; ch++) {
    let sum = 0;
    for (let dj = 0; dj < SUPERSAMPLE; dj++) for (let di = 0; di < SUPERSAMPLE; di++) sum += rgb[((i * SUPERSAMPLE + di) + n * (j * SUPERSAMPLE + dj)) * 3 + ch];
    png.data[(i + SIZE * j) * 4 + ch] = Math.round(255 * Math.min(1, sum / SUPERSAMPLE ** 2));
    png.data[(i + SIZE * j) * 4 + 3] = 255;
  }
  return png;
}
