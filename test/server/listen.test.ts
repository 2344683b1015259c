import { describe, expect, it } from 'vitest';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { listen } from '../../src/server/listen.ts';
import { get } from './server-process.ts';

describe('listening', () => {
  it('fails the start when the port is taken, naming it', async () => {
    const taken = createServer();
    await new Promise<void>((r) => taken.listen(0, '127.0.0.1', r));
    const port = (taken.address() as AddressInfo).port;
    await expect(listen(createServer(), port, '127.0.0.1', 'the app', () => {})).rejects.toThrow(`cannot listen on 127.0.0.1:${port} for the app: the port is in use (try --port)`);
    await new Promise((r) => taken.close(r));
  });

  it('logs an error after the start and goes on serving: it is no failure to listen', async () => {
    const log: string[] = [];
    const server = createServer((_, res) => res.end('ok'));
    const at = await listen(server, 0, '127.0.0.1', 'the app', (l) => log.push(l));
    expect(at.address).toBe('127.0.0.1');
    server.emit('error', Object.assign(new Error('accept EMFILE'), { code: 'EMFILE' }));
    expect(log).toEqual(['coif server: the app: accept EMFILE']);
    expect((await get(at.port, '/')).body).toBe('ok');
    await new Promise((r) => server.close(r));
  });
});
