/** Messages between the app and its modeling worker. */
import type { ModelParams } from '../core/params.ts';

export type ToWorker =
  | { type: 'init'; params: ModelParams }
  | { type: 'loadHead'; name: string; bytes: ArrayBuffer; params: ModelParams }
  | { type: 'grow'; id: number; params: ModelParams }
  | { type: 'style'; id: number; name: string; text: string };

export interface HeadMessage {
  type: 'head';
  name: string;
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
  hairAreaCm2: number;
}

export interface HairMessage {
  type: 'hair';
  id: number;
  points: Float32Array;
  offsets: Uint32Array;
  keyHairs: number;
  ms: number;
}

export type FromWorker = HeadMessage | HairMessage | { type: 'error'; id: number; message: string };
