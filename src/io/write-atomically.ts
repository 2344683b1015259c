/**
 * Writes a file beside its place, then renames it there (Node only): a failure
 * leaves no half-written file, and an earlier one stays whole.
 */
import { rename, unlink, writeFile } from 'node:fs/promises';
import { renameSync, unlinkSync, writeFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';

const tempBeside = (file: string) => join(dirname(file), `.${basename(file)}.${process.pid}.tmp`);

export async function writeAtomically(file: string, bytes: Uint8Array | string, mode?: number): Promise<void> {
  const tmp = tempBeside(file);
  try {
    await writeFile(tmp, bytes, { mode });
    await rename(tmp, file);
  } catch (e) {
    await unlink(tmp).catch(() => undefined);
    throw e;
  }
}

export function writeAtomicallySync(file: string, bytes: Uint8Array | string, mode?: number): void {
  const tmp = tempBeside(file);
  try {
    writeFileSync(tmp, bytes, { mode });
    renameSync(tmp, file);
  } catch (e) {
    try { unlinkSync(tmp); } catch { /* it was never made */ }
    throw e;
  }
}
