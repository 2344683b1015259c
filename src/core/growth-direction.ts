/**
 * Growth directions (the paper §3.1): an initial orientation for every pore,
 * tangent to the scalp. Hair radiates from a crown whorl with a swirl, each region
 * can pull it toward its own direction, and an optional parting combs the top
 * away from a line. Plain data, so the UI can edit and save it.
 */
import { REGION_COUNT } from './hair-area.ts';
import { length3, type Vec3 } from './vec3.ts';
import { partingSide, validateParts, type Parting } from './parting.ts';

export interface RegionGrowth {
  /** Direction (head frame, need not be unit or tangent) the region's hair leans toward. */
  dir: Vec3;
  /** 0: radial from the whorl only, 1: `dir` only. */
  weight: number;
}

export interface GrowthDirections {
  /** Crown whorl, head frame cm. */
  whorl: Vec3;
  /** Swirl at the whorl, radians (positive: counter-clockwise seen from above); fades over a few cm. */
  twist: number;
  /** A parting line x = `x` (cm) over the top, hair combed away from it. */
  parting: { enabled: boolean; x: number };
  /** One entry per region (REGION_NAMES). */
  regions: RegionGrowth[];
  /** Parting lines drawn on the scalp (the Part tool): hair near each flows away from it. */
  parts?: Parting[];
}

/** Hair swept back from the face over the top, radiating from the crown whorl behind, sides and back falling down. */
export function defaultGrowthDirections(): GrowthDirections {
  const down: Vec3 = [0, -1, 0];
  return {
    whorl: [0.8, 11.4, -5.0],
    twist: 0.9,
    parting: { enabled: false, x: 2.5 },
    regions: [
      { dir: [0.5, 0.2, -1], weight: 0.85 }, { dir: [-0.5, 0.2, -1], weight: 0.85 },
      { dir: [0.25, 0, -1], weight: 0.85 }, { dir: [-0.25, 0, -1], weight: 0.85 },
      { dir: [0, -0.5, -1], weight: 0.3 },
      { dir: [0, -1, -0.15], weight: 0.6 }, { dir: [0, -1, -0.15], weight: 0.6 },
      { dir: down, weight: 0.5 }, { dir: down, weight: 0.5 },
      { dir: down, weight: 0.8 },
    ],
  };
}

/**
 * Where hair parts around the face: a point in front of the nose, head frame
 * cm. Pores in front of the ears turn away from it, more the nearer the face.
 */
const FACE_CENTRE: Vec3 = [0, -1, 14];
/** Depth (z, cm) from which pores feel the face's parting fully; behind z = 0 (the ears) not at all. */
const FACE_DEPTH = 7;

/** How much a pore at depth z (cm) feels the face's parting, 0..1, for `faceClear`. */
export function facePull(pz: number, faceClear: number): number {
  return faceClear * Math.min(1, Math.max(0, pz / FACE_DEPTH));
}

const away = new Float64Array(7);

/** Regions the parting acts on: fringe and top. */
const PARTED = [true, true, true, true, false, false, false, false, false, false];
/** Distance over which the whorl's swirl fades, cm. */
const TWIST_FALLOFF = 4;

/**
 * Unit growth direction at a scalp point (px, py, pz) with unit normal (nx, ny, nz)
 * in `region`, written into out[o..o+2]. Always tangent to the scalp.
 * `faceClear` (0..1): how far hair in front of the ears turns away from the
 * face, so that it flows up and back or to the sides, never over the eyes.
 */
