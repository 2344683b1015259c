/**
 * A new style session for the editor: fresh hair, a style document's hair, or
 * hair imported from another tool's strand file. Each throws before anything
 * is made, so the editor keeps what it had.
 */
import { prepareHead, type PreparedHead } from '../core/hair-model.ts';
import type { HeadLandmarks } from '../core/head-frame.ts';
import { resolveParams, type ModelParams } from '../core/params.ts';
import { readHeadFile } from '../io/head-file.ts';
import { readStrandFile, strandsInHeadFrame } from '../io/hair-import.ts';
import { parseStyleDocument, StyleError } from '../style/read-style.ts';
import { headReference } from '../style/style-document.ts';
import { StyleSession, type ImportedHair } from '../style/style-session.ts';
import type { HairFileText, StyleText } from './editor-protocol.ts';

/** A session and the head it was prepared on. */
export interface Started { prepared: PreparedHead; session: StyleSession }

/** `p` prepared at the parameters' collision resolution (itself where it already is). */
export function prepareFor(p: PreparedHead, params: ModelParams): PreparedHead {
  return p.bufferResolution === params.collisionResolution ? p : prepareHead(p.head, params.collisionResolution, p.hairArea, p.directions);
}

/** A strand file in the head frame, as the document will name it; `reference`: the head frame's landmarks. */
export async function readHair(h: HairFileText, reference: HeadLandmarks): Promise<ImportedHair> {
  const data = readStrandFile(h.name, new Uint8Array(h.bytes));
  const madeOn = h.madeOn ? (await readHeadFile(h.madeOn.name, h.madeOn.bytes, reference, h.axes)).toFrame : undefined;
  const strands = strandsInHeadFrame(data, { units: h.units, axes: h.axes, madeOn, file: h.name });
  return {
    ref: { file: h.name, units: h.units, up: h.axes.up, front: h.axes.front, ...(h.madeOn ? { madeOn: h.madeOn.name } : {}), strands: strands.offsets.length - 1, points: strands.points.length / 3 },
    strands,
  };
}

/**
 * A session on `p` (loaded from `file`, undefined for the mannequin) with fresh
 * hair grown with `params`, or the hair of `style`, which must start from `hair`
 * where it starts from imported hair.
 */
export function startSession(p: PreparedHead, file: string | undefined, params: ModelParams, style?: StyleText, hair: ImportedHair | null = null): Started {
  if (style) {
    const doc = parseStyleDocument(style.text, style.name);
    const ready = prepareFor(p, doc.params);
    const base = (f?: string) => f?.replace(/^.*[\\/]/, '');
    const h = doc.hair, r = hair?.ref;
    // The same file, read the same way: the strands are then where the style's operations were made on them.
    const same = !!h && !!r && base(h.file) === r.file && h.units === r.units && h.up === r.up && h.front === r.front && base(h.madeOn) === r.madeOn;
    if (h && !same) {
      throw new StyleError('hair', `this style starts from the hair in "${h.file}" (${h.units === 'auto' ? 'units guessed' : h.units}, ${h.up} up, ${h.front} front${h.madeOn ? `, made on ${h.madeOn}` : ''}): import that file so first (File → Import hair…), then open the style`);
    }
    // The document's own reference is kept, so saving the style again names the hair as it did.
    return { prepared: ready, session: StyleSession.replay(ready, doc, {}, h ? { ref: h, strands: hair!.strands } : undefined) };
  }
  const checked = resolveParams(params as unknown as Record<string, unknown>);
  const ready = prepareFor(p, checked);
  return { prepared: ready, session: StyleSession.grow(ready, checked, headReference(ready.head, file)) };
}

/** A fresh style on `p` from imported strands (see StyleSession.importHair). */
export function startImported(p: PreparedHead, file: string | undefined, params: ModelParams, hair: ImportedHair): Started {
  const checked = resolveParams(params as unknown as Record<string, unknown>);
  const ready = prepareFor(p, checked);
  return { prepared: ready, session: StyleSession.importHair(ready, checked, headReference(ready.head, file), hair) };
}
