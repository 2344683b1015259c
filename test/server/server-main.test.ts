import { afterEach, describe, expect, it } from 'vitest';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { connect } from 'node:net';
import { get as httpsGet } from 'node:https';
import { spawnSync } from 'node:child_process';
import { WebSocket } from 'ws';
import { builtApp, get, startServer, type ServerProcess } from './server-process.ts';

const running: ServerProcess[] = [];
afterEach(async () => { await Promise.all(running.splice(0).map((s) => s.stop())); });
const start = async (args: string[] = [], env: Record<string, string> = {}) => {
  const s = await startServer(['--port', '0', '--root', builtWithPhone(), ...args], env);
  running.push(s);
  return s;
};

/** A build with the phone page: phone.html, its entry and the chunk it imports, listed in vite's manifest. */
function builtWithPhone(): string {
  const root = builtApp();
  writeFileSync(join(root, 'phone.html'), '<!doctype html><script type="module" src="/assets/phone-p1.js"></script>');
  writeFileSync(join(root, 'assets', 'phone-p1.js'), 'import "./shared-s1.js";');
  writeFileSync(join(root, 'assets', 'shared-s1.js'), 'export {};');
  mkdirSync(join(root, '.vite'));
  writeFileSync(join(root, '.vite', 'manifest.json'), JSON.stringify({
    'index.html': { file: 'assets/main-x1.js', src: 'index.html', isEntry: true, imports: ['_shared-s1.js'] },
    'phone.html': { file: 'assets/phone-p1.js', src: 'phone.html', isEntry: true, imports: ['_shared-s1.js'] },
    '_shared-s1.js': { file: 'assets/shared-s1.js' },
  }));
  return root;
}

/** The status of GET `path` over HTTPS from the phones' server (its certificate is self-signed). */
const phoneGet = (port: number, path: string) => new Promise<number>((resolve, reject) => {
  httpsGet({ host: '127.0.0.1', port, path, rejectUnauthorized: false }, (res) => { res.resume(); resolve(res.statusCode ?? 0); }).on('error', reject);
});

/** Sends `request` on a raw socket and resolves with the reply's first line, the socket still open. */
function rawUpgrade(port: number, request: string) {
  const socket = connect(port, '127.0.0.1');
  socket.on('error', () => {});
  return new Promise<{ status: string; socket: typeof socket }>((resolve, reject) => {
    let got = '';
    socket.on('data', (d) => { got += d; if (got.includes('\r\n')) resolve({ status: got.slice(0, got.indexOf('\r\n')), socket }); });
    socket.on('close', () => reject(new Error(`closed before a reply (${JSON.stringify(got)})`)));
    socket.write(request);
  });
}

describe('npm start\'s server', () => {
  it('survives a client that resets its connection after its upgrade is refused (403)', async () => {
    const s = await start();
    const { status, socket } = await rawUpgrade(s.port, [
      'GET /relay HTTP/1.1', `Host: 127.0.0.1:${s.port}`, 'Origin: https://evil.example', 'Connection: Upgrade', 'Upgrade: websocket',
      'Sec-WebSocket-Version: 13', 'Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==', '', '',
    ].join('\r\n'));
    expect(status).toBe('HTTP/1.1 403 Forbidden');
    socket.resetAndDestroy();
    await new Promise((r) => setTimeout(r, 300));
    expect(s.child.exitCode, s.output()).toBe(null);
    expect((await get(s.port, '/')).status).toBe(200);
  });
});

describe('where npm start\'s server listens', () => {
  it('keeps the app on this machine whatever HOST says, and prints where it listens', async () => {
    const s = await start([], { HOST: '0.0.0.0' });
    expect(s.url).toBe(`http://127.0.0.1:${s.port}/`);
    expect(s.output()).toMatch(/HOST=0\.0\.0\.0 is ignored/);
    // Bound to 127.0.0.1 only: another address of this machine does not reach it.
    const other = await new Promise<string>((resolve) => {
      const c = connect(s.port, '127.0.0.2');
      c.on('connect', () => { c.destroy(); resolve('connected'); });
      c.on('error', (e: NodeJS.ErrnoException) => resolve(e.code ?? e.message));
    });
    expect(other).toBe('ECONNREFUSED');
  });

  it('serves phones on the network the phone page, its files and the relay, and nothing of the editor', async () => {
    const s = await start(['--network'], { XDG_CACHE_HOME: mkdtempSync(join(tmpdir(), 'coif-cache-')) });
    const phonePort = Number(await (async () => {
      for (let i = 0; i < 500; i++) {
        const m = /port (\d+)\)?$/m.exec(s.output());
        if (m) return m[1];
        await new Promise((r) => setTimeout(r, 20));
      }
      throw new Error(`no phones' banner:\n${s.output()}`);
    })());
    for (const path of ['/phone.html', '/assets/phone-p1.js', '/assets/shared-s1.js']) expect(await phoneGet(phonePort, path), path).toBe(200);
    for (const path of ['/', '/index.html', '/assets/main-x1.js', '/.vite/manifest.json']) expect(await phoneGet(phonePort, path), path).toBe(404);
    const relay = new WebSocket(`wss://127.0.0.1:${phonePort}/relay`, { rejectUnauthorized: false });
    await new Promise((r, j) => { relay.once('open', r); relay.once('error', j); });
    relay.close();
    // The editor is still all there on this machine.
    expect((await get(s.port, '/assets/main-x1.js')).status).toBe(200);
  }, 30_000);

  it('refuses --network for a build without its manifest, naming it', () => {
    const root = builtApp();
    const run = spawnSync(process.execPath, ['--import', 'tsx', 'src/server/main.ts', '--port', '0', '--root', root, '--network'], { encoding: 'utf8', timeout: 20_000 });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain(`${join(root, '.vite', 'manifest.json')}: cannot read the build's manifest`);
    expect(run.stderr).toContain('npm run build');
  });
});
