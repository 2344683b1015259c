import { createServer, type Server } from 'node:http';
import { createServer as createTcpServer, connect, type AddressInfo, type Socket as TcpSocket } from 'node:net';
import { createSocket } from 'node:dgram';
import { afterAll, afterEach, beforeEach, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { createTrackerRelay, type TrackerRelay } from '../../src/server/tracker-relay.ts';
import { parseHostMessage, type HostMessage } from '../../src/input/tracker-protocol.ts';
import { parseOpenTrackPacket } from '../../src/input/opentrack-pose.ts';
import { parseBridgeOptions, startOpenTrackBridge, type OpenTrackBridge, type OpenTrackBridgeOptions } from '../../src/cli/bridge-command.ts';
import { fails } from './run-coif.ts';

/** An OpenTrack packet: TX TY TZ (cm), Yaw Pitch Roll (degrees). */
function packet(...v: number[]): Buffer {
  const buf = Buffer.alloc(8 * v.length);
  v.forEach((x, i) => buf.writeDoubleLE(x, i * 8));
  return buf;
}

/** The app's end: every message from the relay, taken in order by what it matches. */
class Host {
  private readonly inbox: HostMessage[] = [];
  private wake = () => {};
  constructor(readonly ws: WebSocket) {
    ws.on('message', (d) => { this.inbox.push(parseHostMessage(String(d))); this.wake(); });
  }

  /** The first message waiting that matches, or the next to come; fails after `ms`. */
  async next<T extends HostMessage['type']>(type: T, ms = 2000): Promise<Extract<HostMessage, { type: T }>> {
    const end = Date.now() + ms;
    for (;;) {
      const i = this.inbox.findIndex((m) => m.type === type);
      if (i >= 0) return this.inbox.splice(i, 1)[0] as Extract<HostMessage, { type: T }>;
      if (Date.now() > end) throw new Error(`no "${type}" message within ${ms} ms`);
      await new Promise<void>((resolve) => { this.wake = resolve; setTimeout(resolve, 20); });
    }
  }

  count(type: HostMessage['type']): number {
    return this.inbox.filter((m) => m.type === type).length;
  }
}

let http: Server, relay: TrackerRelay, host: Host, code: string, relayPort: number;
const relayLog: string[] = [];
const udp = createSocket('udp4');
const send = (port: number, buf: Buffer) => new Promise<void>((resolve, reject) => udp.send(buf, port, '127.0.0.1', (e) => (e ? reject(e) : resolve())));
const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));
const bridges: OpenTrackBridge[] = [];

async function bridge(extra: Partial<OpenTrackBridgeOptions> = {}, lines: string[] = []): Promise<OpenTrackBridge> {
  const b = await startOpenTrackBridge({
    code, server: `ws://127.0.0.1:${relayPort}/relay`, port: 0, listen: '127.0.0.1', role: 'head', name: 'OpenTrack', rate: 250,
    print: (l) => lines.push(l), warn: (l) => lines.push(l), ...extra,
  });
  bridges.push(b);
  return b;
}

beforeEach(async () => {
  relayLog.length = 0;
  http = createServer();
  relay = createTrackerRelay({ log: (line) => relayLog.push(line) });
  relay.attach(http);
  await new Promise<void>((resolve) => http.listen(0, '127.0.0.1', resolve));
  relayPort = (http.address() as AddressInfo).port;
  host = new Host(new WebSocket(`ws://127.0.0.1:${relayPort}/relay?host`));
  code = (await host.next('code')).code;
});

afterEach(async () => {
  await Promise.all(bridges.splice(0).map((b) => b.close()));
  host.ws.close();
  relay.close();
  http.closeAllConnections();
  await new Promise((resolve) => http.close(resolve));
});

afterAll(() => udp.close());

