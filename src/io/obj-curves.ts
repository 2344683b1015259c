/**
 * Wavefront OBJ polylines: every point a `v x y z` line and every strand an
 * `l` line of its points' 1-based indices, the form Blender, Maya and Houdini
 * read as curves. Reading takes `v` and `l` lines (negative indices too) and
 * skips the rest. Units are the file's own.
 */
import { checkStrandData, MAX_POINTS, StrandFileError, type StrandData } from './strand-data.ts';
import { floatText } from './float-text.ts';
import { decodeText, grown, Words } from './text-words.ts';

export function writeObjCurves(d: StrandData, comment = 'Coif strands'): Uint8Array {
  checkStrandData(d);
  const out: string[] = [`# ${comment}: ${d.offsets.length - 1} strands, ${d.points.length / 3} points`, 'o hair'];
  const p = d.points;
  for (let i = 0; i < p.length; i += 3) out.push(`v ${floatText(p[i])} ${floatText(p[i + 1])} ${floatText(p[i + 2])}`);
  for (let s = 0; s + 1 < d.offsets.length; s++) {
    const ids: number[] = [];
    for (let k = d.offsets[s]; k < d.offsets[s + 1]; k++) ids.push(k + 1);
    out.push(`l ${ids.join(' ')}`);
  }
  return new TextEncoder().encode(out.join('\n') + '\n');
}

export function readObjCurves(bytes: Uint8Array, file: string): StrandData {
  const text = decodeText(bytes, file);
  // Points as float32 (what they become), and the polylines' point ids, both grown as they fill.
  let verts = new Float32Array(3 * 1024), ids = new Uint32Array(1024);
  let count = 0, total = 0;
  const ends: number[] = [0];
  for (let at = 0, li = 1; at < text.length; li++) {
    const eol = text.indexOf('\n', at), end = eol < 0 ? text.length : eol;
    const words = new Words(text, at, end);
    const fail = (reason: string): never => { throw new StrandFileError(file, `line ${li}`, reason); };
    if (words.next() && words.stop - words.start === 1) {
      const key = text[words.start];
      if (key === 'v') {
        if (count >= MAX_POINTS) fail(`more than ${MAX_POINTS} points`);
        if (verts.length < count * 3 + 3) verts = grown(verts, count * 3, verts.length * 2);
        for (let k = 0; k < 3; k++) {
          const v = Math.fround(words.next() ? words.number() : NaN);
          if (!Number.isFinite(v)) fail(`"${text.slice(at, Math.min(end, at + 40)).trim()}" is not a point of three finite numbers`);
          verts[count * 3 + k] = v;
        }
        count++;
      } else if (key === 'l') {
        let n = 0;
        while (words.next()) {
          // "l 1/3 2/4": the point, then its texture coordinate.
          let stop = words.start;
          while (stop < words.stop && text.charCodeAt(stop) !== 47) stop++;
          const v = words.number(stop), i = v < 0 ? count + v : v - 1;
          if (!Number.isInteger(v) || v === 0 || i < 0 || i >= count) fail(`index "${words.word()}" names no point (there are ${count} so far)`);
          if (total + n >= MAX_POINTS) fail(`the polylines hold more than ${MAX_POINTS} points`);
          if (ids.length <= total + n) ids = grown(ids, total + n, ids.length * 2);
          ids[total + n++] = i;
        }
        if (n < 2) fail('a polyline needs two points or more');
        total += n;
        ends.push(total);
      }
    }
    at = end + 1;
  }
  const points = new Float32Array(total * 3);
  for (let k = 0; k < total * 3; k++) points[k] = verts[ids[Math.floor(k / 3)] * 3 + (k % 3)];
  return { points, offsets: Uint32Array.from(ends) };
}