export function growthDirection(
  out: Float32Array, o: number, dirs: GrowthDirections, region: number,
  px: number, py: number, pz: number, nx: number, ny: number, nz: number, faceClear = 0,
): Float32Array {
  // Radial from the whorl, in the tangent plane.
  let rx = px - dirs.whorl[0], ry = py - dirs.whorl[1], rz = pz - dirs.whorl[2];
  const dist = length3(rx, ry, rz);
  let rn = rx * nx + ry * ny + rz * nz;
  rx -= rn * nx; ry -= rn * ny; rz -= rn * nz;
  let rl = length3(rx, ry, rz);
  if (rl < 1e-6) {
    // At the whorl itself: fall back to backward-down.
    rx = 0; ry = -0.3; rz = -1;
    rn = rx * nx + ry * ny + rz * nz;
    rx -= rn * nx; ry -= rn * ny; rz -= rn * nz;
    rl = length3(rx, ry, rz) || 1;
  }
  rx /= rl; ry /= rl; rz /= rl;
  // Swirl: rotate about the normal, strongest at the whorl (Rodrigues, v ⟂ n).
  const angle = dirs.twist * Math.exp(-dist / TWIST_FALLOFF);
  const c = Math.cos(angle), s = Math.sin(angle);
  const cx = ny * rz - nz * ry, cy = nz * rx - nx * rz, cz = nx * ry - ny * rx;
  rx = rx * c + cx * s; ry = ry * c + cy * s; rz = rz * c + cz * s;

  const rule = dirs.regions[region];
  let wx = rule.dir[0], wy = rule.dir[1], wz = rule.dir[2], weight = rule.weight;
  if (dirs.parting.enabled && PARTED[region]) {
    wx = px >= dirs.parting.x ? 1 : -1; wy = -0.2; wz = 0;
    weight = 0.85;
  }
  const wl = length3(wx, wy, wz) || 1;
  let dx = rx * (1 - weight) + (wx / wl) * weight;
  let dy = ry * (1 - weight) + (wy / wl) * weight;
  let dz = rz * (1 - weight) + (wz / wl) * weight;
  const front = facePull(pz, faceClear);
  if (front > 0) {
    // Away from the face, in the tangent plane: up on the forehead, back at the temples.
    let ax = px - FACE_CENTRE[0], ay = py - FACE_CENTRE[1], az = pz - FACE_CENTRE[2];
    const an = ax * nx + ay * ny + az * nz;
    ax -= an * nx; ay -= an * ny; az -= an * nz;
    const al = length3(ax, ay, az), dl = length3(dx, dy, dz);
    if (al > 1e-6 && dl > 1e-6) {
      dx = dx / dl * (1 - front) + ax / al * front;
      dy = dy / dl * (1 - front) + ay / al * front;
      dz = dz / dl * (1 - front) + az / al * front;
    }
  }
  // A drawn part is the stylist's word: near its line hair leaves it sideways, keeping only the way it ran along it.
  if (dirs.parts) {
    for (const part of dirs.parts) {
      if (partingSide(part, px, py, pz, nx, ny, nz, away) === 0) continue;
      const w = away[3], l = length3(dx, dy, dz) || 1;
      const along = (dx * away[4] + dy * away[5] + dz * away[6]) / l;
      dx = dx / l * (1 - w) + (away[0] + along * away[4]) * w;
      dy = dy / l * (1 - w) + (away[1] + along * away[5]) * w;
      dz = dz / l * (1 - w) + (away[2] + along * away[6]) * w;
    }
  }
  const dn = dx * nx + dy * ny + dz * nz;
  dx -= dn * nx; dy -= dn * ny; dz -= dn * nz;
  let dl = length3(dx, dy, dz);
  if (dl < 1e-6) { dx = rx; dy = ry; dz = rz; dl = 1; }
  out[o] = dx / dl; out[o + 1] = dy / dl; out[o + 2] = dz / dl;
  return out;
}

/** Throws, naming the field, when a directions document is malformed. */
export function validateGrowthDirections(d: GrowthDirections): void {
  const finite3 = (v: unknown) => Array.isArray(v) && v.length === 3 && v.every((x) => Number.isFinite(x));
  if (!finite3(d.whorl)) throw new Error('growth directions: whorl must be three finite numbers');
  if (!Number.isFinite(d.twist)) throw new Error('growth directions: twist must be a finite number');
  if (typeof d.parting?.enabled !== 'boolean' || !Number.isFinite(d.parting.x)) throw new Error('growth directions: parting needs enabled (boolean) and x (number)');
  if (!Array.isArray(d.regions) || d.regions.length !== REGION_COUNT) throw new Error(`growth directions: regions must have ${REGION_COUNT} entries`);
  if (d.parts !== undefined) validateParts(d.parts);
  d.regions.forEach((r, i) => {
    if (!finite3(r.dir)) throw new Error(`growth directions: regions[${i}].dir must be three finite numbers`);
    if (!(r.weight >= 0 && r.weight <= 1)) throw new Error(`growth directions: regions[${i}].weight must be between 0 and 1`);
  });
}
