/** A style document for CLI tests whose scalp was edited: the braid example on half the mannequin's detected hair area. */
import { readFileSync, writeFileSync } from 'node:fs';
import { createMannequin } from '../../src/core/mannequin.ts';
import { detectHairArea, hairAreaCm2 } from '../../src/core/hair-area.ts';

/** Writes the style to `file`; returns it and the edited area in cm². */
export function writeScalpedStyle(file: string): { file: string; areaCm2: number } {
  const mannequin = createMannequin();
  const detected = detectHairArea(mannequin);
  const keep = [...detected.triangles.keys()].filter((i) => i % 2 === 0);
  const area = { triangles: keep.map((i) => detected.triangles[i]), regions: keep.map((i) => detected.regions[i]) };
  const doc = JSON.parse(readFileSync('examples/braid.coif.json', 'utf8'));
  writeFileSync(file, JSON.stringify({ ...doc, scalp: { area } }));
  const areaCm2 = hairAreaCm2(mannequin, { triangles: Uint32Array.from(area.triangles), regions: Uint8Array.from(area.regions) });
  return { file, areaCm2 };
}