describe('coif bridge opentrack', () => {
  it('pairs and relays OpenTrack poses, converted', async () => {
    const lines: string[] = [];
    const b = await bridge({ role: 'tool', name: 'Head rig' }, lines);
    expect(lines).toEqual([`coif bridge: paired with the app as device ${b.device}; listening for OpenTrack on udp 127.0.0.1:${b.udpPort}`]);
    expect(await host.next('device')).toEqual({ type: 'device', device: b.device, name: 'Head rig', state: 'connected' });

    const buf = packet(10, -20, 35, 90, 30, -15);
    await send(b.udpPort, buf);
    const pose = await host.next('pose');
    const want = parseOpenTrackPacket(buf);
    expect(pose).toMatchObject({ device: b.device, sensor: 'opentrack', role: 'tool' });
    pose.p!.forEach((x, i) => expect(x).toBeCloseTo(want.p[i], 12));
    pose.q.forEach((x, i) => expect(x).toBeCloseTo(want.q[i], 12));
    expect(Math.abs(pose.t - Date.now())).toBeLessThan(1000);
  });

  it('drops invalid datagrams and reports them with the reason', async () => {
    const lines: string[] = [];
    const b = await bridge({}, lines);
    await send(b.udpPort, Buffer.alloc(47));
    await send(b.udpPort, packet(0, 0, 0, NaN, 0, 0));
    await send(b.udpPort, packet(0, 0, 0, 0, 0, 0, 0));
    // 2 km away: the relay would refuse it, so the bridge drops it.
    await send(b.udpPort, packet(200_000, 0, 0, 0, 0, 0));
    await send(b.udpPort, packet(1, 0, 0, 0, 0, 0));
    // The first pose to come is the valid one sent last.
    expect((await host.next('pose')).p![0]).toBeCloseTo(-0.01, 12);
    expect(host.count('pose')).toBe(0);
    // The first is reported at once, the rest together (here when it closes; else 5 s later).
    expect(lines[1]).toBe('coif bridge: 1 invalid datagram(s) dropped on udp 127.0.0.1:' + b.udpPort + ' (an OpenTrack packet is 48 bytes (got 47))');
    await b.close();
    expect(lines[2]).toMatch(/: 3 invalid datagram\(s\) dropped .*\(p\[0\]: must be within ±100\)$/);
  });

  it('sends the newest pose, at most --rate a second', async () => {
    const b = await bridge({ rate: 5 });
    for (let i = 1; i <= 10; i++) await send(b.udpPort, packet(i, 0, 0, 0, 0, 0));
    expect((await host.next('pose')).p![0]).toBeCloseTo(-0.01, 12);
    // The next may go 200 ms after the first: the newest by then, the others unsent.
    expect((await host.next('pose', 400)).p![0]).toBeCloseTo(-0.1, 12);
    await sleep(100);
    expect(host.count('pose')).toBe(0);
  });

  it('reconnects and pairs again when the connection drops', async () => {
    // A TCP proxy in front of the relay, to cut the bridge off while the app stays.
    const links = new Set<TcpSocket>();
    const proxy = createTcpServer((c) => {
      const s = connect(relayPort, '127.0.0.1');
      c.pipe(s).pipe(c);
      links.add(c);
      for (const x of [c, s]) { x.on('error', () => {}); x.on('close', () => { c.destroy(); s.destroy(); links.delete(c); }); }
    });
    await new Promise<void>((resolve) => proxy.listen(0, '127.0.0.1', resolve));
    try {
      const lines: string[] = [];
      const b = await bridge({ server: `ws://127.0.0.1:${(proxy.address() as AddressInfo).port}/relay` }, lines);
      const first = b.device;
      await host.next('device');
      for (const c of links) c.destroy();
      expect(await host.next('device')).toMatchObject({ device: first, state: 'gone' });
      const again = await host.next('device');
      expect(again).toMatchObject({ state: 'connected' });
      expect(again.device).not.toBe(first);
      // The welcome and the app's notice go out together: either may come first.
      await expect.poll(() => b.device).toBe(again.device);
      expect(lines[1]).toMatch(/^coif bridge: lost the relay \(closed 1006\); trying again in 0\.5 s$/);
      expect(lines[2]).toMatch(new RegExp(`paired with the app as device ${b.device};`));
      await send(b.udpPort, packet(0, 0, 0, 0, 0, 0));
      expect((await host.next('pose')).device).toBe(b.device);
      await b.close();
    } finally {
      for (const c of links) c.destroy();
      await new Promise((resolve) => proxy.close(resolve));
    }
  });

  it('stops, saying why, when the app drops it', async () => {
    const b = await bridge();
    await host.next('device');
    host.ws.send(JSON.stringify({ type: 'drop', device: b.device }));
    await expect(b.stopped).rejects.toThrow('the app dropped this device (Head panel → Drop): pair again with the code it shows');
  });

  it('stops when the relay refuses the code', async () => {
    const wrong = String((Number(code) + 1) % 1e6).padStart(6, '0');
    await expect(bridge({ code: wrong })).rejects.toThrow(`the relay refused the pairing code ${wrong} (wrong pairing code)`);
    expect(relayLog.join('\n')).toContain('wrong pairing code');
  });

  it('says when the relay cannot be reached', async () => {
    const closed = createServer();
    await new Promise<void>((resolve) => closed.listen(0, '127.0.0.1', resolve));
    const port = (closed.address() as AddressInfo).port;
    await new Promise((resolve) => closed.close(resolve));
    await expect(bridge({ server: `ws://127.0.0.1:${port}/relay` })).rejects.toThrow(/cannot reach the relay at ws:\/\/127\.0\.0\.1:\d+\/relay: .*ECONNREFUSED/);
  });

  it('checks every option, naming it', () => {
    const bad = (args: string[]) => () => parseBridgeOptions(['--code', '123456', ...args]);
    expect(parseBridgeOptions(['--code', '012345'])).toEqual({
      code: '012345', server: 'ws://127.0.0.1:5173/relay', port: 4242, listen: '127.0.0.1', role: 'head', name: 'OpenTrack', rate: 120,
    });
    expect((parseBridgeOptions(['--code', '012345', '--server', 'wss://studio.local:8443']) as OpenTrackBridgeOptions).server).toBe('wss://studio.local:8443/relay');
    expect(() => parseBridgeOptions([])).toThrow(/--code is required/);
    expect(bad(['--code', '12345a'])).toThrow(/--code must be the 6 digits the app shows \(got "12345a"\)/);
    expect(bad(['--server', 'http://127.0.0.1:5173/relay'])).toThrow(/--server must be a ws:\/\/ or wss:\/\/ URL/);
    expect(bad(['--server', 'relay'])).toThrow(/--server must be a URL/);
    expect(bad(['--port', '0'])).toThrow(/--port must be an integer between 1 and 65535 \(got "0"\)/);
    expect(bad(['--port', '4242.5'])).toThrow(/--port must be an integer/);
    expect(bad(['--listen', 'localhost'])).toThrow(/--listen must be an IPv4 address/);
    expect(bad(['--role', 'hand'])).toThrow(/--role must be head or tool \(got "hand"\)/);
    expect(bad(['--name', ''])).toThrow(/--name: must be a string of 1 to 60 characters/);
    expect(bad(['--rate', '251'])).toThrow(/--rate must be an integer between 1 and 250/);
    expect(bad(['--verbose'])).toThrow(/Unknown option '--verbose'/);
  });

  it('exits with 2 and names the option for a bad code', async () => {
    const r = await fails('bridge', 'opentrack', '--code', '12');
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/--code must be the 6 digits/);
  });
});
