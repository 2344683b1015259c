/**
 * The modifiers that run after the tools, with their parameters' units,
 * ranges and defaults: the one table the style document, the session and the
 * Modifiers panel read (as TOOL_PARAMS is for the tools).
 *   start: where along the strand (a fraction of its length) the effect begins
 *   to fade in; roots never move.
 */
import type { ParamSpec } from '../tool-params.ts';
import type { SelectionSpec } from '../selection.ts';

const start = (d: number) => ({ kind: 'number', min: 0, max: 0.95, default: d, unit: '' }) as const;
const share = (d: number) => ({ kind: 'number', min: 0, max: 1, default: d, unit: '' }) as const;

export const MODIFIER_PARAMS = {
  /** amount: the largest sideways jitter of a node at the tip, cm. */
  frizz: { amount: { kind: 'number', min: 0, max: 2, default: 0.12, unit: 'cm' }, start: start(0.3) },
  /** amount: the largest displacement, cm; scale: the length along the strand over which it changes, cm. */
  noise: { amount: { kind: 'number', min: 0, max: 10, default: 0.8, unit: 'cm' }, scale: { kind: 'number', min: 0.5, max: 100, default: 6, unit: 'cm' }, start: start(0.15) },
  /** A helix about each strand: radius and period (length per turn) varied per strand by up to their variation (a share), at a random phase. */
  curl: {
    radius: { kind: 'number', min: 0, max: 5, default: 0.4, unit: 'cm' }, radiusVariation: share(0.6),
    period: { kind: 'number', min: 0.5, max: 50, default: 4, unit: 'cm' }, periodVariation: share(0.3), start: start(0.2),
  },
  /**
   * Each strand drawn toward its wisp's key hair (tighter) or pushed from it (looser) by a share drawn from
   * bias ± amount (1: onto the key hair, -1: twice as far out).
   */
  clump: { amount: share(0.5), bias: { kind: 'number', min: -1, max: 1, default: 0, unit: '' }, start: start(0.2) },
  /** fraction: the share of strands that stray; length: the share of each one's length that leaves the groom; lift: how far its tip goes, cm. */
  flyaways: { fraction: { kind: 'number', min: 0, max: 1, default: 0.03, unit: '' }, length: { kind: 'number', min: 0.05, max: 1, default: 0.4, unit: '' }, lift: { kind: 'number', min: 0, max: 20, default: 3, unit: 'cm' } },
} as const satisfies Record<string, Record<string, ParamSpec>>;

export type ModifierKind = keyof typeof MODIFIER_PARAMS;
export const MODIFIER_KINDS = Object.keys(MODIFIER_PARAMS) as ModifierKind[];

/** The resolved parameters of modifier K. */
export type ModifierParams<K extends ModifierKind> = { -readonly [P in keyof typeof MODIFIER_PARAMS[K]]: number };

/** One entry of the style's modifier list. */
export type Modifier = { [K in ModifierKind]: {
  kind: K;
  /** Off: kept in the list, not applied. */
  enabled: boolean;
  /** The random choices: the same seed and root give the same strand. */
  seed: number;
  /** The hair it changes (as a tool's selection, locks aside); none: all hair. */
  scope?: SelectionSpec;
  params: ModifierParams<K>;
} }[ModifierKind];

export function defaultModifierParams<K extends ModifierKind>(kind: K): ModifierParams<K> {
  const out: Record<string, number> = {};
  for (const [k, spec] of Object.entries(MODIFIER_PARAMS[kind] as Record<string, ParamSpec>)) out[k] = spec.default as number;
  return out as ModifierParams<K>;
}

/** A new modifier of `kind` with its defaults, on all hair. */
export function newModifier(kind: ModifierKind, seed = 1): Modifier {
  return { kind, enabled: true, seed, params: defaultModifierParams(kind) } as Modifier;
}
