/**
 * `coif bridge opentrack`: listens for OpenTrack's "UDP over network" output
 * and streams its poses to the app through the tracker relay
 * (src/server/tracker-relay.ts), paired by the code the app shows. The newest
 * pose is sent, at most --rate a second; a dropped connection is retried with
 * backoff and paired again. The conversion is in src/input/opentrack-pose.ts.
 */
import { createSocket, type Socket } from 'node:dgram';
import { isIPv4 } from 'node:net';
import { parseArgs } from 'node:util';
import WebSocket from 'ws';
import { CLOSE, CODE_DIGITS, MAX_RATE, parseDeviceMessage, type Role } from '../input/tracker-protocol.ts';
import { parseOpenTrackPacket } from '../input/opentrack-pose.ts';
import { UsageError } from './usage-error.ts';

const DEFAULTS = { server: 'ws://127.0.0.1:5173/relay', port: 4242, listen: '127.0.0.1', role: 'head' as Role, name: 'OpenTrack', rate: 120 };
/** Reconnection backoff, ms: doubles from the first to the last. */
const RETRY_MS = [500, 10_000] as const;
/** Invalid datagrams are reported at most this often, ms. */
const WARN_EVERY_MS = 5000;
/** Poses queued on a stalled connection beyond this many bytes are dropped: they would arrive stale. */
const MAX_BUFFERED = 64 * 1024;

export const BRIDGE_USAGE = `usage: coif bridge opentrack --code CODE [--server URL] [--port N] [--listen ADDR] [--role head|tool] [--name NAME] [--rate N]
  relays OpenTrack's "UDP over network" output (its Output setting) to the app
  --code CODE     the pairing code the app shows (${CODE_DIGITS} digits)
  --server URL    the app's tracker relay, ws:// or wss:// (default ${DEFAULTS.server}; a bare ws://HOST:PORT means its /relay)
  --port N        the UDP port OpenTrack sends to (default ${DEFAULTS.port})
  --listen ADDR   the IPv4 address to listen on (default ${DEFAULTS.listen}; 0.0.0.0 for OpenTrack on another machine)
  --role ROLE     head (the head turns with it; default) or tool
  --name NAME     the name the app shows for it (default ${DEFAULTS.name})
  --rate N        poses sent a second at most, 1 to ${MAX_RATE} (default ${DEFAULTS.rate}; OpenTrack sends about 250)`;

export interface OpenTrackBridgeOptions {
  /** The app's pairing code. */
  code: string;
  /** The relay's URL, ws:// or wss://, with its path (/relay). */
  server: string;
  /** UDP port to listen on; 0 picks a free one. */
  port: number;
  /** IPv4 address to listen on. */
  listen: string;
  role: Role;
  /** Shown in the app. */
  name: string;
  /** Poses a second, at most. */
  rate: number;
  /** Where the "paired" lines go (default: nowhere). */
  print?: (line: string) => void;
  /** Where warnings go (default: stderr). */
  warn?: (line: string) => void;
  /** Stops the bridge; before the first pairing, startOpenTrackBridge then rejects. */
  signal?: AbortSignal;
}

export interface OpenTrackBridge {
  /** The UDP port it listens on. */
  readonly udpPort: number;
  /** The relay's id for this device, from the latest pairing. */
  readonly device: string;
  /** Resolves once close() is done; rejects with a BridgeError if the app drops the device or the relay refuses the code on a later pairing. */
  stopped: Promise<void>;
  close(): Promise<void>;
}

/** The bridge cannot go on: the relay refused it, or cannot be reached, or the port is taken. */
export class BridgeError extends Error {
  override name = 'BridgeError';
}

