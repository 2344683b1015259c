/**
 * What every input device gives the app: the head's pose, the tool's pose and
 * three buttons. A mouse, a headset, a phone and a tracker all come down to
 * these, so the styling code is the same for each.
 *
 * Spaces: `Head` is the head frame (cm, the model's own); `World` is the view's
 * frame, in which the head turns about its origin; `Tracker` is a device's own
 * frame (metres, y up). A tool pose's orientation points the tool along its -Z
 * axis, with +X to the tool's right (the WebXR convention).
 */
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { Vec3 } from '../core/vec3.ts';

/** A rotation as x, y, z, w. */
export type Quat = [number, number, number, number];

export interface Pose {
  position: Vec3;
  orientation: Quat;
}

export interface Buttons {
  /** Cuts, combs, paints: the tool acts while it is held. */
  apply: boolean;
  /** Paints the selection on the scalp. */
  select: boolean;
  /** Held with a turn, or a stroke, for the finer variant. */
  modifier: boolean;
}

const basis = new Matrix4();
const up = new Vector3();

/** The orientation whose -Z is `forward` and whose +X lies along `right` (made square to forward); both need not be unit. */
export function orientationLooking(forward: Vector3, right: Vector3, out = new Quaternion()): Quaternion {
  const z = forward.clone().normalize().negate();
  const x = right.clone().addScaledVector(z, -right.dot(z));
  if (x.lengthSq() < 1e-12) x.set(1, 0, 0).addScaledVector(z, -z.x);
  if (x.lengthSq() < 1e-12) x.set(0, 1, 0).addScaledVector(z, -z.y);
  x.normalize();
  up.crossVectors(z, x);
  return out.setFromRotationMatrix(basis.makeBasis(x, up, z));
}

/** The tool's pointing direction, unit. */
export function forwardOf(q: Quaternion, out = new Vector3()): Vector3 {
  return out.set(0, 0, -1).applyQuaternion(q);
}

/** The tool's right, unit. */
export function rightOf(q: Quaternion, out = new Vector3()): Vector3 {
  return out.set(1, 0, 0).applyQuaternion(q);
}

export function toQuaternion(q: Quat, out = new Quaternion()): Quaternion {
  return out.set(q[0], q[1], q[2], q[3]);
}

export function fromQuaternion(q: Quaternion): Quat {
  return [q.x, q.y, q.z, q.w];
}
