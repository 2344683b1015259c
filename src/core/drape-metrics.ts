/**
 * How well hair drapes, measured on the strands as exported (issue 16): the
 * share of long strands that end in a spike, and the share of the face hidden
 * behind hair seen from the front.
 *
 * Head frame throughout: cm, Y up, facing +Z, origin between the ear canals.
 * Fitted heads are scaled to this frame (head-frame.ts), so the face region,
 * given here in head-frame cm, lands on the eyes, nose and mouth of any of them.
 */
import { DoubleSide, Ray, Vector3 } from 'three';
import type { MeshBVH } from 'three-mesh-bvh';
import { headBvh } from './head-bvh.ts';
import type { HeadMesh } from './head-mesh.ts';
import type { Strands } from './strands.ts';

/** Strands shorter than this (cm) are never counted as spikes, nor among the strands they are a share of. */
export const SPIKE_MIN_LENGTH_CM = 8;
/** A spike's tip stands more than this far (cm) from the body's surface. */
export const SPIKE_OFF_BODY_CM = 3;
/**
 * A strand hangs when its last fifth drops at least this far (degrees) below
 * the horizontal, i.e. lies within 35° of straight down. Issue 16 words it as
 * "less than 35° below the horizontal" is a spike, but its figures (3.6% and
 * 6.6%) are what this reading gives (3.9% and 6.6%); the literal one gives
 * 0.1% and 0.6% (pass 35 as `minDropDeg`).
 */
export const SPIKE_MIN_DROP_DEG = 55;

/**
 * Share (0..1) of the strands at least SPIKE_MIN_LENGTH_CM long (along the
 * polyline) that end in a spike: the tip more than SPIKE_OFF_BODY_CM from the
 * head mesh, and the chord from the point at 80% of the arc length to the tip
 * dropping less than `minDropDeg` below the horizontal (or rising). 0 when no
 * strand is that long.
 */
export function spikeShare(head: HeadMesh, strands: Strands, bvh: MeshBVH = headBvh(head), minDropDeg = SPIKE_MIN_DROP_DEG): number {
  const p = strands.positions(), o = strands.offsets();
  const sinDrop = Math.sin((minDropDeg * Math.PI) / 180);
  const tip = new Vector3(), hit = { point: new Vector3(), distance: 0, faceIndex: 0 };
  let long = 0, spikes = 0;
  for (let s = 0; s < strands.strandCount; s++) {
    const a = o[s], b = o[s + 1];
    let len = 0;
    for (let j = a + 1; j < b; j++) len += segmentLength(p, j);
    if (!(len >= SPIKE_MIN_LENGTH_CM)) continue;
    long++;
    // The point at 80% of the arc length, on segment j (points j - 1 .. j), walking back from the tip.
    let back = 0.2 * len, j = b - 1;
    while (j > a + 1 && segmentLength(p, j) < back) back -= segmentLength(p, j--);
    const t = Math.min(1, back / (segmentLength(p, j) || 1));
    const k = j * 3, e = (b - 1) * 3;
    const dx = p[e] - (p[k] + (p[k - 3] - p[k]) * t);
    const dy = p[e + 1] - (p[k + 1] + (p[k - 2] - p[k + 1]) * t);
    const dz = p[e + 2] - (p[k + 2] + (p[k - 1] - p[k + 2]) * t);
    // Hanging: -dy / |d| >= sin(drop). Checked first, as it is cheap.
    if (-dy >= sinDrop * Math.hypot(dx, dy, dz)) continue;
    tip.set(p[e], p[e + 1], p[e + 2]);
    // The search stops at the first triangle within the threshold, and skips boxes beyond it (then gives null).
    const near = bvh.closestPointToPoint(tip, hit, SPIKE_OFF_BODY_CM, SPIKE_OFF_BODY_CM);
    if (!near || near.distance > SPIKE_OFF_BODY_CM) spikes++;
  }
  return long ? spikes / long : 0;
}

function segmentLength(p: Float32Array, j: number): number {
  const k = j * 3;
  return Math.hypot(p[k] - p[k - 3], p[k + 1] - p[k - 2], p[k + 2] - p[k - 1]);
}

/** An ellipse in the head frame's xy plane (cm): centre and semi-axes. */
export interface FaceFeature {
  name: string;
  x: number;
  y: number;
  rx: number;
  ry: number;
}

/**
 * The face as seen from the front: the eyes, the nose and the mouth, as
 * ellipses in head-frame cm around the mannequin's features (mannequin.ts:
 * eyelids at (±3.2, 1.0), the nose from its bridge at y 2.4 to its base at
 * -3.65, the lips from -4.3 to -6.75) with a few millimetres to spare; on the
 * fitted Lee Perry-Smith scan they hold its closed eyes, its nose with the
 * nostrils' wings and its lips. 40 cm² in all.
 */
export const FACE_FEATURES: readonly FaceFeature[] = [
  { name: 'right eye', x: -3.2, y: 1.1, rx: 1.8, ry: 1.1 },
  { name: 'left eye', x: 3.2, y: 1.1, rx: 1.8, ry: 1.1 },
  { name: 'nose', x: 0, y: -0.8, rx: 2.0, ry: 3.0 },
  { name: 'mouth', x: 0, y: -5.5, rx: 2.6, ry: 1.4 },
];