/** The options after `coif bridge opentrack`, checked; throws UsageError naming the option. */
export function parseBridgeOptions(argv: string[]): OpenTrackBridgeOptions | 'help' {
  let values;
  try {
    ({ values } = parseArgs({
      args: argv,
      options: {
        code: { type: 'string' }, server: { type: 'string' }, port: { type: 'string' }, listen: { type: 'string' },
        role: { type: 'string' }, name: { type: 'string' }, rate: { type: 'string' }, help: { type: 'boolean', short: 'h' },
      },
      strict: true, allowPositionals: false,
    }));
  } catch (e) {
    throw new UsageError(`${(e as Error).message}`);
  }
  if (values.help) return 'help';
  const code = values.code;
  if (code === undefined) throw new UsageError(`--code is required: the pairing code the app shows`);
  if (!new RegExp(`^\\d{${CODE_DIGITS}}$`).test(code)) throw new UsageError(`--code must be the ${CODE_DIGITS} digits the app shows (got "${code}")`);
  const role = values.role ?? DEFAULTS.role;
  if (role !== 'head' && role !== 'tool') throw new UsageError(`--role must be head or tool (got "${role}")`);
  const listen = values.listen ?? DEFAULTS.listen;
  if (!isIPv4(listen)) throw new UsageError(`--listen must be an IPv4 address such as 127.0.0.1 or 0.0.0.0 (got "${listen}")`);
  const name = values.name ?? DEFAULTS.name;
  try {
    // The relay's own rule for names, so one it would refuse is refused here.
    parseDeviceMessage(JSON.stringify({ type: 'hello', code, name }));
  } catch (e) {
    throw new UsageError(`--${(e as Error).message} (got "${name}")`);
  }
  return {
    code, role, listen, name,
    server: relayUrl(values.server ?? DEFAULTS.server),
    port: integer(values.port, 'port', 1, 65535, DEFAULTS.port),
    rate: integer(values.rate, 'rate', 1, MAX_RATE, DEFAULTS.rate),
  };
}

function integer(v: string | undefined, name: string, min: number, max: number, fallback: number): number {
  if (v === undefined) return fallback;
  const n = Number(v);
  if (v.trim() === '' || !Number.isInteger(n) || n < min || n > max) throw new UsageError(`--${name} must be an integer between ${min} and ${max} (got "${v}")`);
  return n;
}

/** The relay's URL from --server: ws:// or wss://, /relay where no path is given. */
function relayUrl(v: string): string {
  let url;
  try {
    url = new URL(v);
  } catch {
    throw new UsageError(`--server must be a URL such as ${DEFAULTS.server} (got "${v}")`);
  }
  if (url.protocol !== 'ws:' && url.protocol !== 'wss:') throw new UsageError(`--server must be a ws:// or wss:// URL (got "${v}")`);
  if (url.pathname === '/') url.pathname = '/relay';
  return url.href;
}

/** Counts events and warns of them at most once every WARN_EVERY_MS, with the latest reason. */
function throttledWarning(warn: (line: string) => void, what: string) {
  let count = 0, reason = '', last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const flush = () => {
    timer = null;
    if (count === 0) return;
    warn(`coif bridge: ${count} ${what} (${reason})`);
    count = 0;
    last = performance.now();
  };
  return {
    add(why: string) {
      count++;
      reason = why;
      if (timer) return;
      const wait = last + WARN_EVERY_MS - performance.now();
      if (wait <= 0) flush();
      else timer = setTimeout(flush, wait);
    },
    /** Reports what is still counted, now. */
    end() {
      if (timer) clearTimeout(timer);
      flush();
    },
  };
}

function bindUdp(listen: string, port: number): Promise<Socket> {
  return new Promise((resolve, reject) => {
    const udp = createSocket('udp4');
    const refused = (e: Error) => {
      udp.close();
      reject(new BridgeError(`cannot listen on udp ${listen}:${port}: ${e.message}`));
    };
    udp.once('error', refused);
    udp.bind(port, listen, () => { udp.off('error', refused); resolve(udp); });
  });
}

