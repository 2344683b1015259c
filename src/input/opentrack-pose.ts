/**
 * OpenTrack's "UDP over network" packet as a pose in the tracker protocol's
 * frame. The packet is 48 bytes: six little-endian float64, TX TY TZ (cm) and
 * Yaw Pitch Roll (degrees). OpenTrack's axes: TX+ the user's left (the camera's
 * right), TY+ up, TZ+ away from the screen; Yaw+ looks right, Pitch+ looks up,
 * Roll+ tilts toward the left shoulder.
 *
 * The protocol's `Tracker` frame (src/input/pose.ts): metres, right-handed,
 * y up, x to the right of a user facing the screen, z toward the user's back;
 * the head looks along its -Z.
 */
import { Euler, Quaternion } from 'three';
import type { Vec3 } from '../core/vec3.ts';
import type { Quat } from './pose.ts';

/** Bytes in one OpenTrack packet. */
export const OPENTRACK_PACKET_BYTES = 48;

const FIELDS = ['TX', 'TY', 'TZ', 'Yaw', 'Pitch', 'Roll'] as const;
const DEG = Math.PI / 180;
const euler = new Euler();
const quat = new Quaternion();

/**
 * The pose in one packet: p in metres and q (x y z w) in the tracker frame.
 * Throws an Error naming the problem for a packet that is not 48 bytes or
 * holds a value that is not finite.
 */
export function parseOpenTrackPacket(buf: Buffer | Uint8Array): { p: Vec3; q: Quat } {
  if (buf.byteLength !== OPENTRACK_PACKET_BYTES) throw new Error(`an OpenTrack packet is ${OPENTRACK_PACKET_BYTES} bytes (got ${buf.byteLength})`);
  const view = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  const v = FIELDS.map((field, i) => {
    const x = view.getFloat64(i * 8, true);
    if (!Number.isFinite(x)) throw new Error(`OpenTrack packet: ${field} is not a finite number (got ${x})`);
    return x;
  });
  const [tx, ty, tz, yaw, pitch, roll] = v;
  // TX counts to the user's left; the protocol's x counts to the right.
  const p: Vec3 = [-tx / 100, ty / 100, tz / 100];
  // Looking right turns the head clockwise seen from above, a negative turn about +y;
  // pitch (about +x) and roll (about +z) already turn the right way. YXZ: the yaw
  // is applied last, about the world's up, as a head's yaw is.
  quat.setFromEuler(euler.set(pitch * DEG, -yaw * DEG, roll * DEG, 'YXZ'));
  return { p, q: [quat.x, quat.y, quat.z, quat.w] };
}
