/**
 * Which way a file's axes point: its up and its front (the way the face
 * looks), each a signed axis. Coif's head frame is y up, +z the face, +x the
 * head's left (right-handed); a file with other axes is turned into it.
 * Y up, +Z front is Coif's, Maya's and glTF's; Z up, -Y front Blender's;
 * scanners have their own (CT2Hair's heads lie with +X up, -Y front).
 */
export const SIGNED_AXES = ['+x', '-x', '+y', '-y', '+z', '-z'] as const;
export type SignedAxis = (typeof SIGNED_AXES)[number];

export interface Axes { up: SignedAxis; front: SignedAxis }

export const COIF_AXES: Axes = { up: '+y', front: '+z' };

function unit(a: SignedAxis): [number, number, number] {
  const v: [number, number, number] = [0, 0, 0];
  v['xyz'.indexOf(a[1])] = a[0] === '-' ? -1 : 1;
  return v;
}

/**
 * Axes from a user's words: an up of "x", "+x" ... "-z", and a front, which
 * defaults to Coif's +z, or -y for a z-up file (Blender's). Throws naming what is wrong.
 */
export function axesFrom(up: string, front?: string): Axes {
  const sign = (a: string) => (/^[xyz]$/.test(a) ? `+${a}` : a);
  const u = sign(up.toLowerCase()) as SignedAxis;
  if (!SIGNED_AXES.includes(u)) throw new Error(`up must be one of ${SIGNED_AXES.join(', ')} (got "${up}")`);
  const f = (front === undefined ? (u[1] === 'z' ? '-y' : '+z') : sign(front.toLowerCase())) as SignedAxis;
  if (!SIGNED_AXES.includes(f)) throw new Error(`front must be one of ${SIGNED_AXES.join(', ')} (got "${front}")`);
  const axes = { up: u, front: f };
  const problem = axesProblem(axes);
  if (problem) throw new Error(problem);
  return axes;
}

/** Why `axes` cannot be a frame (up and front along one axis), or null. */
export function axesProblem(axes: Axes): string | null {
  return axes.up[1] === axes.front[1] ? `up ${axes.up} and front ${axes.front} lie along one axis` : null;
}

/** Points (xyz triples, in place) from a frame with `axes` into Coif's: up becomes +y, front +z, and up × front (the left) +x. */
export function toCoifAxes(points: Float32Array, axes: Axes): Float32Array {
  if (axes.up === '+y' && axes.front === '+z') return points;
  const problem = axesProblem(axes);
  if (problem) throw new Error(problem);
  const u = unit(axes.up), f = unit(axes.front);
  const l = [u[1] * f[2] - u[2] * f[1], u[2] * f[0] - u[0] * f[2], u[0] * f[1] - u[1] * f[0]];
  for (let i = 0; i < points.length; i += 3) {
    const x = points[i], y = points[i + 1], z = points[i + 2];
    points[i] = l[0] * x + l[1] * y + l[2] * z;
    points[i + 1] = u[0] * x + u[1] * y + u[2] * z;
    points[i + 2] = f[0] * x + f[1] * y + f[2] * z;
  }
  return points;
}