/**
 * Listens on UDP and pairs with the relay. Resolves once paired; rejects with
 * a BridgeError when the code is refused, the relay cannot be reached or the port is taken.
 */
export async function startOpenTrackBridge(options: OpenTrackBridgeOptions): Promise<OpenTrackBridge> {
  const { code, server, role, name, rate, listen } = options;
  const print = options.print ?? (() => {});
  const warn = options.warn ?? ((line: string) => process.stderr.write(line + '\n'));
  const udp = await bindUdp(listen, options.port);
  const udpPort = udp.address().port;
  udp.on('error', (e) => warn(`coif bridge: udp ${listen}:${udpPort}: ${e.message}`));

  const invalid = throttledWarning(warn, `invalid datagram(s) dropped on udp ${listen}:${udpPort}`);
  const refused = throttledWarning(warn, 'pose(s) refused by the relay');
  let socket: WebSocket | null = null;
  let paired = false, everPaired = false, closing = false;
  let retry: number = RETRY_MS[0];
  let reconnect: ReturnType<typeof setTimeout> | null = null;
  let device = '';
  let firstPairing!: { resolve(): void; reject(e: Error): void };
  const ready = new Promise<void>((resolve, reject) => { firstPairing = { resolve, reject }; });
  let ended!: { resolve(): void; reject(e: Error): void };
  const stopped = new Promise<void>((resolve, reject) => { ended = { resolve, reject }; });
  // Whoever never waits on `stopped` must not see an unhandled rejection.
  stopped.catch(() => {});

  // The newest pose waits here until the rate allows it; older ones are dropped unsent.
  const interval = 1000 / rate;
  let latest: string | null = null, lastSent = -Infinity;
  let sendTimer: ReturnType<typeof setTimeout> | null = null;
  const sendLatest = () => {
    sendTimer = null;
    const wait = lastSent + interval - performance.now();
    // Timers may fire up to a millisecond early: wait out the rest, or the relay would drop some.
    if (wait > 0) { sendTimer = setTimeout(sendLatest, Math.ceil(wait)); return; }
    const line = latest;
    latest = null;
    if (line === null || !paired || socket?.readyState !== WebSocket.OPEN || socket.bufferedAmount > MAX_BUFFERED) return;
    socket.send(line);
    lastSent = performance.now();
  };

  udp.on('message', (buf) => {
    // The time it came is the time of the reading, near enough (OpenTrack sends none).
    const t = performance.timeOrigin + performance.now();
    let line;
    try {
      const { p, q } = parseOpenTrackPacket(buf);
      line = JSON.stringify({ type: 'pose', sensor: 'opentrack', role, t, q, p });
      // The relay's own check (a position beyond its range), so what it would refuse is dropped here.
      parseDeviceMessage(line);
    } catch (e) {
      invalid.add((e as Error).message);
      return;
    }
    latest = line;
    if (!sendTimer) sendLatest();
  });

  let shut: Promise<void> | null = null;
  const shutDown = () => (shut ??= closeAll());
  const closeAll = async () => {
    closing = true;
    options.signal?.removeEventListener('abort', abort);
    paired = false;
    if (reconnect) clearTimeout(reconnect);
    if (sendTimer) clearTimeout(sendTimer);
    invalid.end();
    refused.end();
    const ws = socket;
    socket = null;
    await Promise.all([
      new Promise<void>((resolve) => {
        if (!ws || ws.readyState === WebSocket.CLOSED) { resolve(); return; }
        ws.once('close', () => resolve());
        if (ws.readyState === WebSocket.OPEN) ws.close(1000, 'bridge closed');
        else ws.terminate();
      }),
      new Promise<void>((resolve) => udp.close(() => resolve())),
    ]);
  };
  /** Stops for good: the error goes to whoever waits for the first pairing, or on `stopped`. */
  const fail = (e: BridgeError) => {
    if (closing) return;
    void shutDown().then(() => (everPaired ? ended.reject(e) : firstPairing.reject(e)));
  };

  const connect = () => {
    reconnect = null;
    const ws = new WebSocket(server, { handshakeTimeout: 5000 });
    socket = ws;
    let rejection: string | null = null, error: string | null = null;
    ws.on('open', () => ws.send(JSON.stringify({ type: 'hello', code, name })));
    ws.on('message', (data) => {
      let msg: { type?: unknown; device?: unknown; reason?: unknown };
      try { msg = JSON.parse(data.toString()); } catch { return; }
      if (msg.type === 'welcome') {
        paired = everPaired = true;
        retry = RETRY_MS[0];
        device = String(msg.device);
        print(`coif bridge: paired with the app as device ${device}; listening for OpenTrack on udp ${listen}:${udpPort}`);
        firstPairing.resolve();
      } else if (msg.type === 'rejected') {
        const reason = String(msg.reason);
        if (paired) refused.add(reason);
        else rejection = reason;
      }
    });
    ws.on('error', (e) => { error = e.message; });
    ws.on('close', (status, why) => {
      const wasPaired = paired;
      paired = false;
      if (closing || ws !== socket) return;
      socket = null;
      if (status === CLOSE.dropped) {
        fail(new BridgeError('the app dropped this device (Head panel → Drop): pair again with the code it shows'));
        return;
      }
      if (status === CLOSE.pairing) {
        const after = everPaired ? '; the app may show a new code: run the bridge again with it' : '';
        fail(new BridgeError(`the relay refused the pairing code ${code} (${rejection ?? (why.toString() || 'no reason given')})${after}`));
        return;
      }
      // A relay that cannot be reached at the start is most likely a wrong --server: say so rather than wait.
      if (!everPaired) {
        fail(new BridgeError(`cannot reach the relay at ${server}: ${error ?? `closed (${status})`}`));
        return;
      }
      const cause = error ?? `closed ${status}${why.length ? `: ${why.toString()}` : ''}`;
      warn(`coif bridge: ${wasPaired ? 'lost the relay' : 'cannot reach the relay'} (${cause}); trying again in ${retry / 1000} s`);
      reconnect = setTimeout(connect, retry);
      retry = Math.min(retry * 2, RETRY_MS[1]);
    });
  };

  const close = async () => {
    await shutDown();
    ended.resolve();
  };
  const abort = () => { if (everPaired) void close(); else fail(new BridgeError('stopped before the relay paired it')); };
  if (options.signal?.aborted) abort();
  else {
    options.signal?.addEventListener('abort', abort, { once: true });
    connect();
  }
  await ready;
  return { udpPort, get device() { return device; }, stopped, close };
}

