/** Short human names for the history panel: an operation, and a regrowth of the hair (a scalp edit, new parameters). */
import type { Operation } from './operation.ts';
import type { SelectionSpec } from '../tools/selection.ts';

const TOOL_LABELS: Record<Operation['tool'], string> = {
  comb: 'Comb', scissors: 'Cut', curler: 'Curl', dryer: 'Blow-dry', brush: 'Round brush', fluff: 'Fluff', grab: 'Grab', length: 'Grow', puff: 'Puff', smooth: 'Smooth', clump: 'Clump', braid: 'Braid', settle: 'Settle', lock: 'Lock', set: 'Selection set',
};

function selectionLabel(spec: SelectionSpec | undefined): string {
  if (!spec) return '';
  const parts: string[] = [];
  if (spec.regions?.length) parts.push(spec.regions.join(', '));
  if (spec.spheres?.length) parts.push(`${spec.spheres.length} brushed ${spec.spheres.length === 1 ? 'spot' : 'spots'}`);
  if (spec.set !== undefined) parts.push(`set “${spec.set}”`);
  if (!parts.length) return spec.invert ? ' · nothing' : '';
  return ` · ${spec.invert ? 'all but ' : ''}${parts.join(' + ')}`;
}

export function operationLabel(op: Operation): string {
  const mirror = 'symmetry' in op && op.symmetry ? ' · mirrored' : '';
  switch (op.tool) {
    case 'lock': return `${op.locked ? 'Lock' : 'Unlock'}${selectionLabel(op.selection)}${mirror}`;
    case 'set': return op.remove ? `Remove set “${op.name}”` : `Save set “${op.name}”${selectionLabel(op.selection)}`;
    case 'braid': return `Braid · ${op.clusters.map((c) => selectionLabel(c).replace(' · ', '') || 'all').join(' / ')}${mirror}`;
    case 'curler': return `Curl (${op.params.shape})${selectionLabel(op.selection)}${mirror}`;
    case 'length': return `${op.params.rate < 0 ? 'Shrink' : 'Grow'}${selectionLabel(op.selection)}${mirror}`;
    case 'clump': return `Clump (${op.params.mode === 'key' ? 'to the key hair' : 'to the centre'})${selectionLabel(op.selection)}${mirror}`;
    case 'settle': return `Settle · ${op.params.steps} steps${selectionLabel(op.selection)}${mirror}`;
    default: return `${TOOL_LABELS[op.tool]}${selectionLabel(op.selection)}${mirror}`;
  }
}

/** What makes the hair regrow with a fresh history: a scalp brush's dab (add, delete, paint a region), a growth direction, a parting line or all removed, the scalp reset, new parameters. */
export type Regrowth = 'add' | 'remove' | 'region' | 'lean' | 'part' | 'unpart' | 'reset' | 'params';

const REGROWTH_LABELS: Record<Regrowth, string> = {
  add: 'Add hair', remove: 'Delete hair', region: 'Paint region', lean: 'Growth direction', part: 'Part', unpart: 'Clear parts', reset: 'Reset scalp', params: 'Parameters',
};

/** One regrowth, of the changes drafted before it (several when dabs come while the hair regrows), each named once in order. */
export function regrowthLabel(changes: Iterable<Regrowth>): string {
  return [...new Set(changes)].map((c) => REGROWTH_LABELS[c]).join(' + ') || 'Scalp';
}
