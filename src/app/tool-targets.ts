/**
 * What every device's tool does in the editor (see src/input/tool-driver.ts):
 * the active tool's reach and mode, strokes sent to the editor, the selection
 * painted on the scalp, scalp paint and growth drags, and colour painted on the scalp.
 */
import { Vector3 } from 'three';
import { REGION_NAMES } from '../core/hair-area.ts';
import type { StrokeSettings, StrokeTool } from '../tools/stroke.ts';
import type { HeadPoint, ToolMode, ToolTarget } from '../input/tool-driver.ts';
import type { EditorTools } from './tool-panel.ts';
import { isHairTool } from './toolbar-tools.ts';
import { isScalpTool, TOOL_PARAMS, type ParamSpec } from '../tools/tool-params.ts';
import { MAX_PART_POINTS } from '../core/parting.ts';
import type { Vec3 } from '../core/vec3.ts';
import { selectionOf } from './tool-panel.ts';

/** Spacing of a drawn parting line's points, cm. */
const PART_STEP = 0.3;
import type { ScalpMessage, ToWorker } from '../editor/editor-protocol.ts';
import type { Viewport } from './viewport.ts';

export interface ToolTargetHost {
  tools: EditorTools;
  viewport: Viewport;
  post(msg: ToWorker): void;
  strokeSettings(tool: StrokeTool): StrokeSettings;
  /** The hair area as the editor has it now, or null before it answers. */
  scalp(): ScalpMessage | null;
  /** A spot was painted onto the selection. */
  selectionPainted(): void;
  /** The colour brush (the Colour panel's): while it is on, any tool's presses paint colour on the scalp. */
  colour: { readonly painting: boolean; readonly radius: number; dab(at: [number, number, number]): void; strokeDone(): void };
}

/** The region of head triangle `face` on `scalp`, or -1 where no hair grows. */
export function regionAt(scalp: ScalpMessage | null, face: number | undefined): number {
  if (!scalp || face === undefined) return -1;
  const t = scalp.triangles;
  let lo = 0, hi = t.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (t[mid] === face) return scalp.regions[mid];
    if (t[mid] < face) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}

/** Scales the active tool's reach by `factor` within its limits; false where the tool has none. */
export function scaleReach(tools: EditorTools, factor: number): boolean {
  const clamp = (v: number, min: number, max: number) => Math.min(max, Math.max(min, v));
  if (tools.tool === 'select') tools.selectRadius = clamp(tools.selectRadius * factor, 0.5, 10);
  else if (tools.tool === 'scalp') tools.scalp.radius = clamp(tools.scalp.radius * factor, 0.3, 8);
  else if (isHairTool(tools.tool) && 'radius' in TOOL_PARAMS[tools.tool]) {
    const p = tools.params[tools.tool], spec = (TOOL_PARAMS[tools.tool] as Record<string, ParamSpec>).radius as ParamSpec & { kind: 'number' };
    p.radius = clamp(Number(p.radius) * factor, spec.min, spec.max);
  } else return false;
  return true;
}

