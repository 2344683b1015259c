import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { addressGroup, PairingGate } from '../../src/server/pairing-gate.ts';

describe('address groups', () => {
  it('are this machine, an IPv4 /24 or an IPv6 /64', () => {
    expect(['127.0.0.1', '127.9.8.7', '::1', '::ffff:127.0.0.2'].map(addressGroup)).toEqual(['loopback', 'loopback', 'loopback', 'loopback']);
    expect(addressGroup('192.168.1.23')).toBe('192.168.1.0/24');
    expect(addressGroup('::ffff:192.168.1.66')).toBe('192.168.1.0/24');
    expect(addressGroup('fe80::1:2:3:4%eth0')).toBe('fe80:0:0:0::/64');
    expect(addressGroup('2001:db8:0:7:aaaa::1')).toBe(addressGroup('2001:0db8::7:bbbb:cccc:dddd:eeee'));
    expect(addressGroup('2001:db8:0:7::1')).not.toBe(addressGroup('2001:db8:0:8::1'));
  });
});

describe('the pairing gate', () => {
  beforeEach(() => { vi.useFakeTimers(); });
  afterEach(() => { vi.useRealTimers(); });

  it('checks wrong codes at its rate for everyone together, a group then an address at a time, and right codes for free', () => {
    // One wrong code a second, none saved up.
    const gate = new PairingGate(60, 1);
    const order: string[] = [];
    const attempt = (name: string, right = false) => () => { order.push(name); return right; };
    expect(gate.request('10.0.0.1', attempt('a1'))).toBe(true);
    // The first went through at once; a second from the same address may not wait beside another.
    expect(gate.request('10.0.0.2', attempt('a2'))).toBe(true);
    expect(gate.request('10.0.0.2', attempt('a2 again'))).toBe(false);
    expect(gate.request('10.0.0.3', attempt('a3'))).toBe(true);
    expect(gate.request('10.0.1.9', attempt('b1'))).toBe(true);
    expect(gate.request('127.0.0.5', attempt('local', true))).toBe(true);
    expect(order).toEqual(['a1']);
    vi.advanceTimersByTime(1000);
    // Group 10.0.0.0/24 has had its turn: the next group comes first.
    expect(order).toEqual(['a1', 'a2']);
    vi.advanceTimersByTime(1000);
    expect(order).toEqual(['a1', 'a2', 'b1']);
    // A right code costs nothing, so the next is checked in the same second.
    vi.advanceTimersByTime(1000);
    expect(order).toEqual(['a1', 'a2', 'b1', 'local', 'a3']);
    gate.close();
  });

  it('forgets an attempt whose connection closed', () => {
    const gate = new PairingGate(60, 1);
    const order: string[] = [];
    gate.request('10.0.0.1', () => { order.push('first'); return false; });
    const gone = () => { order.push('gone'); return false; };
    gate.request('10.0.0.2', gone);
    gate.request('10.0.0.3', () => { order.push('third'); return false; });
    gate.cancel('10.0.0.2', gone);
    vi.advanceTimersByTime(1000);
    expect(order).toEqual(['first', 'third']);
    // Its address may try again.
    expect(gate.request('10.0.0.2', gone)).toBe(true);
    gate.close();
  });
});
