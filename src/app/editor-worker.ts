/**
 * The editor's engine off the main thread, so that regrowing strands never
 * stalls the UI: each message is a request to the engine (src/editor/), and
 * each is answered `done` once its effect is whole, in the order they came.
 */
import { EditorEngine } from '../editor/editor-engine.ts';
import type { FromWorker, ToWorker } from '../editor/editor-protocol.ts';

const scope = self as unknown as { postMessage(m: FromWorker, transfer?: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker>) => void) | null };
const engine = new EditorEngine((message, transfer) => scope.postMessage(message, transfer));

scope.onmessage = (e) => {
  void engine.request(e.data).then(() => scope.postMessage({ type: 'done' }));
};
