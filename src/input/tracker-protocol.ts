/**
 * The tracker protocol: JSON text messages over a WebSocket to the app's
 * server, at ws://HOST:PORT/relay (wss:// where the server runs HTTPS).
 * Any 6-DOF device (a phone, a Polhemus or OptiTrack rig, OpenTrack through
 * `coif bridge opentrack`) speaks it; docs/tracker-protocol.md describes it for
 * people writing a bridge. Both the server and the app check every message
 * with the parsers here, so a bad one is refused with a reason that names the field.
 *
 * A device's first message pairs it with the app that shows the code:
 *   {"type":"hello","code":"123456","name":"OptiTrack bridge"}
 * then it streams poses, at most MAX_RATE a second:
 *   {"type":"pose","sensor":"rigid-1","role":"tool","t":1765670400000.25,
 *    "q":[0,0,0,1],"p":[0.1,1.2,-0.3],"buttons":{"apply":true}}
 * role "head": the sensor on the physical head (the rotor); "tool": the styling tool.
 * q: orientation, x y z w (normalised here); p: position, metres, y up; optional
 * for a head sensor that has none (a phone). t: the sender's clock, ms since the
 * epoch (for latency). buttons: apply, select, modifier; missing ones are up.
 */
import type { Vec3 } from '../core/vec3.ts';
import type { Buttons, Quat } from './pose.ts';

/** The server refuses a message longer than this, in bytes. */
export const MAX_MESSAGE_BYTES = 1024;
/** Poses a second one device may send; more are dropped (and a device far over it is closed). */
export const MAX_RATE = 250;
/** A device that has not paired within this long is closed, ms. */
export const HELLO_TIMEOUT_MS = 5000;
/** Digits in a pairing code. */
export const CODE_DIGITS = 6;
/** A code that has paired no device is replaced after this long, ms. */
export const CODE_LIFETIME_MS = 5 * 60_000;
/** A device that lost its connection may pair again with its spent code, from the same address, for this long, ms. */
export const REJOIN_MS = 2 * 60_000;
/** Wrong codes the server checks a minute, from all devices together (the rest wait their turn). */
export const WRONG_CODES_PER_MINUTE = 6;

/** WebSocket close codes the server uses. */
export const CLOSE = { pairing: 4001, protocol: 4002, dropped: 4003, tooFast: 4008, replaced: 4009 } as const;

export type Role = 'head' | 'tool';

export interface HelloMessage { type: 'hello'; code: string; name: string }
export interface PoseMessage {
  type: 'pose';
  sensor: string;
  role: Role;
  t: number;
  q: Quat;
  p?: Vec3;
  buttons: Buttons;
}
export type DeviceMessage = HelloMessage | PoseMessage;

/** From the app (the host) to the server: a fresh code, or drop a paired device. */
export type AppMessage = { type: 'newCode' } | { type: 'drop'; device: string };

/** From the server to the app (the host). `device` is the server's id for a paired device. */
export type HostMessage =
  | { type: 'code'; code: string; phoneUrls: string[] }
  | { type: 'device'; device: string; name: string; state: 'connected' | 'gone' }
  | (PoseMessage & { device: string })
  | { type: 'rejected'; reason: string };

/** A message that breaks the protocol; the message says which field and why. */
export class ProtocolError extends Error {}

function fail(field: string, why: string): never {
  throw new ProtocolError(`${field}: ${why}`);
}

function object(v: unknown, field: string): Record<string, unknown> {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) fail(field, 'must be an object');
  return v as Record<string, unknown>;
}

function finite(v: unknown, field: string, limit: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) fail(field, 'must be a finite number');
  if (Math.abs(v) > limit) fail(field, `must be within ±${limit}`);
  return v;
}

function numbers(v: unknown, n: number, field: string, limit: number): number[] {
  if (!Array.isArray(v) || v.length !== n) fail(field, `must be an array of ${n} numbers`);
  return v.map((x, i) => finite(x, `${field}[${i}]`, limit));
}

function text(v: unknown, field: string, max: number): string {
  if (typeof v !== 'string' || v.length === 0 || v.length > max) fail(field, `must be a string of 1 to ${max} characters`);
  // Names are shown in the app and written to the server's log: printable characters only.
  for (let i = 0; i < v.length; i++) {
    const c = v.charCodeAt(i);
    if (c < 0x20 || c === 0x7f) fail(field, 'must not contain control characters');
  }
  return v;
}

function json(raw: string): Record<string, unknown> {
  if (raw.length > MAX_MESSAGE_BYTES) fail('message', `longer than ${MAX_MESSAGE_BYTES} bytes`);
  let v: unknown;
  try {
    v = JSON.parse(raw);
  } catch {
    fail('message', 'not JSON');
  }
  return object(v, 'message');
}

