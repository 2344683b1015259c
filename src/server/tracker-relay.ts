/**
 * The tracker relay: devices (a phone, a tracker bridge) pair with the app by
 * its code and stream poses to it over WebSocket, at /relay (the protocol is
 * in src/input/tracker-protocol.ts). The app connects as the host
 * (/relay?host) from this machine only, and gets a code; a device is let
 * through only with the code of an app that is open. A code pairs one device
 * (the app is then given the next) and one unused for CODE_LIFETIME_MS is
 * replaced; a device that lost its connection may pair again with its spent
 * code from the same address for REJOIN_MS (a bridge reconnecting, the phone
 * pressing Start again), unless the app dropped it. Wrong codes are a budget
 * of all devices together (pairing-gate.ts), so codes cannot be guessed.
 * Every message is checked here: a malformed one is refused and logged and
 * the device may go on; one over MAX_MESSAGE_BYTES closes it (1009), poses
 * beyond MAX_RATE a second are dropped, and a device flooding far beyond it
 * is closed. A device the server closes leaves its app at once: its messages
 * are ignored from then on, and its connection is cut if it does not answer
 * the close.
 */
import type { IncomingMessage, Server as HttpServer } from 'node:http';
import type { Server as HttpsServer } from 'node:https';
import type { Duplex } from 'node:stream';
import { randomInt } from 'node:crypto';
import { networkInterfaces } from 'node:os';
import { WebSocketServer, type WebSocket, type RawData } from 'ws';
import {
  CLOSE, CODE_DIGITS, CODE_LIFETIME_MS, HELLO_TIMEOUT_MS, MAX_MESSAGE_BYTES, MAX_RATE, REJOIN_MS, WRONG_CODES_PER_MINUTE,
  parseAppMessage, parseDeviceMessage, RateLimit, type HelloMessage,
} from '../input/tracker-protocol.ts';
import { allowedHost, sameOrigin } from './allowed-host.ts';
import { PairingGate, type Attempt } from './pairing-gate.ts';

/** Refusals logged a second per device, and for unpaired connections together; the rest are counted in the next line. */
const LOG_PER_SECOND = 10;
/** A device dropping this many poses in a second is closed. */
const FLOOD = MAX_RATE * 4;
/** How long a socket closed by the server has to answer before its connection is cut, ms (ws alone would wait 30 s). */
const CLOSE_GRACE_MS = 1000;

/** The pairing limits (tests shorten them). */
export interface PairingLimits {
  wrongCodesPerMinute: number;
  /** Wrong codes that may come at once before the rate applies. */
  wrongCodesBurst: number;
  codeLifetimeMs: number;
  rejoinMs: number;
}
const PAIRING_LIMITS: PairingLimits = {
  wrongCodesPerMinute: WRONG_CODES_PER_MINUTE, wrongCodesBurst: WRONG_CODES_PER_MINUTE, codeLifetimeMs: CODE_LIFETIME_MS, rejoinMs: REJOIN_MS,
};

export interface RelayOptions {
  /** Where the server's log goes (default: stderr). */
  log?: (line: string) => void;
  /** The phone page's URLs (with the host's code to fill in), as a phone on the network reaches this server. */
  phoneUrls?: () => string[];
  limits?: Partial<PairingLimits>;
}

interface Host {
  socket: WebSocket; code: string; devices: Map<string, Device>;
  /** Codes that have paired a device: one replaced unused still pairs an attempt that matched it before (it waited its turn). */
  spent: Set<string>;
  /** Devices that lost their connection and may pair again with their spent code. */
  rejoin: { code: string; from: string; name: string; until: number }[];
  expiry: ReturnType<typeof setTimeout> | null;
  renew(): void;
}
interface Device {
  socket: WebSocket; id: string; name: string; from: string; code: string; host: Host; dropped: boolean;
  /** Closes it from the server: it leaves its app now, not when the client answers. */
  close(code: number, reason: string): void;
}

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

/** A log for many sources: LOG_PER_SECOND lines a second, the rest counted in the next. */
function throttledLog(log: (line: string) => void): (line: string) => void {
  let logged = 0, since = 0, unlogged = 0;
  return (line) => {
    const now = Date.now();
    if (now - since >= 1000) { since = now; logged = 0; }
    if (logged++ >= LOG_PER_SECOND) { unlogged++; return; }
    log(`${line}${unlogged ? ` (and ${unlogged} more refused)` : ''}`);
    unlogged = 0;
  };
}

