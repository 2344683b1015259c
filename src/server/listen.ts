/**
 * Starts a server listening. An error while it starts (the port taken) is
 * the start's failure; one after that (a failed accept) is logged and the
 * server goes on, rather than being taken for a start that failed.
 */
import type { Server } from 'node:net';

/** Listens on `host:port` (0: a free port); resolves with the address it listens on, or rejects naming `what`. */
export function listen(server: Server, port: number, host: string, what: string, log: (line: string) => void): Promise<{ address: string; port: number }> {
  return new Promise((resolve, reject) => {
    const failed = (e: NodeJS.ErrnoException) => {
      reject(new Error(`cannot listen on ${host}:${port} for ${what}: ${e.code === 'EADDRINUSE' ? 'the port is in use (try --port)' : e.message}`));
    };
    server.once('error', failed);
    server.listen(port, host, () => {
      server.off('error', failed);
      server.on('error', (e) => log(`coif server: ${what}: ${e.message}`));
      const address = server.address();
      resolve(typeof address === 'object' && address ? { address: address.address, port: address.port } : { address: host, port });
    });
  });
}
