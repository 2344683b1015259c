/** A tiny strand file for CLI tests: OBJ polylines hanging at the back of the mannequin's head (cm). */
import { writeFileSync } from 'node:fs';

/** Writes `strands` polylines of five points to `file`; `zeroLength` puts every point of a strand in one place. */
export function writeObjHair(file: string, { strands = 8, zeroLength = false } = {}): string {
  const v: string[] = [], l: string[] = [];
  for (let s = 0; s < strands; s++) {
    const ids: number[] = [];
    for (let i = 0; i < 5; i++) {
      const k = zeroLength ? 0 : i;
      v.push(`v ${(s - strands / 2) * 1.5} ${12 - k * 3} ${-3 - k}`);
      ids.push(v.length);
    }
    l.push(`l ${ids.join(' ')}`);
  }
  writeFileSync(file, [...v, ...l].join('\n') + '\n');
  return file;
}
