import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createServer, type Server } from 'node:http';
import { connect, type AddressInfo } from 'node:net';
import { randomBytes } from 'node:crypto';
import type { IncomingMessage } from 'node:http';
import { Duplex } from 'node:stream';
import { WebSocket } from 'ws';
import { createTrackerRelay, type PairingLimits, type TrackerRelay } from '../../src/server/tracker-relay.ts';
import { CLOSE, CODE_DIGITS, CODE_LIFETIME_MS, MAX_MESSAGE_BYTES, MAX_RATE, WRONG_CODES_PER_MINUTE } from '../../src/input/tracker-protocol.ts';

let server: Server, relay: TrackerRelay, url: string;
const log: string[] = [];

beforeAll(async () => {
  server = createServer((_, res) => res.writeHead(404).end());
  relay = createTrackerRelay({ log: (l) => log.push(l), phoneUrls: () => ['https://10.1.2.3:5174/phone.html'] });
  relay.attach(server);
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  url = `ws://127.0.0.1:${(server.address() as AddressInfo).port}/relay`;
});
afterAll(async () => {
  relay.close();
  await new Promise((r) => server.close(r));
});

/** A socket with every message it got, parsed, and how it closed; from `localAddress` (a loopback address) where given. */
async function open(path = '', base = url, localAddress?: string) {
  const ws = new WebSocket(base + path, { localAddress });
  const got: Record<string, unknown>[] = [];
  const closed = new Promise<number>((r) => ws.on('close', (code) => r(code)));
  ws.on('message', (d) => got.push(JSON.parse(d.toString())));
  await new Promise((r, j) => { ws.once('open', r); ws.once('error', j); });
  const next = async (type: string, timeout = 3000) => {
    const t0 = Date.now();
    for (;;) {
      const m = got.find((x) => x.type === type);
      if (m) { got.splice(got.indexOf(m), 1); return m; }
      if (Date.now() - t0 > timeout) throw new Error(`no "${type}" message`);
      await new Promise((r) => setTimeout(r, 10));
    }
  };
  return { ws, got, closed, next, send: (m: unknown) => ws.send(typeof m === 'string' ? m : JSON.stringify(m)) };
}
const pose = (i = 0) => ({ type: 'pose', role: 'head', sensor: 'phone', t: Date.now(), q: [0, Math.sin(i / 100), 0, Math.cos(i / 100)] });
const settle = (ms = 150) => new Promise((r) => setTimeout(r, ms));

/**
 * A WebSocket client written by hand that ignores the server's close frame and
 * goes on sending, as a broken or hostile device may: its messages, the close
 * code it was sent (0: none yet) and whether its connection has ended.
 */
async function rawDevice(base: string) {
  const { host, pathname } = new URL(base);
  const [hostname, port] = host.split(':');
  const socket = connect(Number(port), hostname);
  socket.on('error', () => {});
  const state = { got: [] as Record<string, unknown>[], closeCode: 0, ended: false };
  socket.on('close', () => { state.ended = true; });
  let buf = Buffer.alloc(0), upgraded = false;
  await new Promise<void>((resolve, reject) => {
    socket.on('data', (d: Buffer) => {
      buf = Buffer.concat([buf, d]);
      if (!upgraded) {
        const end = buf.indexOf('\r\n\r\n');
        if (end < 0) return;
        if (!buf.subarray(0, end).toString().startsWith('HTTP/1.1 101')) { reject(new Error(buf.toString())); return; }
        upgraded = true;
        buf = buf.subarray(end + 4);
        resolve();
      }
      // Unmasked server frames: opcode, then a 7-bit or 16-bit length.
      for (;;) {
        if (buf.length < 2) return;
        let len = buf[1] & 0x7f, at = 2;
        if (len === 126) { if (buf.length < 4) return; len = buf.readUInt16BE(2); at = 4; }
        if (buf.length < at + len) return;
        const payload = buf.subarray(at, at + len);
        if ((buf[0] & 0x0f) === 1) state.got.push(JSON.parse(payload.toString()));
        if ((buf[0] & 0x0f) === 8) state.closeCode = payload.readUInt16BE(0);
        buf = buf.subarray(at + len);
      }
    });
    socket.write([`GET ${pathname} HTTP/1.1`, `Host: ${host}`, 'Connection: Upgrade', 'Upgrade: websocket', 'Sec-WebSocket-Version: 13',
      `Sec-WebSocket-Key: ${randomBytes(16).toString('base64')}`, '', ''].join('\r\n'));
  });
  /** A masked text frame, as a client must send. */
  const send = (m: unknown) => {
    const payload = Buffer.from(JSON.stringify(m)), mask = randomBytes(4);
    const head = payload.length < 126 ? Buffer.from([0x81, 0x80 | payload.length]) : Buffer.from([0x81, 0x80 | 126, payload.length >> 8, payload.length & 0xff]);
    if (!socket.destroyed) socket.write(Buffer.concat([head, mask, payload.map((b, i) => b ^ mask[i % 4])]));
  };
  const until = async (done: () => boolean, what: string, timeout = 3000) => {
    for (const t0 = Date.now(); !done(); await settle(10)) if (Date.now() - t0 > timeout) throw new Error(`no ${what}`);
  };
  return { state, send, until, socket };
}

