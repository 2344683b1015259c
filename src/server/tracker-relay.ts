/**
 * The tracker relay: devices (a phone, a tracker bridge) pair with the app by
 * its code and stream poses to it over WebSocket, at /relay (the protocol is
 * in src/input/tracker-protocol.ts). The app connects as the host
 * (/relay?host) from this machine only, and gets a fresh code; a device is
 * let through only with the code of an app that is open. Every message is
 * checked here: a malformed one is refused and logged and the device may go
 * on; one over MAX_MESSAGE_BYTES closes it (1009), poses beyond MAX_RATE a
 * second are dropped, and a device flooding far beyond it is closed. Wrong
 * codes from one address are limited, so a code cannot be guessed.
 */
import type { IncomingMessage, Server as HttpServer } from 'node:http';
import type { Server as HttpsServer } from 'node:https';
import type { Duplex } from 'node:stream';
import { randomInt } from 'node:crypto';
import { networkInterfaces } from 'node:os';
import { WebSocketServer, type WebSocket, type RawData } from 'ws';
import { CLOSE, CODE_DIGITS, HELLO_TIMEOUT_MS, MAX_MESSAGE_BYTES, MAX_RATE, parseDeviceMessage, RateLimit } from '../input/tracker-protocol.ts';

/** Wrong codes one address may try in a minute before it is refused for the rest of it. */
const MAX_FAILED_PAIRINGS = 5;
/** Wrong codes from all addresses together in a minute before every app's code is changed (guessing from many addresses). */
const MAX_FAILED_PAIRINGS_ALL = 30;
/** Refusals logged a second per device; the rest are counted in the next line. */
const LOG_PER_SECOND = 10;
/** A device dropping this many poses in a second is closed. */
const FLOOD = MAX_RATE * 4;

export interface RelayOptions {
  /** Where the server's log goes (default: stderr). */
  log?: (line: string) => void;
  /** The phone page's URLs (with the host's code to fill in), as a phone on the network reaches this server. */
  phoneUrls?: () => string[];
}

interface Host { socket: WebSocket; code: string; devices: Map<string, Device>; renew(): void }
interface Device { socket: WebSocket; id: string; name: string; host: Host }

export interface TrackerRelay {
  /** Serves /relay on this server too (the HTTP one for the app, the HTTPS one for phones). */
  attach(server: HttpServer | HttpsServer): void;
  close(): void;
}

/** Addresses of this machine: only from these may an app be the host. */
function localAddresses(): Set<string> {
  const out = new Set(['127.0.0.1', '::1', '::ffff:127.0.0.1']);
  for (const list of Object.values(networkInterfaces())) for (const a of list ?? []) { out.add(a.address); out.add(`::ffff:${a.address}`); }
  return out;
}

