/**
 * Every tool's parameters with their units, ranges and defaults: the one table
 * the style document, the CLI and the UI read, so a value is checked the same
 * way wherever it comes from.
 */
import { FALLOFFS } from './falloff.ts';
import { PART_REACH } from '../core/parting.ts';

export type ParamSpec =
  | { kind: 'number'; min: number; max: number; default: number; unit: string; integer?: boolean }
  | { kind: 'choice'; values: readonly string[]; default: string };

const radius = (d: number) => ({ kind: 'number', min: 0.1, max: 100, default: d, unit: 'cm' }) as const;
const scalpDab = { kind: 'number', min: 0.3, max: 8, default: 1.5, unit: 'cm' } as const;
const falloff = (d: typeof FALLOFFS[number]) => ({ kind: 'choice', values: FALLOFFS, default: d }) as const;

export const TOOL_PARAMS = {
  /** strength: the share of the comb's motion the hair under it follows (the paper's alpha per cm of stroke). */
  comb: { radius: radius(3), strength: { kind: 'number', min: 0, max: 1, default: 0.8, unit: '' }, falloff: falloff('smooth') },
  /** radius: half the blade (sweep) or of the cutting disc (plane). */
  scissors: { radius: radius(6), blade: { kind: 'choice', values: ['sweep', 'plane'], default: 'sweep' } },
  /** curlRadius and angle (per node) are the paper's perm parameters; strength scales the radius. */
  curler: {
    radius: radius(2), strength: { kind: 'number', min: 0, max: 1, default: 1, unit: '' }, falloff: falloff('constant'),
    curlRadius: { kind: 'number', min: 0.05, max: 10, default: 1, unit: 'cm' },
    angle: { kind: 'number', min: 1, max: 170, default: 40, unit: '°/node' },
    shape: { kind: 'choice', values: ['helix', 'wave', 'ringlet'], default: 'helix' },
  },
  /** strength: kappa, the displacement 1 cm in front of the nozzle, falling with 1/d². */
  dryer: {
    radius: radius(20), strength: { kind: 'number', min: 0, max: 100, default: 4, unit: 'cm³' }, falloff: falloff('smooth'),
    cone: { kind: 'number', min: 1, max: 89, default: 20, unit: '°' },
  },
  /** strength: kappa, the tangential displacement at 1 cm from the axis (kappa / r); core: the barrel radius. */
  brush: {
    radius: radius(3), strength: { kind: 'number', min: 0, max: 10, default: 0.5, unit: 'cm²' }, falloff: falloff('smooth'),
    core: { kind: 'number', min: 0.1, max: 10, default: 0.6, unit: 'cm' },
  },
  fluff: {
    radius: radius(4), falloff: falloff('constant'),
    min: { kind: 'number', min: 0, max: 10, default: 0.05, unit: 'cm' },
    max: { kind: 'number', min: 0, max: 10, default: 0.3, unit: 'cm' },
    seed: { kind: 'number', min: 0, max: 0xffffffff, default: 1, unit: '', integer: true },
  },
  /** Snake hook: the hair within the reach at the stroke's start follows the drag, its tips by `strength` of the motion, less toward the root. */
  grab: { radius: radius(3), strength: { kind: 'number', min: 0, max: 1, default: 1, unit: '' }, falloff: falloff('smooth') },
  /**
   * rate: how much the key hair nearest the brush's centre grows a step (below 0: shrinks), the wisp's strands in
   * proportion; shrink: 'trim' shortens along the hair's path, 'scale' keeps its whole shape, smaller, toward the root.
   */
  length: {
    radius: radius(3), rate: { kind: 'number', min: -5, max: 5, default: 0.5, unit: 'cm' }, falloff: falloff('smooth'),
    shrink: { kind: 'choice', values: ['trim', 'scale'], default: 'trim' },
  },
  /** strength: the share of the way a step turns the hair's first part toward the scalp's normal at its root. */
  puff: { radius: radius(4), strength: { kind: 'number', min: 0, max: 1, default: 0.3, unit: '' }, falloff: falloff('smooth') },
  /** strength: the share of the way a step moves each key node toward the mean of its neighbours. */
  smooth: { radius: radius(3), strength: { kind: 'number', min: 0, max: 1, default: 0.5, unit: '' }, falloff: falloff('smooth') },
  /**
   * mode 'key': strength is how far a step draws the wisp's strands toward its key hair (below 0: loosens them);
   * 'centre': the share of the way a step moves key nodes toward the brush's axis (below 0: away from it).
   */
  clump: {
    radius: radius(3), strength: { kind: 'number', min: -1, max: 1, default: 0.2, unit: '' }, falloff: falloff('smooth'),
    mode: { kind: 'choice', values: ['key', 'centre'], default: 'key' },
  },
  /** width: a, the half-width of the figure-eight (b = a / 2); period: braid length per full turn; start: along B from its root. */
  braid: {
    width: { kind: 'number', min: 0.2, max: 10, default: 1.5, unit: 'cm' },
    period: { kind: 'number', min: 0.5, max: 50, default: 7, unit: 'cm' },
    start: { kind: 'number', min: 1, max: 200, default: 8, unit: 'cm' },
    length: { kind: 'number', min: 0.5, max: 200, default: 12, unit: 'cm' },
    tightness: { kind: 'number', min: 0, max: 0.99, default: 0.8, unit: '' },
    tie: { kind: 'number', min: 0, max: 10, default: 1, unit: 'cm' },
  },
  /** steps of 1/60 s under gravity; bend: bending stiffness toward the shape before (0: limp); volume: hair keeping its volume. */
  settle: {
    steps: { kind: 'number', min: 1, max: 1200, default: 60, unit: 'steps', integer: true },
    bend: { kind: 'number', min: 0, max: 1, default: 0.25, unit: '' },
    volume: { kind: 'number', min: 0, max: 1, default: 0.5, unit: '' },
  },
  /** Scalp brushes: they edit the scalp (saved with it) and the hair regrows. radius: how far from the drawn line hair turns away. */
  part: { radius: { kind: 'number', min: PART_REACH.min, max: PART_REACH.max, default: 4, unit: 'cm' } },
  /** A dab that grows hair on the scalp within radius, at the groom's density. */
  add: { radius: scalpDab },
  /** A dab that leaves the scalp bare within radius (but not under locked or unselected hair). */
  delete: { radius: scalpDab },
} as const satisfies Record<string, Record<string, ParamSpec>>;

export type ToolName = keyof typeof TOOL_PARAMS;
export const TOOL_NAMES = Object.keys(TOOL_PARAMS) as ToolName[];
/** The tools that edit the scalp rather than the hair. */
export const SCALP_TOOLS = ['part', 'add', 'delete'] as const;
export type ScalpTool = typeof SCALP_TOOLS[number];
export const isScalpTool = (t: string): t is ScalpTool => (SCALP_TOOLS as readonly string[]).includes(t);

type Value<S> = S extends { kind: 'choice'; values: readonly (infer V)[] } ? V : number;
/** The resolved parameters of tool T. */
export type ToolParams<T extends ToolName> = { -readonly [K in keyof typeof TOOL_PARAMS[T]]: Value<typeof TOOL_PARAMS[T][K]> };

/** The defaults of tool T. */
export function defaultToolParams<T extends ToolName>(tool: T): ToolParams<T> {
  const out: Record<string, number | string> = {};
  for (const [k, spec] of Object.entries(TOOL_PARAMS[tool] as Record<string, ParamSpec>)) out[k] = spec.default;
  return out as ToolParams<T>;
}