describe('the tracker relay', () => {
  it('gives the app a code and the phone page address, and lets a device with that code through', async () => {
    const host = await open('?host');
    const { code, phoneUrls } = await host.next('code') as { code: string; phoneUrls: string[] };
    expect(code).toMatch(/^\d{6}$/);
    expect(phoneUrls).toEqual([`https://10.1.2.3:5174/phone.html#code=${code}`]);
    const device = await open();
    device.send({ type: 'hello', code, name: 'Test phone' });
    expect(await device.next('welcome')).toMatchObject({ device: expect.stringMatching(/^d\d+$/) });
    expect(await host.next('device')).toMatchObject({ name: 'Test phone', state: 'connected' });
    device.send(pose(5));
    const got = await host.next('pose');
    expect(got).toMatchObject({ role: 'head', sensor: 'phone' });
    expect((got.q as number[])[1]).toBeCloseTo(Math.sin(0.05), 9);
    device.ws.close();
    expect(await host.next('device')).toMatchObject({ state: 'gone' });
    host.ws.close();
  });

  it('refuses a device without the code, or with a wrong one, and says why', async () => {
    const host = await open('?host');
    const { code } = await host.next('code') as { code: string };
    const unpaired = await open();
    unpaired.send(pose());
    expect((await unpaired.next('rejected')).reason).toMatch(/pair first/);
    expect(await unpaired.closed).toBe(CLOSE.pairing);
    const wrong = await open();
    wrong.send({ type: 'hello', code: code === '000000' ? '000001' : '000000' });
    expect((await wrong.next('rejected')).reason).toBe('wrong pairing code');
    expect(await wrong.closed).toBe(CLOSE.pairing);
    await settle();
    expect(host.got.filter((m) => m.type === 'pose' || m.type === 'device')).toEqual([]);
    expect(log.some((l) => l.includes('wrong pairing code'))).toBe(true);
    host.ws.close();
  });

  it('refuses malformed messages, logs them, and the device and the app go on', async () => {
    const host = await open('?host');
    const { code } = await host.next('code') as { code: string };
    const device = await open();
    device.send({ type: 'hello', code });
    await device.next('welcome');
    for (const bad of ['not json', '{"type":"pose","role":"head","t":1,"q":[0,0,0,0]}', '{"type":"pose","role":"head","t":1e400,"q":[0,0,0,1]}', '{"type":"hello","code":"1"}']) device.send(bad);
    await settle();
    const reasons = device.got.filter((m) => m.type === 'rejected').map((m) => m.reason);
    expect(reasons).toEqual(['message: not JSON', 'q: must not be zero', 't: must be a finite number', 'code: must be 6 digits']);
    device.send(pose(1));
    expect(await host.next('pose')).toMatchObject({ role: 'head' });
    expect(device.ws.readyState).toBe(WebSocket.OPEN);
    // An oversized message closes that device (1009); the app's connection stays.
    device.send(JSON.stringify({ ...pose(), sensor: 'x'.repeat(MAX_MESSAGE_BYTES * 2) }));
    expect(await device.closed).toBe(1009);
    expect(host.ws.readyState).toBe(WebSocket.OPEN);
    host.ws.close();
  });
});

