/**
 * The editor's engine off the main thread, so that regrowing strands never
 * stalls the UI: each message is a request to the engine (src/editor/), and
 * each is answered `done` once its effect is whole, in the order they came;
 * but a pose for live physics is answered at once, with the hair in motion,
 * and a bake's cancel stops the bake in progress.
 */
import { EditorEngine } from '../editor/editor-engine.ts';
import type { CancelBakeMessage, FromWorker, PoseMessage, ToWorker } from '../editor/editor-protocol.ts';
import { RegrowthPool } from '../core/regrowth-pool.ts';

// Cross-origin isolated (the Node server and Vite send COOP and COEP), regrowth shares the hair with
// workers of its own; elsewhere SharedArrayBuffer is missing, the hair lives on plain arrays, and it all
// runs here. Atomics.wait, which the pool waits with, is allowed in a worker.
if (globalThis.crossOriginIsolated) {
  const count = Math.min(Math.max(0, navigator.hardwareConcurrency - 1), 7);
  new RegrowthPool(Array.from({ length: count }, () => new Worker(new URL('../core/regrowth-worker.ts', import.meta.url), { type: 'module' }))).install();
}

const scope = self as unknown as { postMessage(m: FromWorker, transfer?: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker | PoseMessage | CancelBakeMessage>) => void) | null };
const engine = new EditorEngine((message, transfer) => scope.postMessage(message, transfer));

scope.onmessage = (e) => {
  const msg = e.data;
  if (msg.type === 'pose') { engine.pose(msg); return; }
  if (msg.type === 'cancelBake') { engine.cancelBake(msg.id); return; }
  void engine.request(msg).then(() => scope.postMessage({ type: 'done' }));
};
