/**
 * Which hair an operation may touch. A selection is plain data anchored to the
 * scalp (regions by name, balls around root positions, saved sets by name), never
 * a list of indices, so it selects the same hair after density or wisp size
 * change. It is evaluated per wisp, on the wisp's key root; locked wisps are
 * never selected.
 */
import { REGION_NAMES } from '../core/hair-area.ts';
import type { Vec3 } from '../core/vec3.ts';
import type { Groom } from './groom.ts';

export type RegionName = typeof REGION_NAMES[number];

export interface SelectionSpec {
  /** Hair growing in any of these regions. */
  regions?: RegionName[];
  /** Hair whose root lies in any of these balls, head frame cm. */
  spheres?: { centre: Vec3; radius: number }[];
  /** A saved selection set, by name. */
  set?: string;
  /** Everything the rest does not select. */
  invert?: boolean;
}

export class SelectionError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'SelectionError';
  }
}

/** The saved set `name`, refused when missing or when it refers back to a set being resolved (`seen`). */
function savedSet(groom: Groom, name: string, seen: string[]): SelectionSpec {
  const saved = groom.sets.get(name);
  if (!saved) throw new SelectionError(`no selection set named "${name}"`);
  if (seen.includes(name)) throw new SelectionError(`selection set "${name}" refers to itself`);
  return saved;
}

/** 1 per wisp the spec selects, ignoring locks. An empty spec selects all hair. */
export function selectionMask(groom: Groom, spec: SelectionSpec | undefined, seen: string[] = []): Uint8Array {
  const model = groom.model;
  const wisps = model.wispOffsets.length - 1;
  const mask = new Uint8Array(wisps);
  const parts = spec && (spec.regions || spec.spheres || spec.set !== undefined);
  if (!parts) mask.fill(1);
  if (spec?.regions) {
    const ids = new Set(spec.regions.map((r) => REGION_NAMES.indexOf(r)));
    for (let w = 0; w < wisps; w++) if (ids.has(model.region[model.wispOffsets[w]])) mask[w] = 1;
  }
  if (spec?.spheres) {
    const kp = model.keys.positions(), ko = model.keys.offsets();
    for (let w = 0; w < wisps; w++) {
      const o = ko[w] * 3;
      for (const s of spec.spheres) {
        if ((kp[o] - s.centre[0]) ** 2 + (kp[o + 1] - s.centre[1]) ** 2 + (kp[o + 2] - s.centre[2]) ** 2 <= s.radius * s.radius) { mask[w] = 1; break; }
      }
    }
  }
  if (spec?.set !== undefined) {
    const inner = selectionMask(groom, savedSet(groom, spec.set, seen), [...seen, spec.set]);
    for (let w = 0; w < wisps; w++) mask[w] |= inner[w];
  }
  if (spec?.invert) for (let w = 0; w < wisps; w++) mask[w] ^= 1;
  return mask;
}

/** The wisps a tool may change: selected and not locked, ascending. */
export function selectedWisps(groom: Groom, spec: SelectionSpec | undefined): Uint32Array {
  const mask = selectionMask(groom, spec);
  const out: number[] = [];
  for (let w = 0; w < mask.length; w++) if (mask[w] && !groom.locked[w]) out.push(w);
  return Uint32Array.from(out);
}

const MIRRORED_REGION = (name: RegionName): RegionName =>
  (name.endsWith(' left') ? name.replace(/ left$/, ' right') : name.endsWith(' right') ? name.replace(/ right$/, ' left') : name) as RegionName;

/** The spec mirrored across the head's mid plane (x = 0); saved sets are resolved and mirrored too. */
export function mirrorSelection(groom: Groom, spec: SelectionSpec | undefined, seen: string[] = []): SelectionSpec | undefined {
  if (!spec) return spec;
  const out: SelectionSpec = {};
  if (spec.regions) out.regions = spec.regions.map(MIRRORED_REGION);
  if (spec.spheres) out.spheres = spec.spheres.map((s) => ({ centre: [-s.centre[0], s.centre[1], s.centre[2]], radius: s.radius }));
  if (spec.set !== undefined) {
    const inner = mirrorSelection(groom, savedSet(groom, spec.set, seen), [...seen, spec.set]) ?? {};
    if (inner.invert) throw new SelectionError(`selection set "${spec.set}" is inverted and cannot be mirrored inside another selection`);
    // A set of all hair makes the union all hair.
    if (!inner.regions && !inner.spheres) return spec.invert ? { invert: true } : {};
    // A spec holds one set reference, so the mirrored set is inlined.
    out.regions = [...(out.regions ?? []), ...(inner.regions ?? [])];
    out.spheres = [...(out.spheres ?? []), ...(inner.spheres ?? [])];
  }
  if (spec.invert) out.invert = true;
  return out;
}
