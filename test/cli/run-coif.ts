/** Runs the real `coif` command in a child process. */
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';

const run = promisify(execFile);

export const coif = (...args: string[]) => run(process.execPath, ['bin/coif.mjs', ...args], { maxBuffer: 1 << 24 });

/** coif with extra environment variables. */
export const coifWith = (env: Record<string, string>, ...args: string[]) =>
  run(process.execPath, ['bin/coif.mjs', ...args], { maxBuffer: 1 << 24, env: { ...process.env, ...env } });

/** The exit code and stderr of a run that must fail. */
export async function fails(...args: string[]): Promise<{ code: number; stderr: string }> {
  return failsWith({}, ...args);
}

export async function failsWith(env: Record<string, string>, ...args: string[]): Promise<{ code: number; stderr: string }> {
  try {
    await coifWith(env, ...args);
  } catch (e) {
    const err = e as { code: number; stderr: string };
    return { code: err.code, stderr: err.stderr };
  }
  throw new Error('expected the command to fail');
}

/** The `coif: …` line a failed run ends with, checked to be its only one and to come with no stack trace. */
export function failureLine(stderr: string): string {
  const lines = stderr.trimEnd().split('\n');
  if (lines.some((l) => /^\s+at /.test(l))) throw new Error(`a stack trace on stderr:\n${stderr}`);
  const ours = lines.filter((l) => l.startsWith('coif: '));
  if (ours.length !== 1 || ours[0] !== lines.at(-1)) throw new Error(`not one "coif: …" line at the end of stderr:\n${stderr}`);
  return ours[0];
}
