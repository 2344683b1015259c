/**
 * `npm start`'s server: serves the built app from dist/ and the tracker relay
 * (/relay), on this machine only (127.0.0.1; a HOST variable does not change
 * that). With --network, phones and trackers on the local network may reach
 * it too: the relay and the phone page (only it and the files it loads) are
 * then also served over HTTPS on the next port (browsers give a page the
 * phone's orientation only over HTTPS), with the user's certificate (--cert,
 * --key) or one made for this machine. The app itself stays on localhost.
 */
import { parseArgs } from 'node:util';
import { existsSync, readFileSync } from 'node:fs';
import { networkInterfaces } from 'node:os';
import { fileURLToPath } from 'node:url';
import { createServer as createHttpsServer } from 'node:https';
import { createStaticServer, staticFiles } from './static-server.ts';
import { createTrackerRelay } from './tracker-relay.ts';
import { selfSignedCertificate, type Certificate } from './certificate.ts';
import { capConnections } from './connection-cap.ts';
import { listen } from './listen.ts';
import { phoneFiles } from './phone-files.ts';

/** Where the app is served: this machine only. */
const LOCAL = '127.0.0.1';

const { values } = parseArgs({
  options: {
    port: { type: 'string', default: process.env.PORT ?? '5173' },
    root: { type: 'string' }, network: { type: 'boolean', default: false }, cert: { type: 'string' }, key: { type: 'string' },
  },
});
const root = values.root ?? fileURLToPath(new URL('../../dist', import.meta.url));
const port = Number(values.port);
const fail = (message: string, code = 2): never => { console.error(`coif server: ${message}`); process.exit(code); };
const log = (line: string) => console.error(line);
if (!Number.isInteger(port) || port < 0 || port > 65534) fail(`--port must be an integer between 0 and 65534 (got "${values.port}")`);
if (!existsSync(root)) fail(`${root} does not exist; build the app first (npm run build)`, 1);
if (!!values.cert !== !!values.key) fail('--cert and --key go together');
if ((values.cert || values.key) && !values.network) fail('--cert and --key are for --network (the phones\' HTTPS server)');
// Many shells and containers set HOST for their own purposes: it must not put the editor on the network.
if (process.env.HOST && process.env.HOST !== LOCAL) log(`coif server: HOST=${process.env.HOST} is ignored: the app is served on this machine only; --network serves phones and trackers`);

/** This machine's IPv4 addresses on the local network. */
function lanAddresses(): string[] {
  return Object.values(networkInterfaces()).flatMap((list) => list ?? []).filter((a) => a.family === 'IPv4' && !a.internal).map((a) => a.address);
}

let phonePort = 0;
const relay = createTrackerRelay({ phoneUrls: () => (phonePort ? lanAddresses().map((a) => `https://${a}:${phonePort}/phone.html`) : []) });
const app = createStaticServer(root);
relay.attach(app);
const listening = await listen(app, port, LOCAL, 'the app', log).catch((e: Error) => fail(e.message, 1));
console.log(`Coif is running at http://${listening.address}:${listening.port}/`);

if (values.network) {
  let certificate: Certificate, files: Set<string>;
  try {
    files = phoneFiles(root);
  } catch (e) {
    fail((e as Error).message, 1);
  }
  try {
    certificate = values.cert ? { cert: readFileSync(values.cert, 'utf8'), key: readFileSync(values.key!, 'utf8') } : await selfSignedCertificate(lanAddresses());
  } catch (e) {
    fail(`cannot read the certificate: ${(e as Error).message}`, 1);
  }
  const phones = createHttpsServer(certificate!, staticFiles(root, files!));
  capConnections(phones);
  relay.attach(phones);
  const all = await listen(phones, port === 0 ? 0 : listening.port + 1, '0.0.0.0', 'phones and trackers', log).catch((e: Error) => fail(e.message, 1));
  phonePort = all.port;
  const lan = lanAddresses();
  console.log(lan.length
    ? `Phones and trackers on your network: https://${lan[0]}:${phonePort}/phone.html (relay wss://${lan[0]}:${phonePort}/relay); the phone page and the relay only, on every interface, port ${phonePort}`
    : `No network address found: phones cannot reach this computer (listening on every interface, port ${phonePort})`);
}
