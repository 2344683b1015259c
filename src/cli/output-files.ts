/**
 * The files a command writes: checked before any work (never one of the files
 * the command reads, never a folder or under a missing one) and each written
 * whole or not at all, with errors that name the file.
 */
import { access, constants, stat } from 'node:fs/promises';
import { dirname, resolve } from 'node:path';
import { writeAtomically } from '../io/write-atomically.ts';
import type { StyleDocument } from '../style/style-document.ts';

export class OutputFileError extends Error {
  override name = 'OutputFileError';
}

/** A file the command reads, and what it is ("the style"). */
export interface InputFile { file: string; what: string }
/** A file the command writes, and what the user can do when it is refused (default: give -o another file). */
export interface OutputFile { file: string; remedy?: string }

/** Why `file` cannot be written, from the error code of the attempt (or of the check before it). */
function reason(code: string | undefined, file: string): string {
  const folder = dirname(file);
  switch (code) {
    case 'EISDIR': return 'it is a folder';
    case 'ENOENT': return `the folder ${folder} does not exist`;
    case 'ENOTDIR': return `a part of ${folder} is a file, not a folder`;
    case 'EACCES': case 'EPERM': return `permission denied in ${folder}`;
    case 'EROFS': return `${folder} is on a read-only file system`;
    case 'ENOSPC': return 'no space left on the disk';
    default: return code ?? 'unknown error';
  }
}

/** The style document `file` and the files it names (paths relative to it), as a command's inputs. */
export function styleInputs(file: string, doc: StyleDocument): InputFile[] {
  const named = (f: string | undefined, what: string) => (f ? [{ file: resolve(dirname(file), f), what }] : []);
  return [
    { file, what: 'the style' }, ...named(doc.head.file, 'the head the style names'),
    ...named(doc.hair?.file, 'the strand file'), ...named(doc.hair?.madeOn, 'the head the strands were made on'),
  ];
}

const cannotWrite = (file: string, why: string) => new OutputFileError(`${file}: cannot write it: ${why}`);
const code = (e: unknown) => (e as NodeJS.ErrnoException).code;
const statOf = (file: string) => stat(file).catch((e: unknown) => { if (code(e) === 'ENOENT') return undefined; throw e; });

/**
 * Refuses any of `outputs` that is one of `inputs` (the same file: device and
 * inode, so another spelling of the path, a symbolic or a hard link all count,
 * and the file is left as it was), is a folder, or lies in a folder that is
 * missing or not writable. Inputs that do not exist are skipped: reading them fails later.
 */
export async function checkOutputs(outputs: OutputFile[], inputs: InputFile[]): Promise<void> {
  const read = await Promise.all(inputs.map(async (i) => ({ ...i, stat: await statOf(i.file).catch(() => undefined) })));
  for (const { file, remedy = 'give -o another file' } of outputs) {
    const s = await statOf(file).catch((e: unknown) => { throw cannotWrite(file, reason(code(e), file)); });
    if (s?.isDirectory()) throw cannotWrite(file, reason('EISDIR', file));
    const same = s && read.find((i) => i.stat && i.stat.dev === s.dev && i.stat.ino === s.ino);
    if (same) throw new OutputFileError(`${file}: this is ${same.what} ${same.file}, which the command reads: ${remedy}`);
    const folder = dirname(file);
    const f = await statOf(folder).catch((e: unknown) => { throw cannotWrite(file, reason(code(e), file)); });
    if (!f) throw cannotWrite(file, reason('ENOENT', file));
    if (!f.isDirectory()) throw cannotWrite(file, `${folder} is a file, not a folder`);
    await access(folder, constants.W_OK).catch((e: unknown) => { throw cannotWrite(file, reason(code(e), file)); });
  }
}

/** Writes `bytes` to `file` atomically (a temporary file beside it, then a rename), naming it in any error. */
export async function writeOutput(file: string, bytes: Uint8Array | string): Promise<void> {
  await writeAtomically(file, bytes).catch((e: unknown) => { throw cannotWrite(file, reason(code(e) ?? (e as Error).message, file)); });
}
