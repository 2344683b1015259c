/**
 * The files a command writes: checked before any work (never one of the files
 * the command reads, never a folder or under a missing one) and each written
 * whole or not at all (a FIFO or a device written into), with errors that name the file.
 */
import { access, constants, stat, writeFile } from 'node:fs/promises';
import { fstatSync, type Stats } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { linkTarget, writeAtomically } from '../io/write-atomically.ts';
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
    case 'ELOOP': return 'too many levels of symbolic links';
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
 * A FIFO or a character device (/dev/null, a pipe as /dev/stdout) is written
 * into as it is: there is no file to keep whole, and a rename would replace the node.
 */
const writtenInto = (s: Stats | undefined) => !!s && (s.isFIFO() || s.isCharacterDevice());

/** Whether `file` is written into as it is: a FIFO, a character device, or this process's standard output (whatever it is). */
export const isStream = async (file: string) => writtenInto(await statOf(file).catch(() => undefined)) || isStdout(file);

/**
 * Whether `file` is this process's standard output (/dev/stdout, /dev/fd/1):
 * written through it (a socket, as Node gives its children, cannot be opened
 * by its path), and the command's summary goes to stderr, not into the file.
 */
export async function isStdout(file: string): Promise<boolean> {
  const s = await statOf(file).catch(() => undefined);
  let out;
  try { out = fstatSync(1); } catch { return false; }
  return !!s && s.dev === out.dev && s.ino === out.ino;
}

/** Why nothing is written at what `s` (links followed) describes; undefined for a regular file, none, or one written into. */
function refusal(s: Stats | undefined): string | undefined {
  if (!s || s.isFile() || writtenInto(s)) return undefined;
  if (s.isDirectory()) return reason('EISDIR', '');
  return `it is ${s.isSocket() ? 'a socket' : s.isBlockDevice() ? 'a block device' : 'not a regular file'}, not a file`;
}

/**
 * Refuses any of `outputs` that is one of `inputs` (the same file: device and
 * inode, so another spelling of the path, a symbolic or a hard link all count,
 * and the file is left as it was), is a folder, a socket or a block device, or
 * (written atomically) lies in a folder that is missing or not writable: that
 * of a symbolic link's target. Inputs that do not exist are skipped: reading them fails later.
 */
export async function checkOutputs(outputs: OutputFile[], inputs: InputFile[]): Promise<void> {
  const read = await Promise.all(inputs.map(async (i) => ({ ...i, stat: await statOf(i.file).catch(() => undefined) })));
  for (const { file, remedy = 'give -o another file' } of outputs) {
    const s = await statOf(file).catch((e: unknown) => { throw cannotWrite(file, reason(code(e), file)); });
    const same = s && read.find((i) => i.stat && i.stat.dev === s.dev && i.stat.ino === s.ino);
    if (same) throw new OutputFileError(`${file}: this is ${same.what} ${same.file}, which the command reads: ${remedy}`);
    if (await isStream(file)) continue;
    const refused = refusal(s);
    if (refused) throw cannotWrite(file, refused);
    const target = targetOf(file);
    const folder = dirname(target);
    const f = await statOf(folder).catch((e: unknown) => { throw cannotWrite(file, reason(code(e), target)); });
    if (!f) throw cannotWrite(file, reason('ENOENT', target));
    if (!f.isDirectory()) throw cannotWrite(file, `${folder} is a file, not a folder`);
    await access(folder, constants.W_OK).catch((e: unknown) => { throw cannotWrite(file, reason(code(e), target)); });
  }
}

/** `file`'s symbolic links followed, naming `file` in an error (a loop of links). */
function targetOf(file: string): string {
  try {
    return linkTarget(file);
  } catch (e) {
    throw cannotWrite(file, reason(code(e), file));
  }
}

/**
 * Writes `bytes` to `file`, naming it in any error: atomically (a temporary
 * file beside it, or beside a symbolic link's target, then a rename), or into
 * a FIFO, a character device or standard output as it is; anything else is refused.
 */
export async function writeOutput(file: string, bytes: Uint8Array | string): Promise<void> {
  const s = await statOf(file).catch(() => undefined);
  const stdout = await isStdout(file), into = stdout || writtenInto(s);
  const refused = into ? undefined : refusal(s);
  if (refused) throw cannotWrite(file, refused);
  const target = into ? file : targetOf(file);
  const write = stdout ? new Promise<void>((done, fail) => process.stdout.write(bytes, (e) => (e ? fail(e) : done())))
    : into ? writeFile(file, bytes) : writeAtomically(file, bytes);
  await write.catch((e: unknown) => { throw cannotWrite(file, reason(code(e) ?? (e as Error).message, target)); });
}
