/**
 * A stroke that reaches the whole selection at once ("curl the selection",
 * "fluff the selection"), as an ordinary stroke operation so the style document
 * replays it like any other.
 *  - curler: one sample per selected wisp, on its key hair a third of the way
 *    down, winding outward from the head's centre; each wisp curls from there;
 *  - fluffing: one sample at the head's centre with the largest reach.
 */
import type { Groom } from './groom.ts';
import { selectionMask } from './selection.ts';
import type { StrokeSettings } from './stroke.ts';
import type { ToolSample } from './tool-sample.ts';
import { TOOL_PARAMS } from './tool-params.ts';

/** Where down the key hair the curl of a selection starts, as a share of its nodes. */
const CURL_FROM = 1 / 3;

export function selectionStroke(groom: Groom, settings: StrokeSettings & { tool: 'curler' | 'fluff' }): StrokeSettings & { path: ToolSample[] } {
  if (settings.tool === 'fluff') {
    return { ...settings, params: { ...settings.params, radius: TOOL_PARAMS.fluff.radius.max }, path: [{ position: [0, 0, 0], direction: [0, 1, 0] }] };
  }
  const mask = selectionMask(groom, settings.selection);
  const keys = groom.model.keys, ko = keys.offsets(), kp = keys.positions();
  const path: ToolSample[] = [];
  for (let w = 0; w < mask.length; w++) {
    if (!mask[w] || groom.locked[w]) continue;
    const count = ko[w + 1] - ko[w];
    if (count < 3) continue;
    const o = (ko[w] + Math.max(1, Math.round((count - 1) * CURL_FROM))) * 3;
    const x = kp[o], y = kp[o + 1], z = kp[o + 2], len = Math.hypot(x, y, z) || 1;
    path.push({ position: [x, y, z], direction: [x / len, y / len, z / len] });
  }
  if (!path.length) throw new Error('nothing selected to apply the tool to (all hair selected is locked, or the selection is empty)');
  return { ...settings, path };
}