describe('the relay against stray connections', () => {
  const refused = (path: string, headers: Record<string, string> = {}) => new Promise<string>((resolve) => {
    const ws = new WebSocket(url.replace('/relay', '') + path, { headers });
    ws.on('open', () => { ws.close(); resolve('open'); });
    ws.on('error', (e) => resolve(e.message));
  });

  it('survives an upgrade to a path that is no URL, and closes upgrades to other paths', async () => {
    expect(await refused('//')).not.toBe('open');
    expect(await refused('/other')).not.toBe('open');
    // Still serving.
    const host = await open('?host');
    expect((await host.next('code')).code).toMatch(/^\d{6}$/);
    host.ws.close();
  });

  it('refuses a connection for a host name that is not this machine (DNS rebinding), even with a matching Origin', async () => {
    const port = new URL(url).port;
    expect(await refused('/relay?host', { Host: `evil.example:${port}`, Origin: `http://evil.example:${port}` })).toMatch(/403/);
    expect(await refused('/relay', { Host: `evil.example:${port}` })).toMatch(/403/);
    expect(await refused('/relay?host', { Host: `localhost:${port}`, Origin: `http://localhost:${port}` })).toBe('open');
    // URL would read the name before an @ as a user: the host is evil.example's.
    expect(await refused('/relay?host', { Host: `evil.example@127.0.0.1:${port}` })).toMatch(/403/);
  });

  it('compares the Host and the Origin as names, whatever their case or default port', async () => {
    const port = new URL(url).port;
    expect(await refused('/relay?host', { Host: `LOCALHOST:${port}`, Origin: `http://localhost:${port}` })).toBe('open');
    expect(await refused('/relay?host', { Host: `localhost:${port}`, Origin: `http://LocalHost:${port}` })).toBe('open');
    expect(await refused('/relay?host', { Host: `localhost:${port}`, Origin: `http://localhost:${Number(port) + 1}` })).toMatch(/403/);
  });

  it('survives a connection reset while it answers an upgrade', async () => {
    // A client that takes nothing of the reply, then resets: the refusal's 403 is never out when the reset comes.
    const reset = Object.assign(new Error('read ECONNRESET'), { code: 'ECONNRESET' });
    for (const [path, hostHeader] of [['/relay', 'evil.example'], ['/other', '127.0.0.1'], ['/relay', '127.0.0.1']]) {
      const socket = new Duplex({ read() {}, write() {} });
      const req = { url: path, headers: { host: hostHeader, origin: hostHeader === 'evil.example' ? undefined : 'https://evil.example' }, socket: { remoteAddress: '127.0.0.1' } };
      server.emit('upgrade', req as unknown as IncomingMessage, socket, Buffer.alloc(0));
      // With no listener for it, this error would be thrown, and would end the server.
      expect(() => socket.emit('error', reset), path).not.toThrow();
      expect(socket.destroyed, path).toBe(true);
    }
    const host = await open('?host');
    expect((await host.next('code')).code).toMatch(/^\d{6}$/);
    host.ws.close();
  });

  it('refuses pages of other sites, as the app or as a device', async () => {
    expect(await refused('/relay?host', { Origin: 'https://evil.example' })).toMatch(/403/);
    expect(await refused('/relay', { Origin: 'https://evil.example' })).toMatch(/403/);
    const own = new URL(url).host;
    expect(await refused('/relay?host', { Origin: `http://${own}` })).toBe('open');
  });
});

/** A relay of its own on a fresh server (its pairing limits shortened where given). */
async function ownRelay(limits: Partial<PairingLimits> = {}) {
  const s = createServer();
  const r = createTrackerRelay({ log: () => {}, limits });
  r.attach(s);
  await new Promise<void>((ok) => s.listen(0, '127.0.0.1', ok));
  const base = `ws://127.0.0.1:${(s.address() as AddressInfo).port}/relay`;
  return {
    base,
    async close() { r.close(); s.closeAllConnections(); await new Promise((ok) => s.close(ok)); },
  };
}
/** Runs `test` against a relay of its own (with `limits`), closed after it whatever happens. */
async function withOwnRelay(limits: Partial<PairingLimits>, test: (relay: { base: string }) => Promise<void>): Promise<void> {
  const relay = await ownRelay(limits);
  try {
    await test(relay);
  } finally {
    await relay.close();
  }
}
const other = (code: string, by = 1) => String((Number(code) + by) % 10 ** CODE_DIGITS).padStart(CODE_DIGITS, '0');
/** Sends a hello and resolves with what came of it: "welcome", the reason it was refused, or "waiting" (no answer yet) after `ms`. */
async function pairWith(device: Awaited<ReturnType<typeof open>>, code: string, name = 'device', ms = 3000): Promise<string> {
  device.send({ type: 'hello', code, name });
  const t0 = Date.now();
  for (;;) {
    const m = device.got.find((x) => x.type === 'welcome' || x.type === 'rejected');
    if (m) return m.type === 'welcome' ? 'welcome' : String(m.reason);
    if (Date.now() - t0 > ms) return 'waiting';
    await settle(10);
  }
}

