/**
 * Pointer gestures to tool samples, in the head frame. A stroke follows the
 * hair (or the scalp) under the pointer and keeps its last depth where the
 * pointer leaves them. Per tool:
 *  - comb, fluffing, curler: the tool sits where the pointer meets the hair;
 *    the curler winds toward the viewer;
 *  - scissors: the blade runs along the view ray, so the drawn line cuts
 *    through every layer of hair behind it (the blade plane through the view);
 *  - dryer: the nozzle stands off the hair toward the viewer and blows along the ray;
 *  - circular brush: the barrel lies across the drag, in the view plane;
 *  - select: paints spots on the scalp;
 *  - scalp: paints the hair area on the head (the hair is looked through), or,
 *    as a growth drag, gives the region pressed on the direction of the drag.
 * A click without a drag applies the tool once (a puff, a curl, a spot).
 */
import { Vector3 } from 'three';
import type { ToolSample } from '../tools/tool-sample.ts';
import type { StrokeTool } from '../tools/stroke.ts';
import type { Pick, Viewport } from './viewport.ts';
import { isHairTool, type AppTool } from './toolbar-tools.ts';

/** The dryer's nozzle, cm in front of the hair it aims at. */
const DRYER_STANDOFF = 10;
/** Pixels the pointer moves before a press becomes a drag, and between samples. */
const DRAG_PX = 3;

export interface GestureHost {
  tool(): AppTool;
  /** The reach of the active tool, cm (the cursor's radius). */
  reach(): number;
  beginStroke(tool: StrokeTool): void;
  sample(s: ToolSample): void;
  endStroke(commit: boolean): void;
  /** A dab of the select or scalp brush, on the head. */
  paint(at: Pick): void;
  /** The scalp tool drags growth directions rather than painting. */
  dragsGrowth(): boolean;
  growthDrag(from: Pick, to: Vector3): void;
}

export function sampleFor(tool: StrokeTool, pick: Pick, drag: Vector3 | null, viewport: Viewport): ToolSample {
  const p = pick.point, ray = pick.ray;
  const v = (x: Vector3): [number, number, number] => [x.x, x.y, x.z];
  switch (tool) {
    case 'dryer': return { position: v(p.clone().addScaledVector(ray, -DRYER_STANDOFF)), direction: v(ray) };
    case 'curler': return { position: v(p), direction: v(ray.clone().negate()) };
    case 'brush': {
      // The barrel across the drag; before any drag, across the screen's vertical.
      const along = drag && drag.lengthSq() > 1e-8 ? drag.clone() : new Vector3(0, 1, 0).applyQuaternion(viewport.camera.quaternion);
      const axis = new Vector3().crossVectors(ray, along);
      if (axis.lengthSq() < 1e-10) axis.set(1, 0, 0).applyQuaternion(viewport.camera.quaternion);
      return { position: v(p), direction: v(axis.normalize()) };
    }
    default: return { position: v(p), direction: v(ray) };
  }
}

export function attachGestures(viewport: Viewport, host: GestureHost): { cancel(): void } {
  const canvas = viewport.renderer.domElement;
  let down: { x: number; y: number; pick: Pick; id: number } | null = null;
  let stroking: StrokeTool | null = null;
  let last: { x: number; y: number; point: Vector3; depth: number } | null = null;

  const strokeTool = (): StrokeTool | null => {
    const t = host.tool();
    return isHairTool(t) && t !== 'braid' ? t : null;
  };
  const depthOf = (pick: Pick) => pick.point.distanceTo(viewport.camera.position);
  const emit = (tool: StrokeTool, pick: Pick) => {
    const drag = last ? pick.point.clone().sub(last.point) : null;
    host.sample(sampleFor(tool, pick, drag, viewport));
  };

  const painting = () => host.tool() === 'select' || host.tool() === 'scalp';
  // Select and scalp brushes paint the scalp itself, seen through the hair.
  const pickFor = (x: number, y: number, depth?: number) => viewport.pick(x, y, depth, painting());

  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || e.altKey || host.tool() === 'camera' || down) return;
    const pick = pickFor(e.clientX, e.clientY);
    if (painting()) {
      if (pick.on === 'air') return;
      if (!host.dragsGrowth()) host.paint(pick);
    } else if (!strokeTool() || pick.on === 'air') {
      return;
    }
    down = { x: e.clientX, y: e.clientY, pick, id: e.pointerId };
    viewport.interacting = true;
    last = { x: e.clientX, y: e.clientY, point: pick.point, depth: depthOf(pick) };
    canvas.setPointerCapture(e.pointerId);
  });

  canvas.addEventListener('pointermove', (e) => {
    const pick = pickFor(e.clientX, e.clientY, last?.depth);
    viewport.showCursor(host.tool() === 'camera' ? null : pick, host.reach());
    if (!down || e.pointerId !== down.id || !last) return;
    if (Math.hypot(e.clientX - last.x, e.clientY - last.y) < DRAG_PX) return;
    if (painting()) {
      if (host.dragsGrowth()) viewport.showArrow(down.pick.point, pick.point);
      else if (pick.on !== 'air') host.paint(pick);
    } else {
      const tool = strokeTool();
      if (!tool) return;
      if (!stroking) {
        stroking = tool;
        host.beginStroke(tool);
        emit(tool, down.pick);
      }
      emit(tool, pick);
    }
    last = { x: e.clientX, y: e.clientY, point: pick.point, depth: pick.on === 'air' ? last.depth : depthOf(pick) };
  });

  const finish = (e: PointerEvent, commit: boolean) => {
    if (!down || e.pointerId !== down.id) return;
    if (commit && host.tool() === 'scalp' && host.dragsGrowth() && last) host.growthDrag(down.pick, last.point);
    const tool = strokeTool();
    if (!stroking && commit && tool && tool !== 'comb' && tool !== 'brush' && tool !== 'scissors') {
      // A click: one puff, curl or tuft.
      host.beginStroke(tool);
      emit(tool, down.pick);
      stroking = tool;
    }
    end(commit);
  };
  /** Ends the stroke (kept or rolled back) and the drag. */
  const end = (commit: boolean) => {
    viewport.showArrow(null);
    if (stroking) host.endStroke(commit);
    stroking = null;
    down = null;
    last = null;
    viewport.interacting = false;
    viewport.invalidate();
  };
  canvas.addEventListener('pointerup', (e) => finish(e, true));
  canvas.addEventListener('pointercancel', (e) => finish(e, false));
  // Capture lost without a pointerup (the window lost focus): the stroke so far is kept.
  canvas.addEventListener('lostpointercapture', (e) => finish(e, true));
  canvas.addEventListener('pointerleave', () => { if (!down) viewport.showCursor(null, 0); });
  // Keys go where the pointer is: over the view, a control still focused from the panel lets go of them.
  canvas.addEventListener('pointerenter', () => {
    const focused = document.activeElement;
    if (focused instanceof HTMLElement && focused !== document.body) focused.blur();
  });

  return {
    /** Escape: the stroke in progress is rolled back. */
    cancel: () => end(false),
  };
}
