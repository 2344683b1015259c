/**
 * Run as `node --import tsx test/io/measure-read.ts KIND FILE` (KIND: strands,
 * head or style): reads FILE the way Coif does and prints one JSON line: the
 * milliseconds of CPU the reader took, the bytes of resident memory it added at its
 * peak, and the error it threw (name and message), if any. A child process of
 * its own, so that the peak is this reader's alone. The time is the process's
 * CPU time, not the wall clock: the test suite runs beside other work on few cores.
 */
import { readFileSync } from 'node:fs';
import { measureLandmarks } from '../../src/core/head-frame.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { readStrandFile } from '../../src/io/hair-import.ts';
import { readHeadFile } from '../../src/io/head-file.ts';
import { parseStyleDocument } from '../../src/style/read-style.ts';

const [kind, file] = process.argv.slice(2);
const reference = measureLandmarks(createMannequin().positions);
const bytes = new Uint8Array(readFileSync(file));
const read: Record<string, () => unknown> = {
  strands: () => readStrandFile(file, bytes),
  head: () => readHeadFile(file, bytes, reference),
  style: () => parseStyleDocument(new TextDecoder().decode(bytes), file),
};
const before = process.memoryUsage().rss;
const start = process.cpuUsage();
let error: { name: string; message: string } | undefined;
try {
  await read[kind]();
} catch (e) {
  error = { name: (e as Error).name, message: (e as Error).message };
}
const used = process.cpuUsage(start);
const ms = (used.user + used.system) / 1000;
console.log(JSON.stringify({ ms, added: process.resourceUsage().maxRSS * 1024 - before, error }));
