import { describe, expect, it } from 'vitest';
import { mkdtempSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createPrivateKey, generateKeyPairSync, X509Certificate } from 'node:crypto';
import { selfSignedCertificate } from '../../src/server/certificate.ts';

const folder = () => mkdtempSync(join(tmpdir(), 'coif-cert-'));
const files = (dir: string) => ({ key: readFileSync(join(dir, 'server-key.pem'), 'utf8'), cert: readFileSync(join(dir, 'server-cert.pem'), 'utf8') });
/** A certificate that is whole and goes with its key. */
const whole = (c: { key: string; cert: string }) => new X509Certificate(c.cert).checkPrivateKey(createPrivateKey(c.key));

describe('the phones\' self-signed certificate', () => {
  it('is made for the addresses, kept (the key private to the user) and used again', async () => {
    const dir = folder();
    const made = await selfSignedCertificate(['10.1.2.3'], dir);
    expect(whole(made)).toBe(true);
    expect(new X509Certificate(made.cert).checkIP('10.1.2.3')).toBe('10.1.2.3');
    expect(files(dir)).toEqual(made);
    expect(statSync(join(dir, 'server-key.pem')).mode & 0o777).toBe(0o600);
    // Written beside and renamed: nothing else is left in the folder.
    expect(readdirSync(dir).sort()).toEqual(['server-cert.pem', 'server-key.pem']);
    expect(await selfSignedCertificate(['10.1.2.3'], dir)).toEqual(made);
  });

  it('is made again when the kept one is damaged, or its key is not the one it was made with', async () => {
    const dir = folder();
    writeFileSync(join(dir, 'server-key.pem'), 'not a key');
    writeFileSync(join(dir, 'server-cert.pem'), '-----BEGIN CERTIFICATE-----\ncut off');
    const made = await selfSignedCertificate(['10.1.2.3'], dir);
    expect(whole(made)).toBe(true);
    expect(files(dir)).toEqual(made);

    const other = generateKeyPairSync('rsa', { modulusLength: 2048 }).privateKey.export({ type: 'pkcs8', format: 'pem' }) as string;
    writeFileSync(join(dir, 'server-key.pem'), other);
    const again = await selfSignedCertificate(['10.1.2.3'], dir);
    expect(whole(again)).toBe(true);
    expect(again.cert).not.toBe(made.cert);
    expect(files(dir)).toEqual(again);
  });
});
