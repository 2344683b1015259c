// A regrowth worker thread: TypeScript through tsx, as bin/coif.mjs runs it.
import { register } from 'tsx/esm/api';

register();
await import('./regrowth-thread.ts');
