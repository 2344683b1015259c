/**
 * `coif dataset`: makes samples K .. K+N-1 of a recipe into a folder, over a
 * pool of worker processes (one per core by default, each with its own
 * headless Chromium where the recipe asks for renders), or over a Ray cluster.
 * Samples already complete are skipped, so a run stopped by Ctrl+C, a crash or
 * a killed worker resumes where it stopped and ends with the same files.
 */
import { parseArgs } from 'node:util';
import { fork, type ChildProcess } from 'node:child_process';
import { availableParallelism } from 'node:os';
import { resolve } from 'node:path';
import { createInterface } from 'node:readline';
import { fileURLToPath } from 'node:url';
import { MAX_RECIPE_BYTES, parseRecipe, RecipeError, type Recipe } from '../dataset/recipe.ts';
import { readInputFile } from '../io/read-input-file.ts';
import { UsageError } from './usage-error.ts';
import { loadHead } from './load-head.ts';
import { SampleMaker, type SampleRecord, type SampleRenderer } from './dataset-sample.ts';
import { isDone, openDatasetFolder, readRecord, rebuildManifest } from './dataset-manifest.ts';
import { ProgressBar } from './progress-bar.ts';
import { requireChromium } from './find-chromium.ts';
import { openRenderPage, RenderError } from './render-page-host.ts';

export const DATASET_USAGE = `usage: coif dataset RECIPE.coif-recipe.json -o DIR --count N [--start K] [--workers W] [--ray ADDRESS] [--json]
  -o, --out DIR   the dataset's folder: DIR/samples/<id>/ per sample, DIR/manifest.jsonl (one record per sample)
  --count N       how many samples to make
  --start K       the first sample's index (default 0): sample i is the same whatever else is made
  --workers W     worker processes (default: one per core, ${availableParallelism()} here), each with its own Chromium for renders
  --ray ADDRESS   run on a Ray cluster (ADDRESS host:port, or auto) instead: one worker a CPU, each keeping
                  a coif dataset on its node and giving it shards of samples; DIR must be a folder every node sees
  --json          print one JSON object at the end
  A rerun with the same recipe and folder skips the samples already complete; Ctrl+C stops cleanly.`;

const MAX_COUNT = 10_000_000;

function integer(v: string | undefined, name: string, min: number, max: number, fallback?: number): number {
  if (v === undefined) {
    if (fallback === undefined) throw new UsageError(`--${name} is needed`);
    return fallback;
  }
  const n = Number(v);
  if (!/^\d+$/.test(v) || !Number.isInteger(n) || n < min || n > max) throw new UsageError(`--${name} must be a whole number from ${min} to ${max} (got "${v}")`);
  return n;
}

/** The checked recipe in `file`. */
async function loadRecipe(file: string): Promise<Recipe> {
  const text = new TextDecoder().decode(await readInputFile(file, MAX_RECIPE_BYTES, (reason) => new RecipeError('', `${file}: ${reason}`)));
  return parseRecipe(text, file);
}