/**
 * The whole face as an oval from the brows to the chin and between the
 * temples (7.5 × 10 cm, centred at y -1): the region issue 16's figures of
 * the face covered were measured over (14% and 20% before the drape). It
 * reaches the temples, where side hair falls forward first.
 */
export const FACE_OVAL: readonly FaceFeature[] = [{ name: 'face', x: 0, y: -1, rx: 3.75, ry: 5 }];

/** Pixel size of the front view faceCoverage measures in, cm. */
export const FACE_PIXEL_CM = 0.1;
/** A face pixel is covered when at least this many distinct strands pass in front of the skin there. */
export const FACE_COVER_STRANDS = 3;

/**
 * The face region rasterised from the front at FACE_PIXEL_CM: pixel (i, j) is
 * centred at x = x0 + (i + 0.5) * pixel, y = y0 + (j + 0.5) * pixel; `depth` is
 * the z of the head's front surface there, +Infinity outside the face (or
 * where the front view misses the head), so that nothing is in front there.
 */
export interface FaceRaster {
  x0: number;
  y0: number;
  pixel: number;
  nx: number;
  ny: number;
  depth: Float32Array;
  /** Pixels in the face. */
  count: number;
}

export function faceRaster(head: HeadMesh, bvh: MeshBVH = headBvh(head), features: readonly FaceFeature[] = FACE_FEATURES): FaceRaster {
  const pixel = FACE_PIXEL_CM;
  const x0 = Math.min(...features.map((f) => f.x - f.rx)), x1 = Math.max(...features.map((f) => f.x + f.rx));
  const y0 = Math.min(...features.map((f) => f.y - f.ry)), y1 = Math.max(...features.map((f) => f.y + f.ry));
  const nx = Math.ceil((x1 - x0) / pixel), ny = Math.ceil((y1 - y0) / pixel);
  const depth = new Float32Array(nx * ny).fill(Infinity);
  const ray = new Ray(new Vector3(), new Vector3(0, 0, -1));
  // Rays start in front of everything the head has.
  let front = -Infinity;
  for (let i = 2; i < head.positions.length; i += 3) front = Math.max(front, head.positions[i]);
  let count = 0;
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
    const x = x0 + (i + 0.5) * pixel, y = y0 + (j + 0.5) * pixel;
    if (!features.some((f) => ((x - f.x) / f.rx) ** 2 + ((y - f.y) / f.ry) ** 2 <= 1)) continue;
    ray.origin.set(x, y, front + 1);
    const hit = bvh.raycastFirst(ray, DoubleSide);
    if (!hit) continue;
    depth[i + nx * j] = hit.point.z;
    count++;
  }
  return { x0, y0, pixel, nx, ny, depth, count };
}

/**
 * Share (0..1) of the face's pixels (faceRaster) in front of which at least
 * FACE_COVER_STRANDS distinct strands pass, seen orthographically from the
 * front (+Z toward the viewer); a strand is in front where its segment's z
 * exceeds the skin's. 0 for a head whose face the front view misses.
 */
export function faceCoverage(head: HeadMesh, strands: Strands, face: FaceRaster = faceRaster(head)): number {
  const { x0, y0, pixel, nx, ny, depth } = face;
  if (!face.count) return 0;
  const x1 = x0 + nx * pixel, y1 = y0 + ny * pixel;
  let back = Infinity;
  for (const d of depth) back = Math.min(back, d);
  const covers = new Uint8Array(nx * ny);
  // The strand that last counted at each pixel, so a strand counts once there however often it passes.
  const last = new Int32Array(nx * ny).fill(-1);
  const p = strands.positions(), o = strands.offsets();
  for (let s = 0; s < strands.strandCount; s++) {
    for (let j = o[s] + 1; j < o[s + 1]; j++) {
      const k = j * 3;
      const ax = p[k - 3], ay = p[k - 2], az = p[k - 1], bx = p[k], by = p[k + 1], bz = p[k + 2];
      if ((ax < x0 && bx < x0) || (ax > x1 && bx > x1) || (ay < y0 && by < y0) || (ay > y1 && by > y1) || (az < back && bz < back)) continue;
      // Samples at most half a pixel apart visit every pixel the segment crosses.
      const steps = Math.ceil(Math.hypot(bx - ax, by - ay) / (0.5 * pixel)) + 1;
      for (let q = 0; q <= steps; q++) {
        const t = q / steps;
        const i = Math.floor((ax + (bx - ax) * t - x0) / pixel), jj = Math.floor((ay + (by - ay) * t - y0) / pixel);
        if (i < 0 || jj < 0 || i >= nx || jj >= ny) continue;
        const v = i + nx * jj;
        if (last[v] === s || !(az + (bz - az) * t > depth[v])) continue;
        last[v] = s;
        if (covers[v] < 255) covers[v]++;
      }
    }
  }
  let covered = 0;
  for (let v = 0; v < covers.length; v++) if (covers[v] >= FACE_COVER_STRANDS) covered++;
  return covered / face.count;
}
