/** A regrowth worker (core/regrowth-pool.ts) in the browser: a web worker started by the editor's worker. */
import { serveRegrowth, type RegrowthJob } from './regrowth-pool.ts';

const scope = self as unknown as { onmessage: ((e: MessageEvent<RegrowthJob>) => void) | null };
scope.onmessage = (e) => serveRegrowth(e.data);
