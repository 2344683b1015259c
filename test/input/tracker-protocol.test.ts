import { describe, expect, it } from 'vitest';
import { MAX_MESSAGE_BYTES, parseAppMessage, parseDeviceMessage, parseHostMessage, ProtocolError, RateLimit } from '../../src/input/tracker-protocol.ts';

const pose = (over: Record<string, unknown> = {}) => JSON.stringify({ type: 'pose', role: 'tool', sensor: 's', t: 1, q: [0, 0, 0, 2], p: [0.1, 0.2, 0.3], ...over });

describe('the tracker protocol', () => {
  it('reads a pose, normalising its quaternion and defaulting its buttons', () => {
    const m = parseDeviceMessage(pose({ buttons: { apply: true } }));
    expect(m).toEqual({ type: 'pose', role: 'tool', sensor: 's', t: 1, q: [0, 0, 0, 1], p: [0.1, 0.2, 0.3], buttons: { apply: true, select: false, modifier: false } });
    expect(parseDeviceMessage(JSON.stringify({ type: 'hello', code: '012345' }))).toEqual({ type: 'hello', code: '012345', name: 'device' });
  });

  it.each([
    ['not JSON', '{"type":', 'message: not JSON'],
    ['an array', '[1]', 'message: must be an object'],
    ['an unknown type', '{"type":"hack"}', 'type: must be "hello" or "pose"'],
    ['a short code', '{"type":"hello","code":"123"}', 'code: must be 6 digits'],
    ['a zero quaternion', pose({ q: [0, 0, 0, 0] }), 'q: must not be zero'],
    ['a NaN written as a string', pose({ q: [0, 0, 'NaN', 1] }), 'q[2]: must be a finite number'],
    ['three numbers for q', pose({ q: [0, 0, 1] }), 'q: must be an array of 4 numbers'],
    ['a position a kilometre away', pose({ p: [1000, 0, 0] }), 'p[0]: must be within ±100'],
    ['no timestamp', pose({ t: undefined }), 't: must be a finite number'],
    ['an unknown role', pose({ role: 'foot' }), 'role: must be "head" or "tool"'],
    ['an unknown button', pose({ buttons: { fire: true } }), 'buttons.fire: is not a button'],
    ['a button that is a number', pose({ buttons: { apply: 1 } }), 'buttons.apply: must be true or false'],
    ['a control character in a name', JSON.stringify({ type: 'hello', code: '123456', name: 'a\u0007b' }), 'name: must not contain control characters'],
    ['an oversized message', pose({ sensor: 'x'.repeat(MAX_MESSAGE_BYTES) }), `message: longer than ${MAX_MESSAGE_BYTES} bytes`],
  ])('refuses %s, naming the field', (_what, raw, message) => {
    expect(() => parseDeviceMessage(raw)).toThrow(ProtocolError);
    expect(() => parseDeviceMessage(raw)).toThrow(message);
  });

  it('checks what the server sends the app too', () => {
    expect(parseHostMessage(JSON.stringify({ type: 'code', code: '123456', phoneUrls: ['https://10.0.0.2:5174/phone.html', 'javascript:alert(1)'] })))
      .toEqual({ type: 'code', code: '123456', phoneUrls: ['https://10.0.0.2:5174/phone.html'] });
    expect(() => parseHostMessage(JSON.stringify({ type: 'pose', device: 'd1', role: 'head', t: 0, q: [0, 0, 0, 0] }))).toThrow('q: must not be zero');
  });

  it('checks what the app sends the server: a new code, or drop a device', () => {
    expect(parseAppMessage('{"type":"drop","device":"d3"}')).toEqual({ type: 'drop', device: 'd3' });
    expect(parseAppMessage('{"type":"newCode"}')).toEqual({ type: 'newCode' });
    expect(() => parseAppMessage('{"type":"drop"}')).toThrow('device: must be a string');
    expect(() => parseAppMessage('{"type":"shutdown"}')).toThrow('type: must be "newCode" or "drop"');
  });

  it('says how long until the rate allows the next, and takes back a token given back', () => {
    const limit = new RateLimit(10, 0, 1);
    expect(limit.waitMs(0)).toBe(0);
    expect(limit.take(0)).toBe(true);
    expect(limit.waitMs(0)).toBeCloseTo(100, 9);
    expect(limit.waitMs(40)).toBeCloseTo(60, 9);
    limit.refund();
    expect(limit.take(0)).toBe(true);
  });

  it('limits the rate: a burst, then the rate', () => {
    const limit = new RateLimit(100, 0);
    let passed = 0;
    for (let i = 0; i < 1000; i++) if (limit.take(i)) passed++; // 1000 messages in one second
    expect(passed).toBeGreaterThanOrEqual(100);
    expect(passed).toBeLessThanOrEqual(121);
  });
});
