/**
 * A procedural mannequin bust (a hairdresser's practice head): a signed distance function
 * made of ellipsoids and capsules joined by smooth unions and subtractions, triangulated
 * by `extractIsosurfaceOnGrid`.
 *
 * Head frame throughout: centimetres, Y up, facing +Z, origin midway between the
 * ear canals. `ax` is |x|: the bust is mirror-symmetric, so each paired part
 * (eyes, cheeks, jaw, ears, shoulders) is written once for the +x side.
 */

import { type HeadMesh } from './head-mesh.ts';
import { extractIsosurfaceOnGrid } from './isosurface.ts';

// ---------------------------------------------------------------------------
// Distance primitives, scalar arguments so that evaluation allocates nothing.

/** Approximate distance to an axis-aligned ellipsoid (exact on the surface, good near it). */
function ellipsoid(x: number, y: number, z: number, cx: number, cy: number, cz: number, rx: number, ry: number, rz: number): number {
  const px = (x - cx) / rx, py = (y - cy) / ry, pz = (z - cz) / rz;
  const k0 = Math.sqrt(px * px + py * py + pz * pz);
  const k1 = Math.sqrt((px * px) / (rx * rx) + (py * py) / (ry * ry) + (pz * pz) / (rz * rz));
  return k1 > 1e-9 ? (k0 * (k0 - 1)) / k1 : -Math.min(rx, ry, rz);
}

/** Distance to a capsule from a to b whose radius goes linearly from ra to rb. */
function taperedCapsule(
  x: number, y: number, z: number,
  ax: number, ay: number, az: number, ra: number,
  bx: number, by: number, bz: number, rb: number,
): number {
  const ux = bx - ax, uy = by - ay, uz = bz - az;
  const t = Math.min(1, Math.max(0, ((x - ax) * ux + (y - ay) * uy + (z - az) * uz) / (ux * ux + uy * uy + uz * uz)));
  const dx = x - ax - ux * t, dy = y - ay - uy * t, dz = z - az - uz * t;
  return Math.sqrt(dx * dx + dy * dy + dz * dz) - (ra + (rb - ra) * t);
}

/** Like `ellipsoid`, with the ellipsoid turned about Y so its x axis points along (cos a, 0, -sin a). */
function yawedEllipsoid(x: number, y: number, z: number, cx: number, cy: number, cz: number, rx: number, ry: number, rz: number, cosA: number, sinA: number): number {
  const dx = x - cx, dz = z - cz;
  return ellipsoid(dx * cosA - dz * sinA, y, dx * sinA + dz * cosA, 0, cy, 0, rx, ry, rz);
}

/** Approximate signed distance, in the plane, to an ellipse of semi-axes a, b centred at the origin. */
function ellipse2(p: number, q: number, a: number, b: number): number {
  const k0 = Math.sqrt((p * p) / (a * a) + (q * q) / (b * b));
  const k1 = Math.sqrt((p * p) / (a * a * a * a) + (q * q) / (b * b * b * b));
  return k1 > 1e-9 ? (k0 * (k0 - 1)) / k1 : -Math.min(a, b);
}

