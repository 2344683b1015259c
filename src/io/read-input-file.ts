/**
 * Reads a file a user gave or a document names, whole (Node only): a regular
 * file of at most `maxBytes`, or an error from `fail` saying why not. A FIFO
 * would block forever and /dev/zero never ends, so anything but a regular file
 * is refused before a byte is read; the file is opened without blocking so
 * that even a FIFO with no writer gets its answer at once.
 */
import { constants, open, type FileHandle } from 'node:fs/promises';

export async function readInputFile(file: string, maxBytes: number, fail: (reason: string) => Error): Promise<Uint8Array> {
  let handle: FileHandle;
  try {
    handle = await open(file, constants.O_RDONLY | (constants.O_NONBLOCK ?? 0));
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    throw fail(code === 'ENOENT' ? 'file not found' : code === 'EACCES' ? 'permission denied' : (e as Error).message);
  }
  try {
    const stat = await handle.stat();
    if (stat.isDirectory()) throw fail('is a directory, not a file');
    if (!stat.isFile()) throw fail(`is not a regular file (it is ${stat.isFIFO() ? 'a FIFO' : stat.isSocket() ? 'a socket' : 'a device'})`);
    if (stat.size > maxBytes) throw fail(`is ${stat.size} bytes, more than the ${maxBytes} this reads`);
    // Exactly the size stat gave: a file that grows meanwhile is read as it was.
    const bytes = new Uint8Array(stat.size);
    let at = 0;
    while (at < bytes.length) {
      const { bytesRead } = await handle.read(bytes, at, bytes.length - at, at);
      if (bytesRead === 0) break;
      at += bytesRead;
    }
    return bytes.subarray(0, at);
  } finally {
    await handle.close();
  }
}