describe('pairing', () => {
  it('pairs one device with a code, then gives the app the next', async () => {
    await withOwnRelay({}, async (relay) => {
      const host = await open('?host', relay.base);
      const { code } = await host.next('code') as { code: string };
      expect(await pairWith(await open('', relay.base), code, 'Phone')).toBe('welcome');
      const next = (await host.next('code')).code as string;
      expect(next).toMatch(/^\d{6}$/);
      expect(next).not.toBe(code);
      expect(await pairWith(await open('', relay.base), code, 'Other')).toBe('wrong pairing code');
      expect(await pairWith(await open('', relay.base), next, 'Other')).toBe('welcome');
      host.ws.close();
    });
  });

  it('replaces a code that has paired nothing for a while', async () => {
    expect(CODE_LIFETIME_MS).toBeLessThanOrEqual(10 * 60_000);
    await withOwnRelay({ codeLifetimeMs: 300 }, async (relay) => {
      const host = await open('?host', relay.base);
      const { code } = await host.next('code') as { code: string };
      const next = (await host.next('code', 1000)).code as string;
      expect(next).not.toBe(code);
      expect(await pairWith(await open('', relay.base), code)).toBe('wrong pairing code');
      expect(await pairWith(await open('', relay.base), next)).toBe('welcome');
      host.ws.close();
    });
  });

  it('lets a device that lost its connection pair again with its spent code, from its address only, unless the app dropped it', async () => {
    await withOwnRelay({}, async (relay) => {
      const host = await open('?host', relay.base);
      const { code } = await host.next('code') as { code: string };
      const rig = await open('', relay.base);
      expect(await pairWith(rig, code, 'Rig')).toBe('welcome');
      await host.next('device');
      rig.ws.terminate();
      expect(await host.next('device')).toMatchObject({ state: 'gone' });
      // From another address the spent code is just wrong; from its own, it pairs again (once).
      expect(await pairWith(await open('', relay.base, '127.0.0.2'), code, 'Rig')).toBe('wrong pairing code');
      const back = await open('', relay.base);
      expect(await pairWith(back, code, 'Rig')).toBe('welcome');
      const { device } = await host.next('device') as { device: string };
      expect(await pairWith(await open('', relay.base), code, 'Rig')).toBe('wrong pairing code');

      // Dropped in the app: closed, and the spent code no longer brings it back.
      host.send({ type: 'drop', device });
      expect(await back.closed).toBe(CLOSE.dropped);
      expect(await host.next('device')).toMatchObject({ device, state: 'gone' });
      expect(await pairWith(await open('', relay.base), code, 'Rig')).toBe('wrong pairing code');
      host.ws.close();
    });
  });

  it('drops only the app\'s own devices', async () => {
    await withOwnRelay({}, async (relay) => {
      const a = await open('?host', relay.base), b = await open('?host', relay.base);
      const { code } = await a.next('code') as { code: string };
      const device = await open('', relay.base);
      expect(await pairWith(device, code)).toBe('welcome');
      const { device: id } = await a.next('device') as { device: string };
      await b.next('code');
      b.send({ type: 'drop', device: id });
      b.send({ type: 'drop' });
      await settle();
      expect(device.ws.readyState).toBe(WebSocket.OPEN);
      a.ws.close(); b.ws.close();
    });
  });
});

