/**
 * The HTTPS certificate for phones on the network: browsers give a page its
 * orientation sensors only over HTTPS. Without one of the user's own
 * (--cert/--key) the server makes a self-signed one for this machine's
 * addresses, kept under the user's cache folder so the phone's browser, once
 * told to trust it, stays quiet the next time.
 */
import { mkdirSync, readFileSync, existsSync } from 'node:fs';
import { homedir } from 'node:os';
import { join } from 'node:path';
import { createPrivateKey, X509Certificate } from 'node:crypto';
import { generate } from 'selfsigned';
import { writeAtomicallySync } from '../io/write-atomically.ts';

export interface Certificate { key: string; cert: string }

export function certificateFolder(): string {
  return join(process.env.XDG_CACHE_HOME ?? join(homedir(), '.cache'), 'coif');
}

/** The kept certificate if it is whole, matches its key and covers `addresses` for a week more; else null. */
function keptCertificate(keyFile: string, certFile: string, addresses: string[]): Certificate | null {
  if (!existsSync(keyFile) || !existsSync(certFile)) return null;
  try {
    const kept = { key: readFileSync(keyFile, 'utf8'), cert: readFileSync(certFile, 'utf8') };
    const x509 = new X509Certificate(kept.cert);
    const covers = addresses.every((a) => x509.checkIP(a) !== undefined);
    return covers && x509.checkPrivateKey(createPrivateKey(kept.key)) && new Date(x509.validTo).getTime() > Date.now() + 7 * 86400_000 ? kept : null;
  } catch {
    // Damaged (a disk full, a hand edit): a new one replaces it.
    return null;
  }
}

/** A certificate for `addresses` (IPs) and localhost: the kept one if it still serves, else a new one. */
export async function selfSignedCertificate(addresses: string[], folder = certificateFolder()): Promise<Certificate> {
  const keyFile = join(folder, 'server-key.pem'), certFile = join(folder, 'server-cert.pem');
  const kept = keptCertificate(keyFile, certFile, addresses);
  if (kept) return kept;
  const notAfter = new Date();
  notAfter.setFullYear(notAfter.getFullYear() + 1);
  const pems = await generate([{ name: 'commonName', value: 'Coif on this computer' }], {
    keySize: 2048, algorithm: 'sha256', notAfterDate: notAfter,
    extensions: [
      { name: 'basicConstraints', cA: false },
      { name: 'keyUsage', digitalSignature: true, keyEncipherment: true },
      { name: 'extKeyUsage', serverAuth: true },
      { name: 'subjectAltName', altNames: [{ type: 2 as const, value: 'localhost' }, ...addresses.map((ip) => ({ type: 7 as const, ip }))] },
    ],
  });
  mkdirSync(folder, { recursive: true });
  // Each file whole or not at all; a key and certificate that do not match (cut off between the two) are made again next time.
  writeAtomicallySync(keyFile, pems.private, 0o600);
  writeAtomicallySync(certFile, pems.cert);
  return { key: pems.private, cert: pems.cert };
}