/** Returns the exit code: 0, or 130 when Ctrl+C stopped the run (its samples so far are kept). */
export async function datasetCommand(argv: string[], print: (line: string) => void, progress: (text: string) => void): Promise<number> {
  let values, positionals;
  try {
    ({ values, positionals } = parseArgs({
      args: argv,
      options: {
        out: { type: 'string', short: 'o' }, count: { type: 'string' }, start: { type: 'string' }, workers: { type: 'string' },
        ray: { type: 'string' }, json: { type: 'boolean' }, help: { type: 'boolean', short: 'h' }, serve: { type: 'boolean' }, 'stdin-shards': { type: 'boolean' },
      },
      strict: true, allowPositionals: true,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) { print(DATASET_USAGE); return 0; }
  if (positionals.length !== 1) throw new UsageError(`give one recipe (got ${positionals.length})`);
  if (!values.out) throw new UsageError('give the dataset\'s folder with -o');
  const recipeFile = resolve(positionals[0]), out = resolve(values.out);
  if (values.serve) { await serveSamples(recipeFile, out); return 0; }
  if (values['stdin-shards']) { await serveShards(positionals[0], recipeFile, out, print); return 0; }
  const count = integer(values.count, 'count', 1, MAX_COUNT);
  const start = integer(values.start, 'start', 0, MAX_COUNT, 0);
  const workers = integer(values.workers, 'workers', 1, 256, availableParallelism());
  if (values.ray !== undefined && values.workers !== undefined) throw new UsageError('--ray and --workers: the cluster gives the workers (one task per core); give one');

  const recipe = await checkedRun(positionals[0], out);

  const t0 = performance.now();
  const indices = Array.from({ length: count }, (_, i) => start + i);
  const todo = indices.filter((i) => !isDone(out, i));
  let stopped = false;
  if (values.ray !== undefined && todo.length) {
    // Loaded only for a cluster run: it starts Python.
    const { runOnRay, RayStopped } = await import('./dataset-ray.ts');
    try {
      await runOnRay({ recipe: recipeFile, out, start, count, address: values.ray, coif: [process.execPath, COIF_BIN], progress: (line) => progress(`${line}\n`) });
    } catch (e) {
      if (!(e instanceof RayStopped)) throw e;
      stopped = true;
    }
  } else if (todo.length) {
    const bar = new ProgressBar(count, 'samples', progress, process.stderr.isTTY === true);
    let made = 0;
    bar.update(count - todo.length, 0);
    stopped = await runPool(recipe, recipeFile, out, todo, Math.min(workers, todo.length), () => bar.update(count - todo.length + ++made, made));
    bar.finish();
  }
  const records = await rebuildManifest(out);
  const asked = indices.map((i) => ({ i, done: isDone(out, i) }));
  const failed = asked.filter((a) => a.done).map((a) => readFailure(out, a.i)).filter((e): e is string => e !== null);
  const missing = asked.filter((a) => !a.done).length;
  const ms = performance.now() - t0, made = todo.length - missing;
  const summary = { out, start, count, made, skipped: count - todo.length, failed: failed.length, missing, records, ms: Math.round(ms), perMinute: Math.round(made / (ms / 60_000) * 10) / 10 };
  if (values.json) print(JSON.stringify(summary));
  else {
    print(`${stopped ? 'stopped' : 'made'} ${made} of ${count} samples in ${(ms / 1000).toFixed(1)} s (${summary.perMinute} per minute)${summary.skipped ? `, ${summary.skipped} already complete` : ''}${failed.length ? `, ${failed.length} failed (reasons in the manifest; first: ${failed[0]})` : ''}; manifest ${out}/manifest.jsonl`);
    if (missing) print(`${missing} samples are not complete: run the same command again to make them`);
  }
  if (stopped) return 130;
  if (missing) throw new Error(`${missing} of ${count} samples could not be made (see the manifest's transient errors); a rerun makes them`);
  return 0;
}

const readFailure = (out: string, index: number) => readRecord(out, index)?.error ?? null;

/** The recipe, once everything that can be refused is refused, before any sample is made. */
async function checkedRun(recipeArg: string, out: string): Promise<Recipe> {
  const recipe = await loadRecipe(recipeArg);
  for (const h of new Set(recipe.heads.map((e) => e.head))) if (h !== 'mannequin') await loadHead(resolve(recipeArg, '..', h));
  if (recipe.outputs.includes('render')) requireChromium(process.env, undefined, (message) => new RenderError(message));
  await openDatasetFolder(out, recipe);
  return recipe;
}

/**
 * `coif dataset … --stdin-shards`, how coif_ray keeps one coif a CPU between
 * shards (its start, and Chromium's, paid once): reads shards from stdin, a
 * line `FIRST COUNT` each, makes the samples of each not yet complete, and
 * answers each with a line `{"first":…,"count":…}` on stdout. A sample that
 * could not be made fails the command (exit 1), as a shard run with --start
 * does. A line `manifest` rebuilds the manifest (one worker does, at the end)
 * and is answered `{"manifest":RECORDS}`.
 */
async function serveShards(recipeArg: string, recipeFile: string, out: string, print: (line: string) => void): Promise<void> {
  const recipe = await checkedRun(recipeArg, out);
  const host = recipe.outputs.includes('render') ? await openRenderPage(requireChromium(process.env, undefined, (message) => new RenderError(message))) : undefined;
  try {
    const maker = new SampleMaker(recipe, recipeFile, out, host?.render);
    for await (const line of createInterface({ input: process.stdin, crlfDelay: Infinity })) {
      if (line.trim() === 'manifest') { print(JSON.stringify({ manifest: await rebuildManifest(out) })); continue; }
      const m = /^(\d+) (\d+)$/.exec(line.trim());
      if (!m) throw new UsageError(`--stdin-shards reads lines "FIRST COUNT" or "manifest" (got ${JSON.stringify(line.slice(0, 80))})`);
      const first = Number(m[1]), count = Number(m[2]);
      for (let i = first; i < first + count; i++) if (!isDone(out, i)) await maker.make(i);
      const missing = Array.from({ length: count }, (_, k) => first + k).filter((i) => !isDone(out, i)).length;
      if (missing) throw new Error(`${missing} of the ${count} samples from ${first} could not be made (see the manifest's transient errors); a rerun makes them`);
      print(JSON.stringify({ first, count }));
    }
  } finally {
    await host?.close();
  }
}

/** The coif command, as a worker process or a cluster node runs it. */
const COIF_BIN = fileURLToPath(new URL('../../bin/coif.mjs', import.meta.url));

/** A worker's answer to a sample. */
type WorkerMessage = { ready: true } | { record: SampleRecord } | { failed: string };

/**
 * Makes `todo` over `workers` processes (or in this one, for one worker): each
 * takes the next index when it is free. A worker that dies has its sample
 * given to a new one, once; Ctrl+C stops them all (the samples they were making
 * are left incomplete, to be made by a rerun). Returns whether it was stopped.
 */
async function runPool(recipe: Recipe, recipeFile: string, out: string, todo: number[], workers: number, onDone: () => void): Promise<boolean> {
  const queue = [...todo], retried = new Set<number>();
  let stopped = false;
  if (workers === 1 && !recipe.outputs.includes('render')) {
    const onInt = () => { stopped = true; };
    process.once('SIGINT', onInt);
    try {
      const maker = new SampleMaker(recipe, recipeFile, out);
      for (const i of queue) {
        if (stopped) break;
        await maker.make(i);
        onDone();
      }
    } finally {
      process.off('SIGINT', onInt);
    }
    return stopped;
  }
  const children = new Set<ChildProcess>();
  return new Promise<boolean>((done, fail) => {
    let running = 0, settled = false;
    const settle = (error?: Error) => {
      if (settled) return;
      settled = true;
      process.off('SIGINT', onInt);
      if (error) { for (const c of children) c.kill('SIGTERM'); fail(error); } else done(stopped);
    };
    const onInt = () => {
      stopped = true;
      queue.length = 0;
      for (const c of children) c.kill('SIGTERM');
    };
    process.on('SIGINT', onInt);
    const spawn = () => {
      running++;
      const child = fork(COIF_BIN, ['dataset', recipeFile, '-o', out, '--serve'], { stdio: ['ignore', 'ignore', 'inherit', 'ipc'] });
      children.add(child);
      let current: number | null = null, failure: string | null = null;
      child.on('message', (m: WorkerMessage) => {
        if ('failed' in m) { failure = m.failed; return; }
        if ('record' in m) onDone();
        current = queue.shift() ?? null;
        child.send(current === null ? { stop: true } : { index: current });
      });
      child.on('exit', () => {
        children.delete(child);
        running--;
        // A worker that could not start (no Chromium, say) fails the run: the others would fail the same way.
        if (failure && !stopped) { settle(new Error(`a worker failed: ${failure}`)); return; }
        if (current !== null && !stopped) {
          // It died making a sample: a new worker makes it again, once; twice, and it is left for a rerun.
          if (!retried.has(current)) { retried.add(current); queue.unshift(current); }
          if (queue.length) spawn();
        }
        if (running === 0) settle();
      });
    };
    for (let w = 0; w < workers; w++) spawn();
  });
}

/** A pool worker (`coif dataset … --serve`, started by runPool): makes the samples its parent sends, one at a time. */
async function serveSamples(recipeFile: string, out: string): Promise<void> {
  const send = (m: WorkerMessage) => new Promise<void>((ok) => process.send!(m, () => ok()));
  if (!process.send) throw new UsageError('--serve is how a dataset run starts its workers; it is not for use by hand');
  let host: Awaited<ReturnType<typeof openRenderPage>> | undefined;
  try {
    const recipe = await loadRecipe(recipeFile);
    let render: SampleRenderer | undefined;
    if (recipe.outputs.includes('render')) {
      host = await openRenderPage(requireChromium(process.env, undefined, (message) => new RenderError(message)));
      render = host.render;
    }
    const maker = new SampleMaker(recipe, recipeFile, out, render);
    await new Promise<void>((finished) => {
      let busy = Promise.resolve();
      process.on('message', (m: { index?: number; stop?: boolean }) => {
        busy = busy.then(async () => {
          if (m.stop) { finished(); return; }
          await send({ record: await maker.make(m.index!) });
        });
      });
      process.on('disconnect', () => finished());
      void send({ ready: true }).then(() => undefined);
    });
  } catch (e) {
    await send({ failed: (e as Error).message });
    throw e;
  } finally {
    await host?.close();
    process.disconnect?.();
  }
}
