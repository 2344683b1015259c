/**
 * A Ray cluster of a few nodes on this machine, for the --ray tests and bench:
 * the Python with Ray (made by `npm run setup:ray` where it is missing), nodes
 * started with `ray start` in a temporary folder, and stopped by process id
 * (every process whose command line names that folder, and their children),
 * so a cluster someone else runs on this machine is left alone, as
 * `ray stop` would not. Its workers run at the priority of everything else
 * here (Ray's default is nice 15, which on this shared machine would leave
 * the Ray runs the CPU that others leave, and compare them unfairly with the
 * local pool).
 */
import { execFile, execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { findRayPython } from '../../src/cli/dataset-ray.ts';

const run = promisify(execFile);

/** The Python with Ray that --ray runs: COIF_RAY_PYTHON or .venv-ray, made here when it is missing or has no Ray. */
export function rayPython(): string {
  const python = (() => { try { return findRayPython(); } catch { return null; } })();
  if (python) {
    try {
      execFileSync(python, ['-c', 'import ray'], { stdio: 'ignore' });
      return python;
    } catch {
      if (process.env.COIF_RAY_PYTHON) throw new Error(`COIF_RAY_PYTHON (${python}) has no ray: pip install ray==2.60.0 in it`);
    }
  }
  console.log('notice: no .venv-ray with Ray; making it (npm run setup:ray), once');
  execFileSync('npm', ['run', '-s', 'setup:ray'], { stdio: 'inherit' });
  return findRayPython();
}

/** A port nothing listens on now. */
export async function freePort(): Promise<number> {
  const server = createServer();
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  const port = (server.address() as { port: number }).port;
  await new Promise((done) => server.close(done));
  return port;
}

export interface RayCluster {
  /** host:port of the head. */
  address: string;
  /** Starts one more node of `cpus` CPUs. */
  addNode(cpus?: number): Promise<void>;
  /** The ids of its processes now. */
  pids(): Promise<number[]>;
  /** Stops every process of the cluster and removes its folder. */
  stop(): Promise<void>;
}

/** Starts `nodes` Ray nodes of `cpus` CPUs each on 127.0.0.1; the first is the head. */
export async function startRayCluster(python: string, nodes: number, cpus = 1): Promise<RayCluster> {
  const temp = mkdtempSync(join(tmpdir(), 'coif-ray-'));
  const port = await freePort();
  const address = `127.0.0.1:${port}`;
  // Each node as small as Ray allows: this machine is shared.
  const common = ['--num-gpus=0', '--node-ip-address=127.0.0.1', '--object-store-memory=80000000', '--disable-usage-stats'];
  const ray = (args: string[], n: number) => run(python, ['-m', 'ray.scripts.scripts', 'start', ...args, `--num-cpus=${n}`, ...common], { env: { ...process.env, RAY_USAGE_STATS_ENABLED: '0', RAY_worker_niceness: '0' } });
  const cluster: RayCluster = { address, addNode: async (n = cpus) => { await ray([`--address=${address}`], n); }, pids: () => clusterProcesses(temp), stop: () => stopCluster(temp) };
  try {
    await ray(['--head', `--port=${port}`, `--temp-dir=${temp}`, '--include-dashboard=false'], cpus);
    for (let n = 1; n < nodes; n++) await cluster.addNode();
  } catch (e) {
    await cluster.stop();
    throw e;
  }
  return cluster;
}

/** The processes now running: id, parent id, command line. */
export async function processes(): Promise<{ pid: number; ppid: number; args: string }[]> {
  const { stdout } = await run('ps', ['-eo', 'pid=,ppid=,args='], { maxBuffer: 1 << 24 });
  return stdout.split('\n').map((l) => /^\s*(\d+)\s+(\d+)\s+(.*)$/.exec(l)).filter((m) => m !== null)
    .map((m) => ({ pid: Number(m[1]), ppid: Number(m[2]), args: m[3] }));
}

/** The cluster's processes: those that name its folder, and their descendants. */
async function clusterProcesses(temp: string): Promise<number[]> {
  const all = await processes();
  const ours = new Set(all.filter((p) => p.args.includes(temp) && p.pid !== process.pid).map((p) => p.pid));
  for (let grew = true; grew;) {
    grew = false;
    for (const p of all) if (!ours.has(p.pid) && ours.has(p.ppid)) { ours.add(p.pid); grew = true; }
  }
  return [...ours];
}

const signal = (pid: number, sig: NodeJS.Signals) => { try { process.kill(pid, sig); } catch { /* gone already */ } };

async function stopCluster(temp: string): Promise<void> {
  const pids = await clusterProcesses(temp);
  for (const pid of pids) signal(pid, 'SIGTERM');
  for (let t = 0; t < 20 && (await clusterProcesses(temp)).length; t++) await new Promise((r) => setTimeout(r, 100));
  for (const pid of await clusterProcesses(temp)) signal(pid, 'SIGKILL');
  rmSync(temp, { recursive: true, force: true });
}
