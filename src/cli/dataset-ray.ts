/**
 * `coif dataset --ray`: the samples go to python/coif_ray, which runs them on a
 * Ray cluster: one worker a CPU, each keeping a `coif dataset … --stdin-shards`
 * on its node and giving it shards. Its progress lines are relayed; its
 * failure becomes this command's.
 */
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { delimiter, join } from 'node:path';
import { createInterface } from 'node:readline';
import { fileURLToPath } from 'node:url';

export interface RayRun {
  /** The recipe's absolute path, which every node can read. */
  recipe: string;
  /** The dataset's absolute folder, on a filesystem every node shares. */
  out: string;
  start: number;
  count: number;
  /** The head's host:port, or 'auto'. */
  address: string;
  /** The argv prefix that runs coif on a node, e.g. [process.execPath, '/abs/bin/coif.mjs']. */
  coif: string[];
  progress: (line: string) => void;
}

const REPO = fileURLToPath(new URL('../../', import.meta.url));
/** Characters of coif_ray's stderr kept for the message of a failure with no `coif-ray:` line. */
const STDERR_TAIL = 4000;

/** The Python that runs coif_ray: COIF_RAY_PYTHON, else the repository's .venv-ray. */
export function findRayPython(env: NodeJS.ProcessEnv = process.env, repo = REPO): string {
  if (env.COIF_RAY_PYTHON) return env.COIF_RAY_PYTHON;
  const venv = join(repo, '.venv-ray', 'bin', 'python');
  if (existsSync(venv)) return venv;
  throw new Error('no Python with Ray for --ray: run npm run setup:ray (it makes .venv-ray), or set COIF_RAY_PYTHON to a Python that has ray');
}

/** Ctrl+C stopped a run on the cluster: its tasks were cancelled, and the samples made are kept. */
export class RayStopped extends Error {
  override name = 'RayStopped';
}

/**
 * Runs the samples on the cluster; throws with coif_ray's reason when they
 * could not all be run, or RayStopped after Ctrl+C (which coif_ray gets too:
 * it cancels the tasks, then exits).
 */
export async function runOnRay(run: RayRun): Promise<void> {
  const python = findRayPython();
  const args = ['-m', 'coif_ray', '--address', run.address, '--recipe', run.recipe, '--out', run.out,
    '--start', String(run.start), '--count', String(run.count), '--', ...run.coif];
  // This checkout's coif_ray comes first, whatever copy the Python has installed; it ships itself to the nodes.
  const path = [join(REPO, 'python'), process.env.PYTHONPATH].filter(Boolean).join(delimiter);
  const child = spawn(python, args, { stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, PYTHONPATH: path } });
  let stderr = '';
  child.stderr.setEncoding('utf8').on('data', (s: string) => { stderr = (stderr + s).slice(-STDERR_TAIL); });
  createInterface({ input: child.stdout }).on('line', (line) => run.progress(line));
  // Ctrl+C reaches coif_ray from the terminal too; a SIGINT sent to this process alone is passed on.
  const onInt = () => { child.kill('SIGINT'); };
  process.on('SIGINT', onInt);
  const code = await new Promise<number | string>((done, fail) => {
    child.once('error', (e: NodeJS.ErrnoException) => fail(new Error(`cannot run ${python} for --ray (${e.code ?? e.message})${process.env.COIF_RAY_PYTHON ? ' (COIF_RAY_PYTHON)' : ''}: npm run setup:ray makes .venv-ray`)));
    child.once('close', (c, signal) => done(c ?? signal ?? 'unknown'));
  }).finally(() => process.off('SIGINT', onInt));
  if (code === 0) return;
  if (code === 130) throw new RayStopped('stopped: the tasks on the cluster are cancelled; run the same command again to resume');
  const lines = stderr.trimEnd().split('\n');
  const ours = lines.filter((l) => l.startsWith('coif-ray: ')).at(-1);
  const reason = ours?.slice('coif-ray: '.length) ?? `${python} -m coif_ray ended with ${typeof code === 'number' ? `exit code ${code}` : code}: ${lines.at(-1) || '(no message)'}`;
  throw new Error(`on Ray: ${reason}`);
}
