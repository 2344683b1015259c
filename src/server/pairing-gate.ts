/**
 * The gate every pairing attempt passes before its code is checked. Wrong
 * codes are a budget of all devices together (WRONG_CODES_PER_MINUTE): many
 * addresses do not multiply the guesses, so with one code open at a time,
 * guessing one of 10^6 takes about 10^6 / 6 minutes (some 116 days) on
 * average, and each code lasts minutes. A right code costs nothing.
 *
 * Under a flood the attempts wait their turn rather than being refused, so a
 * device with the right code still gets through: one attempt may wait per
 * address, and turns go round the address groups (an IPv4 /24, an IPv6 /64,
 * this machine), then round the addresses of a group. A guesser with many
 * addresses in other groups delays a device by one turn per group; only
 * addresses in the device's own group (the same LAN) delay it by one turn
 * each. That is the trade-off of a budget that holds for everyone together:
 * without it, every address would bring its own guesses.
 * Paired devices never pass here: a flood of guesses does not touch them.
 */
import { isIPv4, isIPv6 } from 'node:net';
import { RateLimit } from '../input/tracker-protocol.ts';

/** A waiting attempt: checks the code now; true when it was right (or moot), so it costs nothing. */
export type Attempt = () => boolean;

export class PairingGate {
  private readonly budget: RateLimit;
  /** Waiting attempts: group → address → attempt, each map in turn order. */
  private readonly waiting = new Map<string, Map<string, Attempt>>();
  private timer: ReturnType<typeof setTimeout> | null = null;

  /** `perMinute` wrong codes a minute, `burst` of them at once. */
  constructor(perMinute: number, burst: number, private readonly now = () => Date.now()) {
    this.budget = new RateLimit(perMinute / 60, this.now(), burst);
  }

  /** Queues `attempt` from `address`; false (and nothing queued) while one from there waits already. */
  request(address: string, attempt: Attempt): boolean {
    const group = addressGroup(address);
    let addresses = this.waiting.get(group);
    if (addresses?.has(address)) return false;
    if (!addresses) this.waiting.set(group, (addresses = new Map()));
    addresses.set(address, attempt);
    this.drain();
    return true;
  }

  /** Withdraws a waiting attempt (its connection closed). */
  cancel(address: string, attempt: Attempt): void {
    const group = addressGroup(address);
    const addresses = this.waiting.get(group);
    if (addresses?.get(address) !== attempt) return;
    addresses.delete(address);
    if (!addresses.size) this.waiting.delete(group);
  }

  close(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    this.waiting.clear();
  }

  private drain(): void {
    if (this.timer) return;
    while (this.waiting.size) {
      const now = this.now();
      if (!this.budget.take(now)) {
        this.timer = setTimeout(() => { this.timer = null; this.drain(); }, Math.ceil(this.budget.waitMs(now)));
        return;
      }
      if (this.next()()) this.budget.refund();
    }
  }

  /** The next attempt in turn: the first group's first address; that group goes to the back. */
  private next(): Attempt {
    const [group, addresses] = this.waiting.entries().next().value!;
    const [address, attempt] = addresses.entries().next().value!;
    addresses.delete(address);
    this.waiting.delete(group);
    if (addresses.size) this.waiting.set(group, addresses);
    return attempt;
  }
}

/** The group an address takes turns in: "loopback" for this machine, else its IPv4 /24 or IPv6 /64. */
export function addressGroup(address: string): string {
  const v4 = /^::ffff:(\d+\.\d+\.\d+\.\d+)$/i.exec(address)?.[1] ?? address;
  if (isIPv4(v4)) return v4.startsWith('127.') ? 'loopback' : v4.slice(0, v4.lastIndexOf('.')) + '.0/24';
  const v6 = address.replace(/%.*$/, '').toLowerCase();
  if (!isIPv6(v6)) return address;
  const [head, tail] = v6.split('::');
  const left = head ? head.split(':') : [], right = tail === undefined ? [] : tail ? tail.split(':') : [];
  const groups = [...left, ...Array<string>(8 - left.length - right.length).fill('0'), ...right].map((g) => g.replace(/^0+(?=.)/, ''));
  if (groups.slice(0, 7).every((g) => g === '0') && groups[7] === '1') return 'loopback';
  return groups.slice(0, 4).join(':') + '::/64';
}
