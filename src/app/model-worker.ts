/**
 * Runs the modeling stage off the main thread so the page stays responsive while
 * hair regrows. Holds the current head; a head that fails to load leaves it as it was.
 */
import { createMannequin } from '../core/mannequin.ts';
import { measureLandmarks } from '../core/head-frame.ts';
import { hairAreaCm2 } from '../core/hair-area.ts';
import { growHair, prepareHead, type PreparedHead } from '../core/hair-model.ts';
import { resolveParams, type ModelParams } from '../core/params.ts';
import { HeadFileError, parseHeadFile } from '../io/head-file.ts';
import type { HairModel } from '../core/hair-model.ts';
import { parseStyleDocument } from '../style/read-style.ts';
import { StyleSession } from '../style/style-session.ts';
import type { FromWorker, ToWorker } from './worker-protocol.ts';

const scope = self as unknown as { postMessage(m: FromWorker, transfer?: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker>) => void) | null };
const mannequin = createMannequin();
const reference = measureLandmarks(mannequin.positions);
let prepared: PreparedHead | null = null;

function setHead(p: PreparedHead): void {
  prepared = p;
  const { head } = p;
  const area = hairAreaCm2(head, p.hairArea);
  // Copies travel, so the worker keeps its own head for the next growth.
  scope.postMessage({ type: 'head', name: head.name, positions: head.positions.slice(), normals: head.normals.slice(), indices: head.indices.slice(), hairAreaCm2: area });
}

function preparedFor(params: ModelParams): PreparedHead {
  if (!prepared) throw new Error('no head loaded yet');
  if (prepared.bufferResolution !== params.collisionResolution) {
    prepared = prepareHead(prepared.head, params.collisionResolution, prepared.hairArea, prepared.directions);
  }
  return prepared;
}

function sendHair(id: number, model: HairModel, started: number): void {
  const points = model.strands.positions(), offsets = model.strands.offsets();
  scope.postMessage({ type: 'hair', id, points, offsets, keyHairs: model.keys.strandCount, ms: performance.now() - started }, [points.buffer, offsets.buffer]);
}

function grow(id: number, params: ModelParams): void {
  if (!prepared) return;
  const checked = resolveParams(params as unknown as Record<string, unknown>);
  const t = performance.now();
  sendHair(id, growHair(preparedFor(checked), checked).model, t);
}

/** Replays a style document on the current head (the one it was made on). */
function replayStyle(id: number, name: string, text: string): void {
  const doc = parseStyleDocument(text, name);
  const t = performance.now();
  sendHair(id, StyleSession.replay(preparedFor(doc.params), doc, { limit: 1, strandBudget: 0 }).model, t);
}

scope.onmessage = async (e) => {
  const msg = e.data;
  const id = msg.type === 'grow' || msg.type === 'style' ? msg.id : 0;
  try {
    switch (msg.type) {
      case 'init':
        setHead(prepareHead(mannequin, msg.params.collisionResolution));
        grow(0, msg.params);
        break;
      case 'loadHead': {
        const head = await parseHeadFile(msg.name, msg.bytes, reference);
        let next: PreparedHead;
        try {
          next = prepareHead(head, msg.params.collisionResolution);
        } catch (err) {
          throw new HeadFileError(msg.name, (err as Error).message);
        }
        setHead(next);
        grow(0, msg.params);
        break;
      }
      case 'grow':
        grow(msg.id, msg.params);
        break;
      case 'style':
        replayStyle(msg.id, msg.name, msg.text);
        break;
    }
  } catch (err) {
    scope.postMessage({ type: 'error', id, message: (err as Error).message ?? String(err) });
  }
};