/** The apply button's target, and the select button's (it paints the selection, whichever tool is chosen); with the tool's reach. */
export function createToolTargets(host: ToolTargetHost): { apply: ToolTarget; select: ToolTarget; reach(): number } {
  const { tools, viewport, post } = host;
  const colour = host.colour;
  const reach = (): number => {
    if (colour.painting) return colour.radius;
    if (tools.tool === 'select') return tools.selectRadius;
    if (tools.tool === 'scalp') return tools.scalp.radius;
    if (tools.tool === 'braid') return tools.params.braid.width as number;
    return isHairTool(tools.tool) ? Number(tools.params[tools.tool].radius) : 0;
  };
  const mode = (): ToolMode => {
    const t = tools.tool;
    if (t === 'select' || colour.painting) return { kind: 'paint' };
    if (t === 'scalp') return tools.scalp.mode === 'growth' ? { kind: 'growth' } : { kind: 'paint' };
    if (isScalpTool(t)) return { kind: 'paint' };
    if (isHairTool(t) && t !== 'braid' && t !== 'settle') return { kind: 'stroke', tool: t };
    return { kind: 'none' };
  };
  const paintSelection = (c: Vector3): void => {
    const last = tools.spots.at(-1);
    if (last && c.distanceTo(new Vector3(...last.centre)) < tools.selectRadius / 2) return;
    tools.spots.push({ centre: [c.x, c.y, c.z], radius: tools.selectRadius });
    host.selectionPainted();
  };
  /** The parting line being drawn: head-frame points, pressed to let go. */
  let line: Vector3[] = [];
  const drawPart = (p: Vector3): void => {
    const last = line.at(-1);
    if (last && p.distanceTo(last) < PART_STEP || line.length >= MAX_PART_POINTS) return;
    line.push(p.clone());
    if (line.length >= 2) viewport.showArrow(line[0], p);
  };
  const finishPart = (): void => {
    const points = line.map((p): Vec3 => [p.x, p.y, p.z]);
    line = [];
    if (points.length < 2) return;
    const reach = Number(tools.params.part.radius);
    post({ type: 'scalpPart', points, reach });
    // A line off the mid plane has its mirror image; one along it is its own.
    if (tools.symmetry && points.some(([x]) => Math.abs(x) > reach / 2)) post({ type: 'scalpPart', points: points.map(([x, y, z]): Vec3 => [-x, y, z]), reach });
  };
  /** A scalp dab is dragged on: the dabs after the drag's first go on it, as one step of the history. */
  let dragging = false;
  const joins = (): { joins?: true } => {
    const on = dragging;
    dragging = true;
    return on ? { joins: true } : {};
  };
  /** A dab of the add or delete brush, and its mirror image with symmetry; delete keeps locked and unselected hair. */
  const dab = (tool: 'add' | 'delete', p: Vector3): void => {
    const radius = Number(tools.params[tool].radius);
    const centres: Vec3[] = tools.symmetry && Math.abs(p.x) > radius / 2 ? [[p.x, p.y, p.z], [-p.x, p.y, p.z]] : [[p.x, p.y, p.z]];
    const keep = tool === 'delete' ? { keep: { ...(selectionOf(tools) ? { selection: selectionOf(tools) } : {}) } } : {};
    for (const centre of centres) post({ type: 'scalpPaint', mode: tool === 'add' ? 'add' : 'remove', centre, radius, ...keep, ...joins() });
  };
  const apply: ToolTarget = {
    mode,
    beginStroke: (tool) => post({ type: 'strokeBegin', settings: host.strokeSettings(tool) }),
    sample: (s) => post({ type: 'strokeSample', sample: s }),
    endStroke: (commit) => post({ type: 'strokeEnd', commit }),
    growthDrag: (from: HeadPoint, to, finished) => {
      if (!finished) { viewport.showArrow(from.point, to); return; }
      const region = regionAt(host.scalp(), from.face);
      const dir = to.clone().sub(from.point);
      if (region < 0 || dir.length() < 0.3) return;
      post({ type: 'scalpGrowth', region, dir: [dir.x, dir.y, dir.z] });
    },
    paint: (at) => {
      if (colour.painting) { colour.dab([at.point.x, at.point.y, at.point.z]); return; }
      if (tools.tool === 'part') { drawPart(at.point); return; }
      if (tools.tool === 'add' || tools.tool === 'delete') { dab(tools.tool, at.point); return; }
      if (tools.tool !== 'scalp') { paintSelection(at.point); return; }
      const { mode: how, region, radius } = tools.scalp;
      if (how === 'growth') return;
      post({ type: 'scalpPaint', mode: how, centre: [at.point.x, at.point.y, at.point.z], radius, ...(region === 'auto' ? {} : { region: REGION_NAMES.indexOf(region) }), ...joins() });
    },
    idle: () => { viewport.showArrow(null); colour.strokeDone(); dragging = false; if (tools.tool === 'part') finishPart(); },
  };
  return { apply, select: { ...apply, mode: () => ({ kind: 'paint' }), paint: (at) => paintSelection(at.point) }, reach };
}