export function createTrackerRelay(options: RelayOptions = {}): TrackerRelay {
  const log = options.log ?? ((line: string) => console.error(line));
  const wss = new WebSocketServer({ noServer: true, maxPayload: MAX_MESSAGE_BYTES });
  const hosts = new Map<string, Host>();
  /** Times of wrong codes in the last minute, per address and in all. */
  const failures = new Map<string, number[]>();
  let allFailures: number[] = [];
  let nextDevice = 1;

  const newCode = (): string => {
    for (;;) {
      const code = String(randomInt(0, 10 ** CODE_DIGITS)).padStart(CODE_DIGITS, '0');
      if (!hosts.has(code)) return code;
    }
  };
  const send = (socket: WebSocket, msg: object) => { if (socket.readyState === socket.OPEN) socket.send(JSON.stringify(msg)); };

  const onUpgrade = (req: IncomingMessage, socket: Duplex, head: Buffer) => {
    // A client may reset the connection at any time: without a handler, its ECONNRESET would end the server.
    socket.on('error', () => socket.destroy());
    let url: URL;
    try {
      url = new URL(req.url ?? '/', 'http://localhost');
    } catch {
      url = new URL('http://localhost/not-a-path');
    }
    // Nothing else here speaks WebSocket: other upgrades are closed, not left open.
    if (url.pathname !== '/relay') { socket.destroy(); return; }
    // A browser says which page opened the socket: only this server's own pages (the app, the phone page) may.
    // Bridges and trackers are not browsers and send no Origin.
    const origin = req.headers.origin;
    if (origin !== undefined && !sameOrigin(origin, req.headers.host)) {
      log(`coif relay: refused a connection from a page of ${JSON.stringify(origin).slice(0, 80)}`);
      refuse(socket, 403, 'Forbidden');
      return;
    }
    wss.handleUpgrade(req, socket, head, (ws) => {
      const from = req.socket.remoteAddress ?? '?';
      if (url.searchParams.has('host')) acceptHost(ws, from);
      else acceptDevice(ws, from);
    });
  };
  const servers: (HttpServer | HttpsServer)[] = [];

  function acceptHost(ws: WebSocket, from: string): void {
    if (!localAddresses().has(from)) {
      log(`coif relay: refused an app from ${from}: the app must run on this machine`);
      send(ws, { type: 'rejected', reason: 'the app must run on the machine the server runs on' });
      ws.close(CLOSE.pairing, 'not local');
      return;
    }
    const announce = () => send(ws, { type: 'code', code: host.code, phoneUrls: (options.phoneUrls?.() ?? []).map((u) => `${u}#code=${host.code}`) });
    const host: Host = {
      socket: ws, code: newCode(), devices: new Map(),
      // A new code: devices paired already stay.
      renew() {
        hosts.delete(host.code);
        host.code = newCode();
        hosts.set(host.code, host);
        announce();
      },
    };
    hosts.set(host.code, host);
    announce();
    ws.on('message', (data: RawData) => {
      let msg: unknown;
      try { msg = JSON.parse(data.toString()); } catch { msg = null; }
      if ((msg as { type?: unknown } | null)?.type === 'newCode') host.renew();
    });
    ws.on('close', () => {
      hosts.delete(host.code);
      for (const d of host.devices.values()) d.socket.close(1001, 'the app has closed');
    });
    ws.on('error', (e) => log(`coif relay: app connection: ${e.message}`));
  }

  function refusedPairing(from: string, now: number): boolean {
    const recent = (failures.get(from) ?? []).filter((t) => now - t < 60_000);
    if (recent.length) failures.set(from, recent); else failures.delete(from);
    return recent.length >= MAX_FAILED_PAIRINGS;
  }

  function failedPairing(from: string, now: number): void {
    failures.set(from, [...(failures.get(from) ?? []), now]);
    // Forget addresses that have stopped trying.
    for (const [a, times] of failures) if (times.every((t) => now - t >= 60_000)) failures.delete(a);
    allFailures = [...allFailures.filter((t) => now - t < 60_000), now];
    if (allFailures.length < MAX_FAILED_PAIRINGS_ALL) return;
    // Guessing from many addresses: every code changes, so what was learnt of them is worthless.
    log(`coif relay: ${allFailures.length} wrong codes in a minute; every app gets a new code`);
    allFailures = [];
    for (const host of [...hosts.values()]) host.renew();
  }

  function acceptDevice(ws: WebSocket, from: string): void {
    let device: Device | null = null;
    let bad = 0;
    const rate = new RateLimit(MAX_RATE, Date.now());
    let dropped = 0, droppedSince = Date.now();
    const timer = setTimeout(() => {
      if (device) return;
      log(`coif relay: ${from} did not pair within ${HELLO_TIMEOUT_MS / 1000} s`);
      ws.close(CLOSE.pairing, 'no hello');
    }, HELLO_TIMEOUT_MS);

    let logged = 0, loggedSince = 0, unlogged = 0;
    const reject = (reason: string) => {
      const now = Date.now();
      if (now - loggedSince >= 1000) { loggedSince = now; logged = 0; }
      if (logged++ < LOG_PER_SECOND) {
        log(`coif relay: ${device ? `device ${device.id} (${device.name})` : from}: ${reason}${unlogged ? ` (and ${unlogged} more refused)` : ''}`);
        unlogged = 0;
      } else {
        unlogged++;
      }
      send(ws, { type: 'rejected', reason });
    };

    ws.on('message', (data: RawData, isBinary: boolean) => {
      const now = Date.now();
      // Every message counts against the rate, good or bad: a flood of bad ones is a flood.
      if (!rate.take(now)) {
        dropped++;
        if (now - droppedSince >= 1000) {
          log(`coif relay: ${device ? `device ${device.id} (${device.name})` : from}: ${dropped} messages dropped in ${((now - droppedSince) / 1000).toFixed(1)} s (over ${MAX_RATE} a second)`);
          if (dropped / ((now - droppedSince) / 1000) > FLOOD) ws.close(CLOSE.tooFast, 'far too many messages');
          dropped = 0;
          droppedSince = now;
        }
        return;
      }
      if (isBinary) { reject('binary messages are not part of the protocol; send JSON text'); return; }
      let msg;
      try {
        msg = parseDeviceMessage(data.toString());
        bad = 0;
      } catch (e) {
        reject((e as Error).message);
        // A device that sends nothing else is closed.
        if (++bad >= 50) ws.close(CLOSE.protocol, 'too many malformed messages');
        return;
      }
      if (!device) {
        if (msg.type !== 'hello') { reject('pair first: send {"type":"hello","code":"<the code the app shows>"}'); ws.close(CLOSE.pairing, 'not paired'); return; }
        if (refusedPairing(from, now)) { reject('too many wrong codes; wait a minute'); ws.close(CLOSE.pairing, 'too many wrong codes'); return; }
        const host = hosts.get(msg.code);
        if (!host) {
          failedPairing(from, now);
          reject('wrong pairing code');
          ws.close(CLOSE.pairing, 'wrong code');
          return;
        }
        clearTimeout(timer);
        device = { socket: ws, id: `d${nextDevice++}`, name: msg.name, host };
        host.devices.set(device.id, device);
        log(`coif relay: device ${device.id} (${device.name}) paired from ${from}`);
        send(ws, { type: 'welcome', device: device.id });
        send(host.socket, { type: 'device', device: device.id, name: device.name, state: 'connected' });
        return;
      }
      if (msg.type !== 'pose') { reject('already paired'); return; }
      send(device.host.socket, { ...msg, device: device.id });
    });
    ws.on('error', (e) => log(`coif relay: ${device ? `device ${device.id}` : from}: ${e.message}`));
    ws.on('close', () => {
      clearTimeout(timer);
      if (!device) return;
      device.host.devices.delete(device.id);
      log(`coif relay: device ${device.id} (${device.name}) left`);
      send(device.host.socket, { type: 'device', device: device.id, name: device.name, state: 'gone' });
    });
  }

  return {
    attach(server) {
      server.on('upgrade', onUpgrade);
      servers.push(server);
    },
    close() {
      for (const server of servers) server.off('upgrade', onUpgrade);
      for (const c of wss.clients) c.terminate();
      wss.close();
    },
  };
}

/** Answers an upgrade with an HTTP error and closes it once the reply is out, whatever the client does. */
function refuse(socket: Duplex, status: number, text: string): void {
  socket.once('finish', () => socket.destroy());
  socket.end(`HTTP/1.1 ${status} ${text}\r\nConnection: close\r\nContent-Length: 0\r\n\r\n`);
}

/** An Origin header naming the Host the request came to (any scheme: the app's HTTP and the phones' HTTPS servers share the relay). */
function sameOrigin(origin: string, host: string | undefined): boolean {
  try {
    return !!host && new URL(origin).host === host;
  } catch {
    return false;
  }
}
