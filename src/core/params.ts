/**
 * The modeling parameters, their units, ranges and defaults, and the one check
 * that every value from outside (UI, CLI, files) goes through.
 */

export interface ModelParams {
  /** Pores per cm² of hair area. */
  density: number;
  /** Strands per wisp. */
  wispSize: number;
  /** -1..1: share of the root offset removed at the tip (the paper §3.3). */
  clumpDegree: number;
  /** 0..1: where clumping starts, as a fraction of the length. */
  clumpRate: number;
  /** Strand length, cm. */
  length: number;
  /** Random shortening of strands, as a fraction of the length (uneven tips). */
  lengthVariation: number;
  /** Segments per strand. */
  segments: number;
  /** Bending stiffness per unit weight, cm³·m/s². */
  stiffness: number;
  /** Gravity, m/s². */
  gravity: number;
  /** Angle at which hair leaves the scalp, degrees (0: tangent). */
  rootAngle: number;
  /** Contour buffer cells along the body's longest side. */
  collisionResolution: number;
  /** 0..1: how far hair in front of the ears grows away from the face (up and back, or to the sides). */
  faceClear: number;
  /** Steps (1/60 s) the grown key hairs drape under their weight before styling; 0: the cantilever's shape. */
  settleSteps: number;
  /** Seed of every random choice. */
  seed: number;
}

interface Range { min: number; max: number; integer?: boolean; unit: string; label: string }

export const PARAM_RANGES: Record<keyof ModelParams, Range> = {
  density: { min: 1, max: 1000, unit: 'pores/cm²', label: 'Density' },
  wispSize: { min: 1, max: 1000, integer: true, unit: 'strands', label: 'Wisp size' },
  clumpDegree: { min: -1, max: 1, unit: '', label: 'Clump degree' },
  clumpRate: { min: 0, max: 1, unit: '', label: 'Clump rate' },
  length: { min: 0.5, max: 200, unit: 'cm', label: 'Length' },
  lengthVariation: { min: 0, max: 0.9, unit: '', label: 'Length variation' },
  segments: { min: 1, max: 256, integer: true, unit: 'segments', label: 'Segments' },
  stiffness: { min: 10, max: 1e6, unit: 'cm³·m/s²', label: 'Stiffness' },
  gravity: { min: 0, max: 100, unit: 'm/s²', label: 'Gravity' },
  rootAngle: { min: 0, max: 90, unit: '°', label: 'Root angle' },
  collisionResolution: { min: 16, max: 2048, integer: true, unit: 'cells', label: 'Collision resolution' },
  faceClear: { min: 0, max: 1, unit: '', label: 'Face clearing' },
  settleSteps: { min: 0, max: 1200, integer: true, unit: 'steps', label: 'Settle steps' },
  seed: { min: 0, max: 0xffffffff, integer: true, unit: '', label: 'Seed' },
};

export const DEFAULT_PARAMS: Readonly<ModelParams> = {
  density: 136,
  wispSize: 32,
  clumpDegree: 0.45,
  clumpRate: 0.3,
  length: 24,
  lengthVariation: 0.12,
  segments: 24,
  stiffness: 6500,
  gravity: 9.81,
  rootAngle: 6,
  collisionResolution: 256,
  faceClear: 0.8,
  settleSteps: 40,
  seed: 1,
};

export class ParamError extends Error {
  constructor(readonly param: string, message: string) {
    super(message);
    this.name = 'ParamError';
  }
}

/** Describes the range of a parameter for messages: "between 1 and 1000 pores/cm²". */
export function describeRange(name: keyof ModelParams): string {
  const r = PARAM_RANGES[name];
  return `${r.integer ? 'an integer ' : ''}between ${r.min} and ${r.max}${r.unit ? ' ' + r.unit : ''}`;
}

/**
 * Merges `input` over `base`, refusing unknown names, non-numbers and values
 * out of range with a message naming the parameter and its range.
 */
export function resolveParams(input: Partial<Record<string, unknown>>, base: Readonly<ModelParams> = DEFAULT_PARAMS): ModelParams {
  const out: ModelParams = { ...base };
  for (const [name, value] of Object.entries(input)) {
    if (value === undefined) continue;
    if (!Object.hasOwn(PARAM_RANGES, name)) throw new ParamError(name, `unknown parameter "${name}"`);
    const key = name as keyof ModelParams;
    const r = PARAM_RANGES[key];
    const v = typeof value === 'string' && value.trim() !== '' ? Number(value) : value;
    if (typeof v !== 'number' || !Number.isFinite(v) || v < r.min || v > r.max || (r.integer && !Number.isInteger(v))) {
      throw new ParamError(name, `${name} must be ${describeRange(key)} (got ${JSON.stringify(value)})`);
    }
    out[key] = v;
  }
  return out;
}
