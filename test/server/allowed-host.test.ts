import { describe, expect, it } from 'vitest';
import { allowedHost, sameOrigin } from '../../src/server/allowed-host.ts';

describe('the Host a request may name', () => {
  it('is an address of this machine or localhost, in any case, with or without a port', () => {
    for (const host of ['127.0.0.1', '127.0.0.1:5173', 'localhost', 'LOCALHOST:5173', 'app.localhost', '[::1]:5173', '10.1.2.3:5174']) {
      expect(allowedHost(host), host).toBe(true);
    }
  });

  it('is nothing else, and nothing URL would read as a user, a path, a query or a fragment', () => {
    for (const host of [undefined, '', 'evil.example', 'evil.example:5173', 'evil@127.0.0.1', 'evil.example@127.0.0.1:5173', '127.0.0.1/x', '127.0.0.1\\x',
      '127.0.0.1#x', '127.0.0.1?x', '127.0.0.1 x', ' 127.0.0.1', '127.0.0.1\t', '127.0.0.1:99999', '127.0.0.1:x', '::1']) {
      expect(allowedHost(host), JSON.stringify(host)).toBe(false);
    }
  });
});

describe('an Origin naming the Host', () => {
  it('matches whatever the case, and with the default port written or not', () => {
    expect(sameOrigin('http://localhost:5173', 'LOCALHOST:5173', 80)).toBe(true);
    expect(sameOrigin('http://LocalHost:5173', 'localhost:5173', 80)).toBe(true);
    expect(sameOrigin('http://127.0.0.1', '127.0.0.1:80', 80)).toBe(true);
    expect(sameOrigin('https://127.0.0.1:443', '127.0.0.1', 443)).toBe(true);
    expect(sameOrigin('http://[::1]:5173', '[0:0::1]:5173', 80)).toBe(true);
  });

  it('does not match another name, another port, a scheme that is not the web\'s, or a Host that is not one', () => {
    expect(sameOrigin('http://localhost:5173', 'localhost:5174', 80)).toBe(false);
    expect(sameOrigin('https://127.0.0.1', '127.0.0.1:80', 443)).toBe(false);
    expect(sameOrigin('https://evil.example', '127.0.0.1', 443)).toBe(false);
    expect(sameOrigin('http://127.0.0.1', 'evil@127.0.0.1', 80)).toBe(false);
    expect(sameOrigin('null', '127.0.0.1', 80)).toBe(false);
    expect(sameOrigin('file://127.0.0.1', '127.0.0.1', 80)).toBe(false);
    expect(sameOrigin('http://127.0.0.1', undefined, 80)).toBe(false);
  });
});