/** `coif bridge opentrack …`: runs until Ctrl+C; the exit code. */
export async function bridgeCommand(argv: string[], print: (line: string) => void, warn: (line: string) => void): Promise<number> {
  const [kind, ...rest] = argv;
  if (kind === '--help' || kind === '-h') { print(BRIDGE_USAGE); return 0; }
  if (kind !== 'opentrack') throw new UsageError(`${kind === undefined ? 'name the bridge' : `unknown bridge "${kind}"`}: the only one is "opentrack"`);
  const options = parseBridgeOptions(rest);
  if (options === 'help') { print(BRIDGE_USAGE); return 0; }
  const stopping = new AbortController();
  const stop = () => stopping.abort();
  process.once('SIGINT', stop);
  process.once('SIGTERM', stop);
  try {
    const bridge = await startOpenTrackBridge({ ...options, print, warn, signal: stopping.signal });
    await bridge.stopped;
    print('coif bridge: closed');
    return 0;
  } catch (e) {
    if (!(e instanceof BridgeError)) throw e;
    if (stopping.signal.aborted) { print('coif bridge: closed'); return 0; }
    warn(`coif: ${e.message}`);
    return 1;
  } finally {
    process.off('SIGINT', stop);
    process.off('SIGTERM', stop);
  }
}
