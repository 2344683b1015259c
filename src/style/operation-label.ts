/** A short human name for an operation, as the history panel lists it. */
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