/** 0 below e0, 1 above e1, smooth in between. */
function smoothstep(e0: number, e1: number, v: number): number {
  const t = Math.min(1, Math.max(0, (v - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

/** Smooth union: min blended over a band of width k, which rounds the crease into a fillet. */
function smin(a: number, b: number, k: number): number {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - h * h * k * 0.25;
}

/** Smooth subtraction of b from a over a band of width k. */
function ssub(a: number, b: number, k: number): number {
  return -smin(-a, b, k);
}

// ---------------------------------------------------------------------------
// Parts of the bust. Each returns a signed distance in cm (negative inside).

/** Skull: a long ellipsoid with a fuller, more upright forehead blended on. */
function cranium(ax: number, y: number, z: number): number {
  const vault = ellipsoid(ax, y, z, 0, 3.2, -0.6, 7.6, 9.8, 9.4);
  const forehead = ellipsoid(ax, y, z, 0, 5.2, 2.6, 6.2, 6.4, 6.9);
  return smin(vault, forehead, 3);
}

/** Face mass below the brow, cheeks and cheekbones, the jaw and the chin. */
function face(ax: number, y: number, z: number): number {
  let d = ellipsoid(ax, y, z, 0, -2.5, 2.8, 5.3, 7.4, 6.6);
  d = smin(d, ellipsoid(ax, y, z, 3.9, -2.6, 5.4, 2.2, 2.4, 2.4), 2.5); // soft cheeks
  d = smin(d, ellipsoid(ax, y, z, 4.7, -0.3, 5.3, 2.1, 1.4, 2.6), 1.5); // cheekbones
  d = smin(d, ellipsoid(ax, y, z, 4.6, -3.3, 2.6, 1.8, 3.0, 3.0), 3); // side of the face over the jaw muscle
  // Mandible: a ramus rising toward the ear and a body running to the chin.
  d = smin(d, taperedCapsule(ax, y, z, 4.5, -2.5, -0.2, 1.1, 4.0, -7.0, 0.6, 1.1), 2.5);
  d = smin(d, taperedCapsule(ax, y, z, 4.0, -7.0, 0.6, 1.1, 1.7, -9.3, 6.4, 1.2), 2.5);
  d = smin(d, ellipsoid(ax, y, z, 0, -8.8, 7.3, 2.2, 1.8, 2.0), 1.5); // chin
  d = smin(d, ellipsoid(ax, y, z, 0, -5.8, 5.5, 3.6, 3.2, 4.3), 2); // muzzle: the curved dental arch under the lips
  return d;
}

// The brow follows the forehead's curve back toward the temples.
const BROW_COS = Math.cos((25 * Math.PI) / 180), BROW_SIN = Math.sin((25 * Math.PI) / 180);

/** Brow ridge, gentle eye sockets with closed lids, nose and lips, modelled onto the face. */
function features(ax: number, y: number, z: number, d: number): number {
  // Brow ridge: the two brows meet over the nose, so they are blended with their mirror images
  // rather than mirrored by |x|, which would leave a crease down the middle.
  const browNear = yawedEllipsoid(ax, y, z, 2.6, 3.3, 8.5, 2.5, 0.85, 1.0, BROW_COS, BROW_SIN);
  const browFar = yawedEllipsoid(-ax, y, z, 2.6, 3.3, 8.5, 2.5, 0.85, 1.0, BROW_COS, BROW_SIN);
  d = smin(d, smin(browNear, browFar, 1), 1.2);
  d = ssub(d, ellipsoid(ax, y, z, 3.2, 1.2, 9.3, 2.0, 1.4, 1.6), 1.2); // eye socket
  d = smin(d, ellipsoid(ax, y, z, 3.2, 1.0, 7.3, 1.4, 1.05, 1.3), 0.6); // closed eyelid over the eyeball
  // Nose: a narrow bridge widening to a rounded tip, over a broad base carrying the wings (alae).
  // (Narrowed by scaling x; dividing by the scale keeps the distance from overstating.)
  let nose = taperedCapsule(ax * 1.6, y, z, 0, 2.4, 9.0, 0.6, 0, -2.2, 11.1, 1.0) / 1.6;
  nose = smin(nose, ellipsoid(ax, y, z, 0, -2.4, 11.2, 0.85, 0.85, 0.8), 1.0); // tip
  nose = smin(nose, ellipsoid(ax, y, z, 0, -2.9, 10.2, 1.65, 0.75, 1.1), 1.0); // base and alae
  d = smin(d, nose, 1.0);
  // Lips: two soft rolls joined with little smoothing, so the mouth line is the crease between them.
  const lips = Math.min(ellipsoid(ax, y, z, 0, -4.9, 9.45, 2.3, 0.62, 0.95), ellipsoid(ax, y, z, 0, -6.05, 9.25, 2.0, 0.7, 0.9));
  d = smin(d, lips, 0.5);
  return d;
}

// Ear frame: the ear's flat faces lateral-and-forward, hinged at its front root and flared
// out toward the back, as real ears are, and its long axis leans back a little.
// u is the lateral normal of the ear, w runs back along it, v up along it.
const EAR_FLARE = (22 * Math.PI) / 180, EAR_LEAN = (12 * Math.PI) / 180;
const FLARE_C = Math.cos(EAR_FLARE), FLARE_S = Math.sin(EAR_FLARE);
const LEAN_C = Math.cos(EAR_LEAN), LEAN_S = Math.sin(EAR_LEAN);
const EAR_ROOT_X = 7.25, EAR_ROOT_Z = 1.0;

/**
 * One ear: a rim (helix) as a tube around an egg-shaped outline, fading out at the front
 * bottom where the concha opens; a membrane inside it, hollowed to sit below the rim, with an
 * antihelix ridge and a deeper concha bowl; a tragus in front of the bowl and a lobe below.
 */
function ear(ax: number, y: number, z: number): number {
  const rx = ax - EAR_ROOT_X, rz = z - EAR_ROOT_Z;
  const u = rx * FLARE_C + rz * FLARE_S;
  const wf = rx * FLARE_S - rz * FLARE_C;
  const w = wf * LEAN_C - y * LEAN_S, v = wf * LEAN_S + y * LEAN_C;
  // Helix: distance to the outline in the ear plane, and off the plane at the tube's height.
  const dw = w - 1.9, dv = v - 0.45;
  const outline = ellipse2(dw, dv, 1.7, 2.75);
  const around = (0.8 * dw) / 1.7 + (0.6 * dv) / 2.6; // about -1 at the front bottom
  const tube = 0.5 * smoothstep(-1.0, -0.45, around);
  const du = u - 0.45;
  let d = Math.sqrt(outline * outline + du * du) - tube;
  d = smin(d, ellipsoid(u, v, w, 0.15, 0.45, 1.9, 0.45, 2.6, 1.7), 0.3); // membrane
  d = ssub(d, ellipsoid(u, v, w, 0.95, 0.3, 1.85, 0.55, 2.0, 1.25), 0.3); // scapha and fossa
  d = smin(d, taperedCapsule(u, v, w, 0.4, -0.9, 1.6, 0.3, 0.4, 1.8, 2.1, 0.3), 0.3); // antihelix
  d = ssub(d, ellipsoid(u, v, w, 0.65, -0.5, 1.1, 0.5, 0.9, 0.75), 0.5); // concha
  d = smin(d, ellipsoid(u, v, w, 0.45, -0.5, 0.05, 0.45, 0.6, 0.45), 0.5); // tragus
  d = smin(d, ellipsoid(u, v, w, 0.2, -2.2, 1.5, 0.45, 0.95, 1.0), 0.6); // lobe
  return d;
}

/** Neck, trapezius slope, shoulders and chest, cut flat at the bottom. */
function body(ax: number, y: number, z: number): number {
  let d = taperedCapsule(ax, y, z, 0, -5, -1.2, 4.9, 0, -21, -0.6, 5.6); // neck
  if (y > -5) return d; // Nothing below reaches this high, not even through its blend.
  d = smin(d, taperedCapsule(ax, y, z, 2.5, -16, -2.4, 3.4, 15.5, -21, -1.2, 3.3), 5); // trapezius
  // The arms, cut off with the bust: a shoulder cap going down into the upper arm.
  d = smin(d, taperedCapsule(ax, y, z, 16.2, -24.2, -0.8, 3.9, 15.6, -36, -0.5, 3.7), 3);
  d = smin(d, ellipsoid(ax, y, z, 0, -27.5, 1.5, 12, 7, 6.8), 6); // chest
  d = smin(d, ellipsoid(ax, y, z, 0, -25.5, -2, 12.5, 7.5, 7), 4); // upper back
  d = smin(d, ellipsoid(ax, y, z, 0, -33, -0.3, 17.5, 12, 9), 4); // trunk
  return ssub(d, y + 34, 2.5); // bottom cut, its edge rounded as on a finished bust
}

/**
 * Signed distance to the whole bust, cm. Detailed parts are evaluated only inside boxes
 * around them, drawn wide enough that outside them the part could not move the surface;
 * this keeps sampling fast.
 */
function bustDistance(x: number, y: number, z: number): number {
  const ax = Math.abs(x);
  // A sphere around the whole head: beyond it, its distance is a safe stand-in for the head's.
  const hy = y - 1.3, hz = z - 1;
  let head = Math.sqrt(ax * ax + hy * hy + hz * hz) - 14;
  if (head < 3) {
    head = cranium(ax, y, z);
    if (z > -7 && y < 8) head = smin(head, face(ax, y, z), 3);
    if (z > 4.5 && ax < 7 && y > -9 && y < 5.5) head = features(ax, y, z, head);
    if (ax > 5.5 && y > -5 && y < 5.5 && z > -5 && z < 3.5) head = smin(head, ear(ax, y, z), 0.6);
  }
  // The body's top (the neck's end cap) is at y = 0.2, so above that height is a lower bound.
  const torso = y < 3 ? body(ax, y, z) : y - 0.2;
  return smin(head, torso, 2);
}

// Tetrahedron offsets for the gradient: four samples instead of six central differences.
const TETRA = [1, -1, -1, -1, -1, 1, -1, 1, -1, 1, 1, 1];

/** Unit normals from the gradient of the distance, smoother than face averages on a grid mesh. */
function gradientNormals(positions: Float32Array): Float32Array {
  const normals = new Float32Array(positions.length);
  const h = 0.02;
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    let gx = 0, gy = 0, gz = 0;
    for (let t = 0; t < 12; t += 3) {
      const f = bustDistance(x + h * TETRA[t], y + h * TETRA[t + 1], z + h * TETRA[t + 2]);
      gx += TETRA[t] * f; gy += TETRA[t + 1] * f; gz += TETRA[t + 2] * f;
    }
    const len = Math.sqrt(gx * gx + gy * gy + gz * gz);
    if (!(len > 0)) throw new Error(`no distance gradient at vertex ${i / 3}`);
    normals[i] = gx / len; normals[i + 1] = gy / len; normals[i + 2] = gz / len;
  }
  return normals;
}

// ---------------------------------------------------------------------------
// Sampling grid. The face and ears need about twice the resolution of the torso, so the grid
// is graded per axis: fine around the head, coarse outside it.

/**
 * Node coordinates (cm) from `start` toward `end` (at least reaching it): spacing `fine` within
 * fineLo..fineHi, ramping to `coarse` over one coarse step outside. Stepping outward from a
 * node at 0 gives a half axis that mirrors into a symmetric one.
 */
function gradedNodes(start: number, end: number, fine: number, coarse: number, fineLo: number, fineHi: number): number[] {
  const nodes = [start];
  const dir = Math.sign(end - start);
  for (let c = start; dir * (end - c) > 0;) {
    const outside = Math.max(fineLo - c, c - fineHi, 0) / coarse;
    c += dir * (fine + (coarse - fine) * Math.min(1, outside));
    nodes.push(c);
  }
  return nodes;
}

/**
 * A smooth, stylised adult mannequin bust in the head frame (cm, Y up, facing +Z,
 * origin between the ear canals), closed by a flat cut at y = -34.
 * `cellSize` is the grid step around the head in cm (default 0.45, about 37,000 triangles;
 * the torso gets 2.25 times it); smaller gives more triangles.
 */
export function createMannequin(options: { cellSize?: number } = {}): HeadMesh {
  const fine = options.cellSize ?? 0.45, coarse = 2.25 * fine;
  if (!(fine > 0)) throw new Error(`cellSize must be positive, got ${fine}`);
  // x mirrored about 0 so the mesh is exactly symmetric; fine across the head and ears. Every
  // axis ends beyond the bust (top 13.1, chin 10.6 below the origin, cut at -34, back -10,
  // nose 12.4, shoulders 20.2), so the outermost nodes are all outside.
  const half = gradedNodes(0, 21.2, fine, coarse, 0, 10);
  const axes = {
    xs: new Float64Array([...half.slice(1).reverse().map((c) => -c), ...half]),
    ys: new Float64Array(gradedNodes(-34.8, 14, fine, coarse, -12.5, 14)),
    zs: new Float64Array(gradedNodes(-11, 13.2, fine, fine, -11, 13.2)),
  };
  // The distance is built from near-exact parts and 1-Lipschitz blends; a little slack covers
  // the ellipsoid approximation. (Checked: the mesh is identical with every point sampled.)
  const { positions, indices } = extractIsosurfaceOnGrid(bustDistance, axes, { lipschitz: 1.25 });
  return { name: 'mannequin', positions, normals: gradientNormals(positions), indices };
}