describe('the relay against guessing', () => {
  it('checks wrong codes at one rate for all addresses together: more addresses bring no more guesses', async () => {
    // The real limits: guessing one code of a million at this rate takes months.
    const days = 10 ** CODE_DIGITS / WRONG_CODES_PER_MINUTE / 60 / 24;
    expect(days).toBeGreaterThan(100);
    await withOwnRelay({}, async (relay) => {
      const host = await open('?host', relay.base);
      const { code } = await host.next('code') as { code: string };
      // Twenty addresses, five guesses each, as fast as they are answered.
      let answered = 0;
      const t0 = Date.now();
      await Promise.all(Array.from({ length: 20 }, async (_, a) => {
        for (let g = 0; g < 5; g++) {
          const guess = await open('', relay.base, `127.0.0.${a + 2}`);
          const got = await pairWith(guess, other(code, 1 + a * 5 + g), 'guess', 1500 - (Date.now() - t0));
          guess.ws.terminate();
          if (got === 'waiting') return;
          expect(got).toBe('wrong pairing code');
          answered++;
        }
      }));
      const seconds = (Date.now() - t0) / 1000;
      expect(answered).toBeGreaterThan(0);
      expect(answered).toBeLessThanOrEqual(WRONG_CODES_PER_MINUTE + Math.ceil((WRONG_CODES_PER_MINUTE * seconds) / 60));
      host.ws.close();
    });
  });

  it('under a flood of wrong codes, lets the right code through, keeps the code, and leaves paired devices alone', async () => {
    // Ten wrong codes a second, so the test is short; the turns are what is tested.
    await withOwnRelay({ wrongCodesPerMinute: 600, wrongCodesBurst: 2 }, async (relay) => {
      const host = await open('?host', relay.base);
      let { code } = await host.next('code') as { code: string };
      const phone = await open('', relay.base);
      expect(await pairWith(phone, code, 'Phone')).toBe('welcome');
      code = (await host.next('code')).code as string;
      let flooding = true, wrong = 0;
      const flood = Promise.all(Array.from({ length: 10 }, async (_, a) => {
        for (let g = 0; flooding; g++) {
          const guess = await open('', relay.base, `127.0.1.${a + 2}`);
          if (await pairWith(guess, other(code, 1 + ((a * 1000 + g) % 999_000)), 'guess', 10_000) === 'wrong pairing code') wrong++;
          guess.ws.terminate();
        }
      }));
      const t0 = Date.now();
      let poses = 0;
      while (Date.now() - t0 < 1000) { phone.send(pose(poses++)); await settle(20); }
      // The user types the code the app shows, a second into the flood.
      const late = await open('', relay.base);
      const t1 = Date.now();
      expect(await pairWith(late, code, 'Tracker', 5000)).toBe('welcome');
      const waited = Date.now() - t1;
      flooding = false;
      await flood;
      // One turn per flooding address at most, ten a second.
      expect(waited).toBeLessThan(2500);
      expect(wrong).toBeLessThanOrEqual(2 + (10 * (Date.now() - t0)) / 1000 + 1);
      expect(wrong).toBeGreaterThan(5);
      await settle();
      expect(host.got.filter((m) => m.type === 'pose').length).toBe(poses);
      expect(phone.ws.readyState).toBe(WebSocket.OPEN);
      // The code changed only because the tracker paired with it, not because of the guesses.
      expect(host.got.filter((m) => m.type === 'code').length).toBe(1);
      host.ws.close();
    });
  });
});

describe('a right code waiting its turn', () => {
  // One wrong code a second and none saved up: after one wrong code, the next attempt waits about a second.
  const slow = { wrongCodesPerMinute: 60, wrongCodesBurst: 1 };

  it('still pairs when the user asks for a new code while it waits, and pairs one device only', async () => {
    await withOwnRelay(slow, async (relay) => {
      const host = await open('?host', relay.base);
      const { code } = await host.next('code') as { code: string };
      expect(await pairWith(await open('', relay.base, '127.0.0.2'), other(code), 'guess')).toBe('wrong pairing code');
      const first = await open('', relay.base, '127.0.0.3'), second = await open('', relay.base, '127.0.0.4');
      const paired = [pairWith(first, code, 'First'), pairWith(second, code, 'Second')];
      await settle(100);
      host.send({ type: 'newCode' });
      const next = (await host.next('code')).code as string;
      expect(next).not.toBe(code);
      expect(await Promise.all(paired)).toEqual(['welcome', 'wrong pairing code']);
      // The code shown paired nothing yet: it stays, and pairs.
      expect(await pairWith(await open('', relay.base), next, 'Third')).toBe('welcome');
      host.ws.close();
    });
  });

  it('still pairs when its code is replaced for its age while it waits', async () => {
    await withOwnRelay({ ...slow, codeLifetimeMs: 400 }, async (relay) => {
      const host = await open('?host', relay.base);
      const { code } = await host.next('code') as { code: string };
      expect(await pairWith(await open('', relay.base, '127.0.0.2'), other(code), 'guess')).toBe('wrong pairing code');
      const device = open('', relay.base).then((d) => pairWith(d, code));
      expect((await host.next('code', 1000)).code).not.toBe(code);
      expect(await device).toBe('welcome');
      host.ws.close();
    });
  });
});

