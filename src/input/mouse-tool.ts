/**
 * The mouse (or pen, or a finger) as a tool: the tool sits where the pointer
 * meets the hair, or the scalp, and keeps its last depth where the pointer
 * leaves them; the left button applies. Per tool:
 *  - comb, fluffing, curler: the tool points along the view ray, so the curler
 *    winds toward the viewer;
 *  - scissors: the blade runs along the view ray, so the drawn line cuts
 *    through every layer of hair behind it;
 *  - dryer: the nozzle stands off the hair toward the viewer and blows along the ray;
 *  - circular brush: the barrel lies across the drag, in the view plane;
 *  - grab: the hair taken moves with the pointer at the depth it was taken at,
 *    whatever passes under the pointer; the other brushes point along the ray
 *    (the clump's axis);
 *  - select and scalp: paint the head, seen through the hair.
 * A press off the hair and head does nothing (it may start an orbit instead).
 */
import { Vector3 } from 'three';
import { orientationLooking, fromQuaternion, type Pose } from './pose.ts';
import type { ToolDriver, ToolMode } from './tool-driver.ts';

/** What lies under the pointer, in the head frame. */
export interface Pick {
  point: Vector3;
  /** The view ray, unit. */
  ray: Vector3;
  on: 'hair' | 'head' | 'air';
  /** The head triangle hit, when on the head. */
  face?: number;
}

/** The view the pointer works in. */
export interface PointerView {
  readonly element: HTMLElement;
  /** The hair or head under a client pixel, nearest first; else the point `fallbackDepth` along the ray. */
  pick(clientX: number, clientY: number, fallbackDepth?: number, headOnly?: boolean): Pick;
  /** The camera's position and its up, in the head frame. */
  cameraInHead(): { position: Vector3; up: Vector3 };
  showCursor(pick: Pick | null, radius: number): void;
  /** A stroke is held: the view is not at rest, however long the pointer pauses. */
  interacting: boolean;
  invalidate(): void;
}

export interface MouseToolHost {
  mode(): ToolMode;
  /** The tool's reach, cm (the cursor's radius); 0 for none (the camera tool). */
  reach(): number;
}

/** The dryer's nozzle, cm in front of the hair it aims at. */
const DRYER_STANDOFF = 10;
/** Pixels the pointer moves before a press becomes a drag, and between samples. */
const DRAG_PX = 3;

export function attachMouseTool(view: PointerView, host: MouseToolHost, driver: ToolDriver): void {
  const canvas = view.element;
  let down: { id: number } | null = null;
  let last: { x: number; y: number; point: Vector3; depth: number } | null = null;
  /** The grab's depth along the ray while it holds hair, else null. */
  let grabbed: number | null = null;

  const painting = () => { const k = host.mode().kind; return k === 'paint' || k === 'growth'; };
  // Select and scalp brushes paint the scalp itself, seen through the hair.
  const pickAt = (x: number, y: number, depth?: number) => view.pick(x, y, depth, painting());
  const depthOf = (pick: Pick) => pick.point.distanceTo(view.cameraInHead().position);

  const poseOf = (pick: Pick): Pose => {
    const mode = host.mode();
    const tool = mode.kind === 'stroke' ? mode.tool : null;
    const position = tool === 'dryer' ? pick.point.clone().addScaledVector(pick.ray, -DRYER_STANDOFF) : pick.point;
    // The tool's right: across the drag (the brush's barrel), or before any drag across the screen's vertical.
    const drag = last ? pick.point.clone().sub(last.point) : null;
    const along = drag && drag.lengthSq() > 1e-8 ? drag : view.cameraInHead().up;
    const right = new Vector3().crossVectors(pick.ray, along);
    return { position: [position.x, position.y, position.z], orientation: fromQuaternion(orientationLooking(pick.ray, right)) };
  };
  const frame = (pick: Pick, apply: boolean) => driver.update({ pose: poseOf(pick), apply, ...(pick.on === 'head' ? { head: { point: pick.point, face: pick.face } } : {}) });

  canvas.addEventListener('pointerdown', (e) => {
    const mode = host.mode();
    if (e.button !== 0 || e.altKey || mode.kind === 'none' || down) return;
    const pick = pickAt(e.clientX, e.clientY);
    if (pick.on === 'air' || (painting() && pick.on !== 'head')) return;
    down = { id: e.pointerId };
    last = null;
    frame(pick, true);
    last = { x: e.clientX, y: e.clientY, point: pick.point, depth: depthOf(pick) };
    grabbed = mode.kind === 'stroke' && mode.tool === 'grab' ? last.depth : null;
    view.interacting = true;
    canvas.setPointerCapture(e.pointerId);
  });

  canvas.addEventListener('pointermove', (e) => {
    const hit = pickAt(e.clientX, e.clientY, last?.depth);
    const pick: Pick = down && grabbed !== null ? { on: 'air', ray: hit.ray, point: view.cameraInHead().position.clone().addScaledVector(hit.ray, grabbed) } : hit;
    view.showCursor(host.reach() > 0 ? pick : null, host.reach());
    if (!down || e.pointerId !== down.id || !last) return;
    if (Math.hypot(e.clientX - last.x, e.clientY - last.y) < DRAG_PX) return;
    frame(pick, true);
    last = { x: e.clientX, y: e.clientY, point: pick.point, depth: pick.on === 'air' ? last.depth : depthOf(pick) };
  });

  const finish = (e: PointerEvent, commit: boolean) => {
    if (!down || e.pointerId !== down.id) return;
    if (commit) driver.release(); else driver.cancel();
    // The button is up: a press cancelled by Escape is over too.
    driver.update({ pose: { position: [0, 0, 0], orientation: [0, 0, 0, 1] }, apply: false });
    down = null;
    last = null;
    grabbed = null;
    view.interacting = false;
    view.invalidate();
  };
  canvas.addEventListener('pointerup', (e) => finish(e, true));
  canvas.addEventListener('pointercancel', (e) => finish(e, false));
  // Capture lost without a pointerup (the window lost focus): the stroke so far is kept.
  canvas.addEventListener('lostpointercapture', (e) => finish(e, true));
  canvas.addEventListener('pointerleave', () => { if (!down) view.showCursor(null, 0); });
  // Keys go where the pointer is: over the view, a control still focused from the panel lets go of them.
  canvas.addEventListener('pointerenter', () => {
    const focused = document.activeElement;
    if (focused instanceof HTMLElement && focused !== document.body) focused.blur();
  });
}
