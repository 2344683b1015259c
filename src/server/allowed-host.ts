/**
 * The Host header a request may name: an IP address or localhost. A page of
 * another site can make its own name point at this machine (DNS rebinding),
 * and its browser then sends that name as the Host, with a matching Origin:
 * only the Host shows it is not this server.
 */
import { isIP } from 'node:net';

export function allowedHost(host: string | undefined): boolean {
  if (!host) return false;
  let name: string;
  try {
    name = new URL(`http://${host}`).hostname;
  } catch {
    return false;
  }
  if (name.startsWith('[') && name.endsWith(']')) name = name.slice(1, -1);
  return isIP(name) !== 0 || name === 'localhost' || name.endsWith('.localhost');
}
