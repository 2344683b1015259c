/** Reading heads and style documents from disk for the CLI, with errors that name the file. */
import { dirname, resolve } from 'node:path';
import { createMannequin } from '../core/mannequin.ts';
import { measureLandmarks } from '../core/head-frame.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import { parseHeadFile, readHeadFile, HeadFileError, MAX_HEAD_FILE_BYTES } from '../io/head-file.ts';
import { readStrandFile, strandsInHeadFrame } from '../io/hair-import.ts';
import { readInputFile } from '../io/read-input-file.ts';
import { MAX_STRAND_FILE_BYTES, StrandFileError } from '../io/strand-data.ts';
import type { ImportedHair } from '../style/style-session.ts';
import type { ImportedHairReference } from '../style/style-document.ts';
import type { StyleDocument } from '../style/style-document.ts';
import { MAX_STYLE_BYTES, parseStyleDocument, StyleError } from '../style/read-style.ts';

const readHeadBytes = (file: string) => readInputFile(file, MAX_HEAD_FILE_BYTES, (reason) => new HeadFileError(file, reason));

/** The head in `file` fitted to the head frame, or the mannequin without one. */
export async function loadHead(file: string | undefined): Promise<HeadMesh> {
  const mannequin = createMannequin();
  if (!file) return mannequin;
  return parseHeadFile(file, await readHeadBytes(file), measureLandmarks(mannequin.positions));
}

/** A style document, its text, and the path of its head file (relative to the document), if it names one. */
export async function loadStyle(file: string): Promise<{ doc: StyleDocument; text: string; headFile?: string }> {
  const text = new TextDecoder().decode(await readInputFile(file, MAX_STYLE_BYTES, (reason) => new StyleError('', `${file}: ${reason}`)));
  const doc = parseStyleDocument(text, file);
  return { doc, text, headFile: doc.head.file ? resolve(dirname(file), doc.head.file) : undefined };
}

/**
 * The imported hair a style starts from (its file and the head it was made on,
 * relative to `relativeTo`'s folder), in the head frame; undefined for grown hair.
 */
export async function loadImportedHair(ref: ImportedHairReference | undefined, relativeTo: string): Promise<ImportedHair | undefined> {
  if (!ref) return undefined;
  const file = resolve(dirname(relativeTo), ref.file);
  const data = readStrandFile(file, await readInputFile(file, MAX_STRAND_FILE_BYTES, (reason) => new StrandFileError(file, '', reason)));
  const axes = { up: ref.up, front: ref.front };
  let madeOn: ((points: Float32Array) => void) | undefined;
  if (ref.madeOn) {
    const headFile = resolve(dirname(relativeTo), ref.madeOn);
    madeOn = (await readHeadFile(headFile, await readHeadBytes(headFile), measureLandmarks(createMannequin().positions), axes)).toFrame;
  }
  return { ref, strands: strandsInHeadFrame(data, { units: ref.units, axes, madeOn, file }) };
}
