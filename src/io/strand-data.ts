/**
 * Strands as interchange files hold them: one flat xyz array of points and
 * per-strand offsets (the points of strand i are offsets[i] .. offsets[i+1]-1),
 * in the file's own frame and units, with the attributes the formats carry.
 * Readers return it, writers take it; src/io/strand-export.ts converts the
 * head frame (cm, y up) to what a user asks for (units, up axis).
 */

export interface StrandData {
  points: Float32Array;
  offsets: Uint32Array;
  /** Per point: the strand's width there (same units as the points); root to tip. */
  widths?: Float32Array;
  /** Per strand: the root's (u, v) on the scalp, two numbers a strand. */
  rootUV?: Float32Array;
  /** Per strand: the scalp region it grows from (an index into REGION_NAMES). */
  regions?: Int32Array;
  /** Per strand: the wisp (clump) it belongs to; Unreal's groom_group_id. */
  wisps?: Int32Array;
  /** Per point: colour, linear RGB in 0..1, three numbers a point. */
  colors?: Float32Array;
  /**
   * Per strand: its pigment (src/core/hair-colour.ts), four numbers a strand:
   * melanin and redness at the root, then at the tip, each 0..1.
   */
  pigment?: Float32Array;
}

/** A strand file that cannot be read: the file, where in it (a byte offset or a field) and why. */
export class StrandFileError extends Error {
  constructor(readonly file: string, readonly where: string, readonly reason: string) {
    super(`${file}: ${where ? `${where}: ` : ''}${reason}`);
    this.name = 'StrandFileError';
  }
}

/** The most points a strand file may hold: far beyond any groom (about 400 MB of float32). */
export const MAX_POINTS = 32_000_000;

/** The largest strand file read: MAX_POINTS with every per-point array cyHair has takes about 1 GB. */
export const MAX_STRAND_FILE_BYTES = 1 << 30;

export function strandCount(d: StrandData): number {
  return d.offsets.length - 1;
}

/** Checks a StrandData's arrays against each other; throws a plain Error naming the array (a writer's caller broke it). */
export function checkStrandData(d: StrandData): void {
  const n = d.offsets.length - 1, points = d.points.length / 3;
  if (n < 0 || d.offsets[0] !== 0 || d.offsets[n] !== points || !Number.isInteger(points)) throw new Error('strand data: offsets do not match the points');
  for (let i = 0; i < n; i++) if (d.offsets[i + 1] < d.offsets[i]) throw new Error(`strand data: offsets[${i + 1}] goes backwards`);
  const per = (a: ArrayLike<number> | undefined, count: number, name: string) => {
    if (a && a.length !== count) throw new Error(`strand data: ${name} holds ${a.length} values, expected ${count}`);
  };
  per(d.widths, points, 'widths');
  per(d.rootUV, n * 2, 'rootUV');
  per(d.regions, n, 'regions');
  per(d.wisps, n, 'wisps');
  per(d.colors, points * 3, 'colors');
  per(d.pigment, n * 4, 'pigment');
}
