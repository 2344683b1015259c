/**
 * Writes a file beside its place, then renames it there (Node only): a failure
 * leaves no half-written file, and an earlier one stays whole. A symbolic link
 * is followed, so the link stays a link and its target gets the file.
 */
import { rename, unlink, writeFile } from 'node:fs/promises';
import { closeSync, lstatSync, openSync, readlinkSync, renameSync, unlinkSync, writeFileSync, writeSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';

/** Links followed before giving up, as the kernel does (ELOOP). */
const MAX_LINKS = 40;

/** The path `file` names once its symbolic links are followed: `file` itself if it is none; the target may not exist yet. */
export function linkTarget(file: string): string {
  for (let i = 0; i <= MAX_LINKS; i++) {
    let isLink;
    try {
      isLink = lstatSync(file).isSymbolicLink();
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code === 'ENOENT') return file;
      throw e;
    }
    if (!isLink) return file;
    file = resolve(dirname(file), readlinkSync(file));
  }
  throw Object.assign(new Error(`${file}: too many levels of symbolic links`), { code: 'ELOOP' });
}

const tempBeside = (file: string) => join(dirname(file), `.${basename(file)}.${process.pid}.tmp`);

export async function writeAtomically(file: string, bytes: Uint8Array | string, mode?: number): Promise<void> {
  const target = linkTarget(file), tmp = tempBeside(target);
  try {
    await writeFile(tmp, bytes, { mode });
    await rename(tmp, target);
  } catch (e) {
    await unlink(tmp).catch(() => undefined);
    throw e;
  }
}

export function writeAtomicallySync(file: string, bytes: Uint8Array | string, mode?: number): void {
  const target = linkTarget(file), tmp = tempBeside(target);
  try {
    writeFileSync(tmp, bytes, { mode });
    renameSync(tmp, target);
  } catch (e) {
    try { unlinkSync(tmp); } catch { /* it was never made */ }
    throw e;
  }
}

/** Where a streamed file's bytes go: `bytes` written at byte `at`, before the call returns. */
export interface PositionedSink {
  write(bytes: Uint8Array, at: number): void;
}

/**
 * As writeAtomicallySync for a file too large to hold at once: `write` streams
 * it into the temporary file through the sink, and the file is renamed into
 * place when `write` returns. One that throws leaves no file, and an earlier one stays whole.
 */
export function writeAtomicallyStreamed(file: string, write: (sink: PositionedSink) => void): void {
  const target = linkTarget(file), tmp = tempBeside(target);
  const fd = openSync(tmp, 'w');
  let open = true;
  try {
    write({ write: (bytes, at) => { for (let done = 0; done < bytes.length;) done += writeSync(fd, bytes, done, bytes.length - done, at + done); } });
    closeSync(fd);
    open = false;
    renameSync(tmp, target);
  } catch (e) {
    if (open) closeSync(fd);
    try { unlinkSync(tmp); } catch { /* it was never made */ }
    throw e;
  }
}
