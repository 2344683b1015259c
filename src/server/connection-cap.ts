/**
 * Caps a server's open connections, in all and per client address, so that
 * no client can use up the process's file descriptors or take every place:
 * connections over the cap are closed as they come. Those already open (the
 * app's, paired devices') are not touched.
 */
import type { Server } from 'node:net';

/** Connections one server keeps open at once. */
export const MAX_CONNECTIONS = 256;
/** Of those, from one address (a browser opens 6 per server; each device one more). */
export const MAX_CONNECTIONS_PER_ADDRESS = 32;

export function capConnections(server: Server, total = MAX_CONNECTIONS, perAddress = MAX_CONNECTIONS_PER_ADDRESS): void {
  server.maxConnections = total;
  const open = new Map<string, number>();
  server.on('connection', (socket) => {
    const from = socket.remoteAddress ?? '?';
    const n = open.get(from) ?? 0;
    if (n >= perAddress) { socket.destroy(); return; }
    open.set(from, n + 1);
    socket.once('close', () => {
      const left = (open.get(from) ?? 1) - 1;
      if (left > 0) open.set(from, left); else open.delete(from);
    });
  });
}
