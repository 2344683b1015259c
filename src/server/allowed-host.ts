/**
 * The Host header a request may name: an IP address or localhost. A page of
 * another site can make its own name point at this machine (DNS rebinding),
 * and its browser then sends that name as the Host, with a matching Origin:
 * only the Host shows it is not this server. The Host and the Origin are read
 * by one parser, so that they compare as names (case, default ports).
 */
import { isIP } from 'node:net';

/** A host name as URL normalises it (lowercase, IPv4 canonical, IPv6 in brackets), and its port. */
export interface HostName { hostname: string; port: number }

/**
 * A Host header's name and port (`defaultPort` where it gives none: 80 on
 * HTTP, 443 on HTTPS); null for anything but `name[:port]`.
 */
export function parseHost(host: string | undefined, defaultPort: number): HostName | null {
  // URL would read what comes before an @ as a user, and a /, \, ? or # as the start of a path, query or fragment: a Host has none.
  const m = /^(\[[^\]]*\]|[^:@/\\?#\s]+)(?::(\d{1,5}))?$/.exec(host ?? '');
  if (!m || /[@/\\?#\s]/.test(m[1])) return null;
  const port = m[2] === undefined ? defaultPort : Number(m[2]);
  if (port > 65535) return null;
  try {
    return { hostname: new URL(`http://${m[1]}`).hostname, port };
  } catch {
    return null;
  }
}

export function allowedHost(host: string | undefined): boolean {
  let name = parseHost(host, 80)?.hostname;
  if (!name) return false;
  if (name.startsWith('[') && name.endsWith(']')) name = name.slice(1, -1);
  return isIP(name) !== 0 || name === 'localhost' || name.endsWith('.localhost');
}

/**
 * An Origin header naming the Host the request came to, over HTTP or HTTPS
 * (the app's HTTP and the phones' HTTPS servers share the relay);
 * `hostDefaultPort` is the port a Host without one means on this connection.
 */
export function sameOrigin(origin: string, host: string | undefined, hostDefaultPort: number): boolean {
  let url: URL;
  try {
    url = new URL(origin);
  } catch {
    return false;
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') return false;
  const a = parseHost(url.host, url.protocol === 'https:' ? 443 : 80), b = parseHost(host, hostDefaultPort);
  return !!a && !!b && a.hostname === b.hostname && a.port === b.port;
}
