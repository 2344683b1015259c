import { afterEach, describe, expect, it } from 'vitest';
import { createServer, type Server } from 'node:http';
import { connect, type AddressInfo, type Socket } from 'node:net';
import { createStaticServer, staticFiles } from '../../src/server/static-server.ts';
import { MAX_CONNECTIONS_PER_ADDRESS } from '../../src/server/connection-cap.ts';
import { builtApp, get } from './server-process.ts';

const servers: Server[] = [];
const sockets: Socket[] = [];
afterEach(async () => {
  for (const s of sockets.splice(0)) s.destroy();
  await Promise.all(servers.splice(0).map((s) => { s.closeAllConnections(); return new Promise((r) => s.close(r)); }));
});
async function serve(server: Server): Promise<number> {
  servers.push(server);
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  return (server.address() as AddressInfo).port;
}

describe('the static server', () => {
  it('answers only for this machine\'s addresses and localhost, not a name pointed at it (DNS rebinding)', async () => {
    const port = await serve(createStaticServer(builtApp()));
    expect((await get(port, '/')).status).toBe(200);
    expect((await get(port, '/', { Host: `localhost:${port}` })).status).toBe(200);
    expect((await get(port, '/', { Host: `[::1]:${port}` })).status).toBe(200);
    const rebound = await get(port, '/', { Host: `evil.example:${port}` });
    expect(rebound.status).toBe(403);
    expect(rebound.body).not.toContain('Coif');
  });

  it('serves only the files it is given, where given', async () => {
    const port = await serve(createServer(staticFiles(builtApp(), new Set(['/assets/main-x1.js']))));
    expect((await get(port, '/assets/main-x1.js')).status).toBe(200);
    expect((await get(port, '/index.html')).status).toBe(404);
    expect((await get(port, '/')).status).toBe(404);
  });

  it('serves the app cross-origin isolated (COOP and COEP), so its workers may share memory', async () => {
    const port = await serve(createStaticServer(builtApp()));
    for (const path of ['/', '/index.html', '/assets/main-x1.js']) {
      const res = await fetch(`http://127.0.0.1:${port}${path}`);
      expect(res.status).toBe(200);
      expect(res.headers.get('cross-origin-opener-policy')).toBe('same-origin');
      expect(res.headers.get('cross-origin-embedder-policy')).toBe('require-corp');
    }
  });

  it('closes connections from one address over its cap, and others still get through', async () => {
    const port = await serve(createStaticServer(builtApp()));
    /** A connection from `from`, and whether the server closed it within a moment. */
    const opened = async (from: string) => {
      const s = connect({ port, host: '127.0.0.1', localAddress: from });
      sockets.push(s);
      s.on('error', () => {});
      const closed = new Promise<boolean>((r) => { s.once('close', () => r(true)); setTimeout(() => r(false), 300); });
      await new Promise((r) => s.once('connect', r));
      return closed;
    };
    const kept = await Promise.all(Array.from({ length: MAX_CONNECTIONS_PER_ADDRESS }, () => opened('127.0.0.3')));
    expect(kept.every((c) => !c)).toBe(true);
    expect(await opened('127.0.0.3')).toBe(true);
    expect((await get(port, '/', {}, '127.0.0.4')).status).toBe(200);
  });
});
