/** `npm start`'s server: serves the built app from dist/ and prints its URL. */
import { parseArgs } from 'node:util';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createStaticServer } from './static-server.ts';

const { values } = parseArgs({ options: { port: { type: 'string', default: process.env.PORT ?? '5173' }, host: { type: 'string', default: process.env.HOST ?? '127.0.0.1' }, root: { type: 'string' } } });
const root = values.root ?? fileURLToPath(new URL('../../dist', import.meta.url));
const port = Number(values.port);
if (!Number.isInteger(port) || port < 0 || port > 65535) {
  console.error(`coif server: --port must be an integer between 0 and 65535 (got "${values.port}")`);
  process.exit(2);
}
if (!existsSync(root)) {
  console.error(`coif server: ${root} does not exist; build the app first (npm run build)`);
  process.exit(1);
}
const server = createStaticServer(root);
server.on('error', (e: NodeJS.ErrnoException) => {
  console.error(`coif server: cannot listen on ${values.host}:${port}: ${e.code === 'EADDRINUSE' ? 'the port is in use (try --port)' : e.message}`);
  process.exit(1);
});
server.listen(port, values.host, () => {
  const address = server.address();
  const actual = typeof address === 'object' && address ? address.port : port;
  console.log(`Coif is running at http://${values.host === '0.0.0.0' ? 'localhost' : values.host}:${actual}/`);
});
