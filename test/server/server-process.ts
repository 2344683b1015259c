/**
 * `npm start`'s server (src/server/main.ts) as a child process, as a user runs
 * it: started on free ports with a folder of its own, its banner read for the
 * addresses it prints.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { request } from 'node:http';

export interface ServerProcess {
  child: ChildProcess;
  /** The app's address as the banner prints it (http://127.0.0.1:PORT/). */
  url: string;
  port: number;
  /** Everything it wrote, stdout and stderr together. */
  output(): string;
  /** Resolves with the exit code once it has exited. */
  exited: Promise<number | null>;
  stop(): Promise<void>;
}

/** A folder that looks like a build: an index.html and a stray file. */
export function builtApp(): string {
  const root = mkdtempSync(join(tmpdir(), 'coif-server-'));
  writeFileSync(join(root, 'index.html'), '<!doctype html><title>Coif</title>');
  mkdirSync(join(root, 'assets'));
  writeFileSync(join(root, 'assets', 'main-x1.js'), 'export {};');
  return root;
}

export async function startServer(args: string[], env: Record<string, string> = {}): Promise<ServerProcess> {
  const child = spawn(process.execPath, ['--import', 'tsx', 'src/server/main.ts', ...args], {
    env: { ...process.env, ...env }, stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  child.stdout!.on('data', (d) => { out += d; });
  child.stderr!.on('data', (d) => { out += d; });
  const exited = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
  const started = await Promise.race([
    (async () => {
      for (;;) {
        const m = /Coif is running at (http:\/\/[^\s]+:(\d+)\/)/.exec(out);
        if (m) return { url: m[1], port: Number(m[2]) };
        await new Promise((r) => setTimeout(r, 20));
      }
    })(),
    exited.then((code) => { throw new Error(`the server exited (${code}) before it was running:\n${out}`); }),
    new Promise<never>((_, reject) => setTimeout(() => reject(new Error(`no banner within 20 s:\n${out}`)), 20_000)),
  ]);
  return {
    child, ...started, exited, output: () => out,
    async stop() {
      if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
      await exited;
    },
  };
}

/** GET `path` from 127.0.0.1:port with these headers: the status and body. */
export function get(port: number, path: string, headers: Record<string, string> = {}, localAddress?: string): Promise<{ status: number; body: string }> {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, headers, localAddress }, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => resolve({ status: res.statusCode ?? 0, body }));
    });
    req.on('error', reject);
    req.end();
  });
}
