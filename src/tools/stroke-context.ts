/**
 * What a stroke tool gets for one step: the hair, the wisps it may change, the
 * sample of its path and the one before (null at the first), the step's index,
 * and +1, or -1 in the mirror image (a reflection turns a vortex the other way).
 * `once` lasts the whole stroke: 1 per wisp a once-per-stroke tool (the curler) has done.
 * `grip` lasts the whole stroke too, one per pass: per wisp, what a tool fixed at
 * the first sample (grab: the share of the motion the wisp's key hair follows).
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
  grip: Float64Array;
}

/**
 * How much a tool changes wisp w this step, in the tool's own unit (cm of
 * length, a share of clump); 0: not at all. A stroke adds up its passes' amounts.
 */
export type WispAmount = (w: number) => number;
