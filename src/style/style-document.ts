/**
 * The style document (`*.coif.json`): the head it was made on, the modeling
 * parameters and seed, and the ordered operations with every parameter and tool
 * path. Replaying it on the same head gives the same hair, bit for bit. Tool
 * samples are stored as [x, y, z, dx, dy, dz] (head frame, cm; unit direction).
 */
import type { ModelParams } from '../core/params.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import type { Operation } from './operation.ts';
import type { GrowthDirections } from '../core/growth-direction.ts';
import type { SignedAxis } from '../core/axes.ts';
import type { HairColour } from '../core/hair-colour.ts';
import type { Modifier } from '../tools/modifiers/modifier-params.ts';

export const STYLE_FORMAT = 'coif-style';
/** The version this build writes and the newest it reads. */
export const STYLE_VERSION = 5;

export interface HeadReference {
  /** 'mannequin' for the built-in head, else the head file's name. */
  name: string;
  /** Path of the head file, relative to the document, when it came from one. */
  file?: string;
  /** Counts that tell a different head from the one the style was made on. */
  vertices: number;
  triangles: number;
}

/**
 * The scalp as the user edited it, where it differs from what Coif proposes for
 * the head (detectHairArea, defaultGrowthDirections): the hair triangles with
 * their regions, and the growth directions. Hair is grown from it before any operation.
 */
export interface ScalpEdit {
  area?: { triangles: number[]; regions: number[] };
  growth?: GrowthDirections;
}

/**
 * Hair imported from another tool's file, which the style starts from instead
 * of grown hair: the file (relative to the document), how its coordinates are
 * read, and counts that tell it is the same file.
 */
export interface ImportedHairReference {
  /** The strand file's name, or its path relative to the document. */
  file: string;
  /** The file's units ('auto': guessed from the hair's size), and its axes (see src/io/axes.ts). */
  units: 'auto' | 'cm' | 'm' | 'mm';
  up: SignedAxis;
  front: SignedAxis;
  /** The head file the strands were made on (relative to the document): they are moved as it was fitted to the head frame. */
  madeOn?: string;
  strands: number;
  points: number;
}

/** The views a reference photo is shown in, as the app's views look at the head: front from +z, side from +x, back from -z. */
export const REFERENCE_VIEWS = ['front', 'side', 'back'] as const;
export type ReferenceView = typeof REFERENCE_VIEWS[number];

/**
 * A photo shown behind the head in its view, to style against. The document
 * names its file and does not hold it: the app keeps the image beside the work.
 */
export interface ReferenceImage {
  view: ReferenceView;
  /** The image file's name. */
  file: string;
  opacity: number;
  /** Its height, cm in the head frame. */
  scale: number;
  /** Its centre, cm right and up of the head frame's origin as its view sees it. */
  offset: [number, number];
  visible: boolean;
}

export interface StyleDocument {
  head: HeadReference;
  params: ModelParams;
  hair?: ImportedHairReference;
  scalp?: ScalpEdit;
  /** The hair's colour (src/core/hair-colour.ts); absent: the viewer's own. */
  colour?: HairColour;
  operations: Operation[];
  /** Applied in order over the operations' result, non-destructively (see tools/modifier-stack.ts). */
  modifiers?: Modifier[];
  /** Photos behind the head, one a view at most; they change no hair (the session does not keep them: the app does). */
  references?: ReferenceImage[];
}

export function headReference(head: HeadMesh, file?: string): HeadReference {
  return { name: head.name, ...(file ? { file } : {}), vertices: head.positions.length / 3, triangles: head.indices.length / 3 };
}

/** An operation as it is stored: tool samples as [x, y, z, dx, dy, dz]. */
export function operationToJson(op: Operation): unknown {
  return 'path' in op ? { ...op, path: op.path.map((s) => [...s.position, ...s.direction]) } : op;
}

/** The document as JSON text. */
export function writeStyleDocument(doc: StyleDocument): string {
  const operations = doc.operations.map(operationToJson);
  const scalp = doc.scalp && (doc.scalp.area || doc.scalp.growth) ? { scalp: doc.scalp } : {};
  const modifiers = doc.modifiers?.length ? { modifiers: doc.modifiers } : {};
  const references = doc.references?.length ? { references: doc.references } : {};
  return JSON.stringify({ format: STYLE_FORMAT, version: STYLE_VERSION, head: doc.head, params: doc.params, ...(doc.hair ? { hair: doc.hair } : {}), ...scalp, ...(doc.colour ? { colour: doc.colour } : {}), operations, ...modifiers, ...references }, null, 1) + '\n';
}

/**
 * Text writeStyleDocument wrote for a document without references, with
 * `references` added, exactly as writing the document with them gives (they come
 * last): the app adds its references to the editor's document without parsing it again.
 */
export function withReferences(text: string, references: readonly ReferenceImage[]): string {
  if (!references.length) return text;
  if (!text.endsWith('\n}\n')) throw new Error('withReferences: not a document as writeStyleDocument writes it');
  // The entry as the writer indents it: the object's one field without its braces.
  const entry = JSON.stringify({ references }, null, 1).slice(2, -2);
  return `${text.slice(0, -3)},\n${entry}\n}\n`;
}
