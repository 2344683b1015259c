/** Runs the real `coif` command in a child process, or its main() in this one. */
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

/**
 * `coif` through main() in this process, with `env` set meanwhile: its exit
 * code and what it wrote. For refusals, where what is checked is main's answer
 * (a child costs seconds of start-up under tsx, this a few milliseconds); the
 * process around it (bin/coif.mjs) is tested through `coif` itself.
 */
async function runHere(env: Record<string, string>, args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  // Loaded here: the files that only run the child need none of the CLI's modules.
  const { main } = await import('../../src/cli/main.ts');
  const saved = Object.fromEntries(Object.keys(env).map((k) => [k, process.env[k]]));
  const out: string[] = [], err: string[] = [];
  const { stdout, stderr } = process;
  const writeOut = stdout.write, writeErr = stderr.write;
  const capture = (into: string[]) => ((chunk: string | Uint8Array, ...rest: unknown[]) => {
    into.push(typeof chunk === 'string' ? chunk : Buffer.from(chunk).toString('utf8'));
    (rest.find((r) => typeof r === 'function') as (() => void) | undefined)?.();
    return true;
  }) as typeof stdout.write;
  Object.assign(process.env, env);
  stdout.write = capture(out);
  stderr.write = capture(err);
  try {
    const code = await main(args);
    return { code, stdout: out.join(''), stderr: err.join('') };
  } finally {
    stdout.write = writeOut;
    stderr.write = writeErr;
    for (const [k, v] of Object.entries(saved)) if (v === undefined) delete process.env[k]; else process.env[k] = v;
  }
}

/** `coif` through main() in this process (see runHere), for a test's fixtures: what it wrote; a failure throws, as `coif`'s does. */
export async function coifHere(...args: string[]): Promise<{ stdout: string; stderr: string }> {
  const { code, stdout, stderr } = await runHere({}, args);
  if (code !== 0) throw new Error(`coif ${args.join(' ')} exited with ${code}:\n${stderr}`);
  return { stdout, stderr };
}

/** The exit code and stderr of a run that must fail, through main() in this process (see runHere). */
export async function failsHere(...args: string[]): Promise<{ code: number; stderr: string }> {
  return failsHereWith({}, ...args);
}

export async function failsHereWith(env: Record<string, string>, ...args: string[]): Promise<{ code: number; stderr: string }> {
  const r = await runHere(env, args);
  if (r.code === 0) throw new Error('expected the command to fail');
  return { code: r.code, stderr: r.stderr };
}
