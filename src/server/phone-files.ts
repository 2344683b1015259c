/**
 * What the phones' server (--network) may serve: the phone page and the files
 * it loads, read from the build's manifest (vite's build.manifest), so the
 * editor itself stays on this machine.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

interface Chunk { file: string; imports?: string[]; dynamicImports?: string[]; css?: string[]; assets?: string[] }

/** The URL paths of phone.html and everything it loads; throws naming the manifest when the build has none. */
export function phoneFiles(root: string): Set<string> {
  const file = join(root, '.vite', 'manifest.json');
  let manifest: Record<string, Chunk>;
  try {
    manifest = JSON.parse(readFileSync(file, 'utf8')) as Record<string, Chunk>;
  } catch (e) {
    throw new Error(`${file}: cannot read the build's manifest (${(e as Error).message}); build the app again (npm run build)`, { cause: e });
  }
  if (!manifest['phone.html']?.file) throw new Error(`${file}: the build has no phone page (phone.html); build the app again (npm run build)`);
  const paths = new Set(['/phone.html']);
  const seen = new Set<string>();
  const visit = (key: string) => {
    const chunk = manifest[key];
    if (!chunk || seen.has(key)) return;
    seen.add(key);
    for (const f of [chunk.file, ...(chunk.css ?? []), ...(chunk.assets ?? [])]) paths.add(`/${f}`);
    for (const k of [...(chunk.imports ?? []), ...(chunk.dynamicImports ?? [])]) visit(k);
  };
  visit('phone.html');
  return paths;
}
