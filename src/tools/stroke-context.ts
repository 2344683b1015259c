/**
 * What a stroke tool gets for one step: the hair, the wisps it may change, the
 * sample of its path and the one before (null at the first), the step's index,
 * and +1, or -1 in the mirror image (a reflection turns a vortex the other way).
 * `once` lasts the whole stroke: 1 per wisp a once-per-stroke tool (the curler) has done.
 */
import type { Groom } from './groom.ts';
import type { ToolSample } from './tool-sample.ts';

export interface StrokeStep {
  groom: Groom;
  wisps: Uint32Array;
  sample: ToolSample;
  previous: ToolSample | null;
  step: number;
  handedness: 1 | -1;
  once: Uint8Array;
}