/** A unit quaternion from four numbers, or an error where they are (nearly) zero. */
function unitQuat(v: unknown, field: string): Quat {
  const [x, y, z, w] = numbers(v, 4, field, 1e3);
  const len = Math.hypot(x, y, z, w);
  if (!(len > 1e-6)) fail(field, 'must not be zero');
  return [x / len, y / len, z / len, w / len];
}

function buttons(v: unknown): Buttons {
  if (v === undefined) return { apply: false, select: false, modifier: false };
  const b = object(v, 'buttons');
  const out = { apply: false, select: false, modifier: false };
  for (const [k, x] of Object.entries(b)) {
    if (!(k in out)) fail(`buttons.${k}`, 'is not a button (apply, select, modifier)');
    if (typeof x !== 'boolean') fail(`buttons.${k}`, 'must be true or false');
    out[k as keyof Buttons] = x;
  }
  return out;
}

/** A device's message, checked; throws ProtocolError. */
export function parseDeviceMessage(raw: string): DeviceMessage {
  const m = json(raw);
  switch (m.type) {
    case 'hello': {
      const code = m.code;
      if (typeof code !== 'string' || !new RegExp(`^\\d{${CODE_DIGITS}}$`).test(code)) fail('code', `must be ${CODE_DIGITS} digits`);
      return { type: 'hello', code, name: m.name === undefined ? 'device' : text(m.name, 'name', 60) };
    }
    case 'pose': {
      const role = m.role;
      if (role !== 'head' && role !== 'tool') fail('role', 'must be "head" or "tool"');
      const pose: PoseMessage = {
        type: 'pose', sensor: m.sensor === undefined ? role : text(m.sensor, 'sensor', 40), role,
        t: finite(m.t, 't', 1e14), q: unitQuat(m.q, 'q'), buttons: buttons(m.buttons),
      };
      // Positions beyond 100 m are no tracker's reading.
      if (m.p !== undefined) pose.p = numbers(m.p, 3, 'p', 100) as Vec3;
      return pose;
    }
    default:
      fail('type', 'must be "hello" or "pose"');
  }
}

/** A message from the server to the app, checked; throws ProtocolError. */
export function parseHostMessage(raw: string): HostMessage {
  const m = json(raw);
  switch (m.type) {
    case 'code': {
      if (typeof m.code !== 'string' || !/^\d+$/.test(m.code)) fail('code', 'must be digits');
      const urls = Array.isArray(m.phoneUrls) ? m.phoneUrls.filter((u): u is string => typeof u === 'string' && /^https?:\/\//.test(u)) : [];
      return { type: 'code', code: m.code, phoneUrls: urls };
    }
    case 'device':
      if (m.state !== 'connected' && m.state !== 'gone') fail('state', 'must be "connected" or "gone"');
      return { type: 'device', device: text(m.device, 'device', 40), name: text(m.name, 'name', 60), state: m.state };
    case 'pose': {
      const device = text(m.device, 'device', 40);
      return { ...(parseDeviceMessage(raw) as PoseMessage), device };
    }
    case 'rejected':
      return { type: 'rejected', reason: text(m.reason, 'reason', 200) };
    default:
      fail('type', 'is not a message the server sends');
  }
}

/** A message from the app to the server, checked; throws ProtocolError. */
export function parseAppMessage(raw: string): AppMessage {
  const m = json(raw);
  switch (m.type) {
    case 'newCode': return { type: 'newCode' };
    case 'drop': return { type: 'drop', device: text(m.device, 'device', 40) };
    default: fail('type', 'must be "newCode" or "drop"');
  }
}

/**
 * A token bucket: `take()` is false once more than `rate` a second (with a
 * burst of a fifth of a second's worth, unless given) have come. Times in ms.
 */
export class RateLimit {
  private tokens: number;
  private last: number;
  constructor(private readonly rate: number, now: number, private readonly burst = Math.max(1, rate / 5)) {
    this.tokens = this.burst;
    this.last = now;
  }

  take(now: number): boolean {
    this.tokens = Math.min(this.burst, this.tokens + ((now - this.last) / 1000) * this.rate);
    this.last = now;
    if (this.tokens < 1) return false;
    this.tokens -= 1;
    return true;
  }

  /** Gives back a token taken for something that turned out to cost nothing. */
  refund(): void {
    this.tokens = Math.min(this.burst, this.tokens + 1);
  }

  /** How long until `take()` can succeed, ms (0: now). */
  waitMs(now: number): number {
    const tokens = Math.min(this.burst, this.tokens + ((now - this.last) / 1000) * this.rate);
    return tokens >= 1 ? 0 : ((1 - tokens) / this.rate) * 1000;
  }
}
