/**
 * A dataset's folder: DIR/recipe.json (the checked recipe it was made with),
 * DIR/samples/<id>/ with each sample's files and its record (sample.json,
 * written last), and DIR/manifest.jsonl, every record by index, rebuilt from the
 * records at the end of each run. Several runs (the shards of a cluster) may
 * write one folder at once: each writes only its samples' folders.
 */
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { writeAtomically } from '../io/write-atomically.ts';
import type { Recipe } from '../dataset/recipe.ts';
import { sampleId } from '../dataset/sample-style.ts';
import type { SampleRecord } from './dataset-sample.ts';

export class DatasetFolderError extends Error {
  override name = 'DatasetFolderError';
}

/** The record of sample i, or null where there is none (or it cannot be read: a rerun makes it again). */
export function readRecord(out: string, index: number): SampleRecord | null {
  try {
    const r = JSON.parse(readFileSync(join(out, 'samples', sampleId(index), 'sample.json'), 'utf8')) as SampleRecord;
    return r.index === index && Array.isArray(r.files) ? r : null;
  } catch {
    return null;
  }
}

/**
 * Whether sample i is done: its record is there, its files are too at the sizes
 * it gives, and it did not fail for a reason a rerun may not meet again (a
 * groom that fails is done: it fails the same way every time).
 */
export function isDone(out: string, index: number): boolean {
  const r = readRecord(out, index);
  if (!r || r.transient) return false;
  const folder = join(out, 'samples', r.id);
  return r.files.every((f) => {
    try { return statSync(join(folder, f.name)).size === f.bytes; } catch { return false; }
  });
}

/**
 * Makes the folder, or checks it was made with the same recipe (as checked, so
 * a recipe only reformatted is the same one): samples of two recipes must not mix.
 */
export async function openDatasetFolder(out: string, recipe: Recipe): Promise<void> {
  mkdirSync(join(out, 'samples'), { recursive: true });
  const file = join(out, 'recipe.json'), text = JSON.stringify(recipe, null, 1) + '\n';
  if (!existsSync(file)) { await writeAtomically(file, text); return; }
  if (readFileSync(file, 'utf8') !== text) throw new DatasetFolderError(`${out} holds samples of another recipe (its recipe.json differs): give another folder with -o`);
}

/** Rewrites DIR/manifest.jsonl from every sample's record, by index; returns how many records it holds. */
export async function rebuildManifest(out: string): Promise<number> {
  const records: SampleRecord[] = [];
  for (const name of readdirSync(join(out, 'samples')).sort()) {
    const m = /^s(\d{6,})$/.exec(name);
    const r = m && readRecord(out, Number(m[1]));
    if (r) records.push(r);
  }
  records.sort((a, b) => a.index - b.index);
  await writeAtomically(join(out, 'manifest.jsonl'), records.map((r) => JSON.stringify(r) + '\n').join(''));
  return records.length;
}
