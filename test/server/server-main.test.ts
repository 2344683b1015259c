import { afterEach, describe, expect, it } from 'vitest';
import { connect } from 'node:net';
import { builtApp, get, startServer, type ServerProcess } from './server-process.ts';

const running: ServerProcess[] = [];
afterEach(async () => { await Promise.all(running.splice(0).map((s) => s.stop())); });
const start = async (args: string[] = [], env: Record<string, string> = {}) => {
  const s = await startServer(['--port', '0', '--root', builtApp(), ...args], env);
  running.push(s);
  return s;
};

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