describe('the relay under a flood', () => {
  it('passes at most its rate of poses, and closes a device that floods far beyond it', async () => {
    // Its own relay: the other tests' wrong codes must not lock this one out.
    const s = createServer();
    const r = createTrackerRelay({ log: () => {} });
    r.attach(s);
    await new Promise<void>((ok) => s.listen(0, '127.0.0.1', ok));
    const base = `ws://127.0.0.1:${(s.address() as AddressInfo).port}/relay`;
    const host = new WebSocket(base + '?host');
    let poses = 0, code = '';
    host.on('message', (d) => { const m = JSON.parse(d.toString()); if (m.type === 'code') code = m.code; if (m.type === 'pose') poses++; });
    await new Promise((ok) => host.once('open', ok));
    while (!code) await settle(10);
    const device = new WebSocket(base);
    await new Promise((ok) => device.once('open', ok));
    device.send(JSON.stringify({ type: 'hello', code }));
    await settle();
    const closed = new Promise<number>((ok) => device.on('close', (c) => ok(c)));
    const t0 = Date.now();
    // Far over the limit until it is closed (a slow machine may need more than the second it takes here).
    while (Date.now() - t0 < 10_000 && device.readyState === WebSocket.OPEN) {
      for (let i = 0; i < 200; i++) device.send(JSON.stringify(pose(i)));
      await settle(10);
    }
    const seconds = (Date.now() - t0) / 1000;
    expect(await closed).toBe(CLOSE.tooFast);
    await settle();
    expect(poses).toBeLessThanOrEqual(MAX_RATE * seconds + MAX_RATE / 5 + 1);
    expect(poses).toBeGreaterThan(0);
    expect(host.readyState).toBe(WebSocket.OPEN);
    host.close();
    r.close();
    await new Promise((ok) => s.close(ok));
  });
});

/** An app and a raw device paired with it (the device answers no close frame). */
async function pairedRawDevice(base: string) {
  const host = await open('?host', base);
  const { code } = await host.next('code') as { code: string };
  const rig = await rawDevice(base);
  rig.send({ type: 'hello', code, name: 'Rig' });
  await rig.until(() => rig.state.got.some((m) => m.type === 'welcome'), 'welcome');
  return { host, rig };
}

describe('devices the relay closes', () => {
  it('passes on nothing from a dropped device, tells the app at once, and cuts it if it ignores the close', async () => {
    await withOwnRelay({}, async (relay) => {
      const { host, rig } = await pairedRawDevice(relay.base);
      const { device } = await host.next('device') as { device: string };
      host.send({ type: 'drop', device });
      await rig.until(() => rig.state.closeCode !== 0, 'close frame');
      expect(rig.state.closeCode).toBe(CLOSE.dropped);
      for (let i = 0; i < 20; i++) { rig.send(pose(i)); await settle(5); }
      expect(await host.next('device', 300)).toMatchObject({ device, state: 'gone' });
      await rig.until(() => rig.state.ended, 'end of the connection');
      expect(host.got.filter((m) => m.type === 'pose')).toEqual([]);
      host.ws.close();
    });
  });

  it('passes on nothing from a device closed for flooding, and tells the app at once', async () => {
    await withOwnRelay({}, async (relay) => {
      const { host, rig } = await pairedRawDevice(relay.base);
      await host.next('device');
      for (const t0 = Date.now(); !rig.state.closeCode && Date.now() - t0 < 10_000; await settle(10)) for (let i = 0; i < 200; i++) rig.send(pose(i));
      expect(rig.state.closeCode).toBe(CLOSE.tooFast);
      // The rate's budget fills again; poses at a tenth of it still go nowhere.
      await settle(300);
      const before = host.got.filter((m) => m.type === 'pose').length;
      for (let i = 0; i < 20 && !rig.state.ended; i++) { rig.send(pose(i)); await settle(10); }
      expect(await host.next('device', 300)).toMatchObject({ state: 'gone' });
      await rig.until(() => rig.state.ended, 'end of the connection');
      expect(host.got.filter((m) => m.type === 'pose').length).toBe(before);
      host.ws.close();
    });
  });
});