export function createTrackerRelay(options: RelayOptions = {}): TrackerRelay {
  const log = options.log ?? ((line: string) => console.error(line));
  const limits = { ...PAIRING_LIMITS, ...options.limits };
  const wss = new WebSocketServer({ noServer: true, maxPayload: MAX_MESSAGE_BYTES });
  const hosts = new Map<string, Host>();
  const gate = new PairingGate(limits.wrongCodesPerMinute, limits.wrongCodesBurst);
  const logUnpaired = throttledLog(log);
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
    if (!allowedHost(req.headers.host)) {
      logUnpaired(`coif relay: refused a connection to the host ${JSON.stringify(req.headers.host ?? '').slice(0, 80)}: only this machine's addresses and localhost are served`);
      refuse(socket, 403, 'Forbidden');
      return;
    }
    // A browser says which page opened the socket: only this server's own pages (the app, the phone page) may.
    // Bridges and trackers are not browsers and send no Origin.
    const origin = req.headers.origin;
    if (origin !== undefined && !sameOrigin(origin, req.headers.host, 'encrypted' in req.socket ? 443 : 80)) {
      logUnpaired(`coif relay: refused a connection from a page of ${JSON.stringify(origin).slice(0, 80)}`);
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
      shut(ws, CLOSE.pairing, 'not local');
      return;
    }
    const announce = () => send(ws, { type: 'code', code: host.code, phoneUrls: (options.phoneUrls?.() ?? []).map((u) => `${u}#code=${host.code}`) });
    const host: Host = {
      socket: ws, code: '', devices: new Map(), spent: new Set(), rejoin: [], expiry: null,
      // A new code: devices paired already stay.
      renew() {
        hosts.delete(host.code);
        host.code = newCode();
        hosts.set(host.code, host);
        if (host.expiry) clearTimeout(host.expiry);
        host.expiry = setTimeout(() => host.renew(), limits.codeLifetimeMs);
        announce();
      },
    };
    host.renew();
    ws.on('message', (data: RawData) => {
      let msg;
      try {
        msg = parseAppMessage(data.toString());
      } catch (e) {
        log(`coif relay: the app sent a message that was refused: ${(e as Error).message}`);
        return;
      }
      switch (msg.type) {
        case 'newCode': host.renew(); break;
        case 'drop': {
          const device = host.devices.get(msg.device);
          if (!device) break;
          device.dropped = true;
          log(`coif relay: device ${device.id} (${device.name}) dropped in the app`);
          device.close(CLOSE.dropped, 'dropped in the app');
          break;
        }
      }
    });
    ws.on('close', () => {
      hosts.delete(host.code);
      if (host.expiry) clearTimeout(host.expiry);
      for (const d of [...host.devices.values()]) d.close(1001, 'the app has closed');
    });
    ws.on('error', (e) => log(`coif relay: app connection: ${e.message}`));
  }

  /** The host a device that lost its connection comes back to with its spent code, from the address it had; its place is used up. */
  function rejoining(hello: HelloMessage, from: string, now: number): Host | null {
    for (const host of hosts.values()) {
      host.rejoin = host.rejoin.filter((r) => r.until > now);
      const i = host.rejoin.findIndex((r) => r.code === hello.code && r.from === from && r.name === hello.name);
      if (i >= 0) { host.rejoin.splice(i, 1); return host; }
    }
    return null;
  }

  function acceptDevice(ws: WebSocket, from: string): void {
    let device: Device | null = null;
    /** The pairing attempt waiting at the gate. */
    let waiting: Attempt | null = null;
    let bad = 0;
    const rate = new RateLimit(MAX_RATE, Date.now());
    let dropped = 0, droppedSince = Date.now();
    const timer = setTimeout(() => {
      if (device || waiting) return;
      log(`coif relay: ${from} did not pair within ${HELLO_TIMEOUT_MS / 1000} s`);
      shut(ws, CLOSE.pairing, 'no hello');
    }, HELLO_TIMEOUT_MS);

    const logDevice = throttledLog(log);
    const reject = (reason: string) => {
      if (device) logDevice(`coif relay: device ${device.id} (${device.name}): ${reason}`);
      else logUnpaired(`coif relay: ${from}: ${reason}`);
      send(ws, { type: 'rejected', reason });
    };

    /** The device leaves its app (once): when the server closes it, or else when its connection closes. */
    const leave = () => {
      if (!device?.host.devices.delete(device.id)) return;
      const { host } = device;
      log(`coif relay: device ${device.id} (${device.name}) left`);
      if (!device.dropped && host.socket.readyState === host.socket.OPEN) {
        host.rejoin.push({ code: device.code, from, name: device.name, until: Date.now() + limits.rejoinMs });
      }
      send(host.socket, { type: 'device', device: device.id, name: device.name, state: 'gone' });
    };
    const close = (code?: number, reason?: string) => { leave(); shut(ws, code, reason); };

    const pair = (host: Host, code: string, name: string) => {
      device = { socket: ws, id: `d${nextDevice++}`, name, from, code, host, dropped: false, close };
      host.devices.set(device.id, device);
      log(`coif relay: device ${device.id} (${device.name}) paired from ${from}`);
      send(ws, { type: 'welcome', device: device.id });
      send(host.socket, { type: 'device', device: device.id, name: device.name, state: 'connected' });
    };

    const hello = (msg: HelloMessage) => {
      clearTimeout(timer);
      // The code is checked against the app's code now, as the user typed it: if it is renewed (its age, "New code") while the attempt waits its turn, it still pairs.
      const matched = hosts.get(msg.code);
      const attempt: Attempt = () => {
        waiting = null;
        if (ws.readyState !== ws.OPEN) return true;
        const host = matched && hosts.get(matched.code) === matched && !matched.spent.has(msg.code) ? matched : undefined;
        if (host) {
          pair(host, msg.code, msg.name);
          host.spent.add(msg.code);
          // The code is spent: the next device needs the next one (unless the app shows another already).
          if (host.code === msg.code) host.renew();
          return true;
        }
        const back = rejoining(msg, from, Date.now());
        if (back) { pair(back, msg.code, msg.name); return true; }
        reject('wrong pairing code');
        shut(ws, CLOSE.pairing, 'wrong code');
        return false;
      };
      waiting = attempt;
      if (gate.request(from, attempt)) return;
      waiting = null;
      reject('this address is pairing another device; try again once it has its answer');
      shut(ws, CLOSE.pairing, 'one pairing at a time');
    };

    ws.on('message', (data: RawData, isBinary: boolean) => {
      // ws goes on reading while a close waits for its answer: a socket being closed has nothing more to say.
      if (ws.readyState !== ws.OPEN) return;
      const now = Date.now();
      // Every message counts against the rate, good or bad: a flood of bad ones is a flood.
      if (!rate.take(now)) {
        dropped++;
        if (now - droppedSince >= 1000) {
          log(`coif relay: ${device ? `device ${device.id} (${device.name})` : from}: ${dropped} messages dropped in ${((now - droppedSince) / 1000).toFixed(1)} s (over ${MAX_RATE} a second)`);
          if (dropped / ((now - droppedSince) / 1000) > FLOOD) close(CLOSE.tooFast, 'far too many messages');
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
        if (++bad >= 50) close(CLOSE.protocol, 'too many malformed messages');
        return;
      }
      if (waiting) { reject('wait for the answer to the pairing code'); return; }
      if (!device) {
        if (msg.type !== 'hello') { reject('pair first: send {"type":"hello","code":"<the code the app shows>"}'); shut(ws, CLOSE.pairing, 'not paired'); return; }
        hello(msg);
        return;
      }
      if (msg.type !== 'pose') { reject('already paired'); return; }
      send(device.host.socket, { ...msg, device: device.id });
    });
    ws.on('error', (e) => {
      log(`coif relay: ${device ? `device ${device.id}` : from}: ${e.message}`);
      // ws has sent its own close (1009 for a message over MAX_MESSAGE_BYTES, 1002 for a bad frame) and reads no more.
      close();
    });
    ws.on('close', () => {
      clearTimeout(timer);
      if (waiting) gate.cancel(from, waiting);
      leave();
    });
  }

  return {
    attach(server) {
      server.on('upgrade', onUpgrade);
      servers.push(server);
    },
    close() {
      gate.close();
      for (const host of hosts.values()) if (host.expiry) clearTimeout(host.expiry);
      for (const server of servers) server.off('upgrade', onUpgrade);
      for (const c of wss.clients) c.terminate();
      wss.close();
    },
  };
}

/** Closes `ws` from the server, and cuts its connection if the client has not answered the close within CLOSE_GRACE_MS. */
function shut(ws: WebSocket, code?: number, reason?: string): void {
  ws.close(code, reason);
  const cut = setTimeout(() => ws.terminate(), CLOSE_GRACE_MS);
  ws.once('close', () => clearTimeout(cut));
}

/** Answers an upgrade with an HTTP error and closes it once the reply is out, whatever the client does. */
function refuse(socket: Duplex, status: number, text: string): void {
  socket.once('finish', () => socket.destroy());
  socket.end(`HTTP/1.1 ${status} ${text}\r\nConnection: close\r\nContent-Length: 0\r\n\r\n`);
}

