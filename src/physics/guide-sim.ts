/**
 * The key hairs' dynamics: dynamic follow-the-leader (Müller, Kim, Chentanez
 * 2012). Each step predicts every node by Verlet under gravity, the head's
 * motion and wind, draws it toward the hair around it and out of dense hair
 * (HairGrid), turns each segment back toward its rest direction in a frame
 * carried down the strand from the root (bending and twist stiffness, as
 * TressFX's local shape constraints), pushes it out of the body (BodySdf),
 * and puts it back at its segment's rest length from its parent, root first:
 * segments are inextensible by construction and one pass costs what a
 * regrowth does. The follow-the-leader correction is fed back into the
 * parent's velocity, which damps the lag it would cause.
 *
 * Nodes are kept in the head frame, where the roots, the body and the rest
 * shape stand still. The head's pose in the world (rotation q, translation
 * t, cm) enters as inertia: when it changes, the nodes' last motion is carried
 * into the new frame (what stays put in the world moves in the head's), and
 * gravity turns with it. A still head costs no transform at all.
 *
 * Sag-free rest (gravity preloading, linearised): with `sagFree`, each node
 * carries a constant force that balances its weight in the pose the style was
 * made in, fixed to the head. With the head still in that pose nothing moves;
 * a tilt or a turn moves the hair by the difference and by inertia.
 *
 * Fixed step SIM_DT, no randomness, a fixed order of operations: the same
 * inputs give the same nodes, bit for bit.
 */
import type { ContourBuffers } from '../core/contour-buffers.ts';
import { pushOut, SKIN_MARGIN } from '../core/contour-buffers.ts';
import type { BodySdf } from './body-sdf.ts';
import { sampleSdf } from './body-sdf.ts';
import { HairGrid } from './hair-grid.ts';

/** Seconds a step: the app's frame. */
export const SIM_DT = 1 / 60;

export interface SimSettings {
  /** m/s², along the world's -Y. */
  gravity: number;
  /** The rest shape holds against gravity in the style's pose (see above). */
  sagFree: boolean;
  /** 0..1 a step: how far each segment turns back to its rest direction in its parent's frame, at the tip. */
  bend: number;
  /** The same at the root, going over to `bend` at `rootReach` of the length: a follicle holds its hair's angle. */
  rootBend: number;
  rootReach: number;
  /** 0..1 a step at the root: pull toward the rest position, fading to 0 at `shapeReach` of the length. */
  shape: number;
  shapeReach: number;
  /** Air drag, 1/s: velocity falls by e^(-drag t). */
  drag: number;
  /** Müller's s_damping, 0..1: share of a child's follow-the-leader correction fed back to its parent. */
  ftlDamping: number;
  /** 0..1 a step: how far a node in hair denser than `packing` moves down the density gradient. */
  volume: number;
  /** The share of space fibres fill in the densest loose hair. */
  packing: number;
  /** 0..1 a step: how far a node's velocity is drawn to the hair's around it. */
  friction: number;
  /** 0..1 a step: velocity lost by a node touching the body. */
  bodyFriction: number;
}

/**
 * Live motion on a styled groom: stiff toward the style, which holds against
 * gravity. No hair grid: the style keeps its volume, the air damps the swing,
 * and a step costs half as much (the drape keeps the grid).
 */
export const LIVE_SETTINGS: Readonly<SimSettings> = {
  gravity: 9.81, sagFree: true, bend: 0.5, rootBend: 0.9, rootReach: 0.3, shape: 0.05, shapeReach: 1.2, drag: 4, ftlDamping: 0.9,
  volume: 0, packing: 0.1, friction: 0, bodyFriction: 0.3,
};

/** A fibre's cross-section, cm²: 80 µm across. */
const FIBRE_AREA = Math.PI * 0.004 * 0.004;
const CM_PER_M = 100;
/** Steps between hair–hair interactions. */
const GRID_EVERY = 2;
/** How far beyond the rest shape the hair grid reaches, cm. */
const GRID_MARGIN = 4;
/** The most clearance from the skin a push restores: less where the node sat closer at rest (roots sit on the skin). */
const CLEARANCE = SKIN_MARGIN;

export interface SimBody {
  sdf: BodySdf;
  /** Deep inside, where the field has no gradient, nodes leave by the contour buffers. */
  buffers: ContourBuffers;
}

export type Quat = readonly [number, number, number, number];
export type Vec3 = readonly [number, number, number];
/** A field over the head frame: acceleration in cm/s² written into out[0..2]; false where there is none. */
export type WindField = (x: number, y: number, z: number, out: Float64Array) => boolean;

export class GuideSim {
  /** Nodes now, and a step ago as seen from the head now; head frame cm. */
  readonly x: Float64Array;
  private readonly prev: Float64Array;
  private readonly rest: Float32Array;
  private readonly segment: Float64Array;
  /** Per node: its rest segment from its parent (head frame), and the inverse of its length. */
  private readonly restSegment: Float64Array;
  private readonly inverseSegment: Float64Array;
  /** Per node: the clearance from the skin a push restores (the rest clearance, at most SKIN_MARGIN). */
  private readonly clearance: Float32Array;
  /** Per node: where it was last found clear of the body, and the square of how far it may move from there and be clear still (negative: check). */
  private readonly checked: Float32Array;
  /** Bending stiffness of each segment, root to tip. */
  private readonly bends: Float64Array;
  private readonly grid: HairGrid | null;
  /** The pose of the last step, and the one the next step moves to. */
  private q: [number, number, number, number] = [0, 0, 0, 1];
  private t: [number, number, number] = [0, 0, 0];
  private nextQ: [number, number, number, number] = [0, 0, 0, 1];
  private nextT: [number, number, number] = [0, 0, 0];
  private readonly scratch = new Float64Array(6);
  private readonly change = new Float64Array(12);
  private readonly wind = new Float64Array(3);
  private readonly pushed = new Float32Array(3);
  private motion = 0;
  /** The last collide's node's distance beyond its clearance. */
  private clearBy = 0;
  steps = 0;

  /**
   * `rest`: `count` key hairs of `nodes` nodes each (head frame cm), which are
   * also the start; `active`: per key hair, 1 if it moves (others hold their
   * rest shape on the head); `hair`: per key hair, the strands it stands for.
   */
  constructor(
    private readonly body: SimBody, rest: Float32Array, readonly nodes: number, readonly count: number,
    private readonly active: Uint8Array, private readonly hair: Float32Array, readonly settings: SimSettings,
  ) {
    if (rest.length !== nodes * count * 3) throw new Error(`GuideSim: ${rest.length / 3} rest nodes for ${count} key hairs of ${nodes}`);
    this.rest = rest.slice();
    this.x = Float64Array.from(rest);
    this.prev = Float64Array.from(rest);
    this.segment = new Float64Array(nodes * count);
    this.restSegment = new Float64Array(nodes * count * 3);
    this.inverseSegment = new Float64Array(nodes * count);
    this.clearance = new Float32Array(nodes * count);
    this.checked = new Float32Array(nodes * count * 4);
    for (let i = 3; i < this.checked.length; i += 4) this.checked[i] = -1;
    this.bends = new Float64Array(nodes);
    for (let j = 1; j < nodes; j++) {
      const f = Math.max(0, 1 - (j - 1) / ((nodes - 1) * settings.rootReach));
      this.bends[j] = settings.bend + (settings.rootBend - settings.bend) * f;
    }
    const box = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    for (let i = 0; i < nodes * count; i++) {
      const o = i * 3;
      if (i % nodes > 0) {
        for (let k = 0; k < 3; k++) this.restSegment[o + k] = rest[o + k] - rest[o + k - 3];
        this.segment[i] = hypot3(this.restSegment[o], this.restSegment[o + 1], this.restSegment[o + 2]);
        this.inverseSegment[i] = this.segment[i] > 0 ? 1 / this.segment[i] : 0;
      }
      this.clearance[i] = Math.min(CLEARANCE, sampleSdf(body.sdf, rest[o], rest[o + 1], rest[o + 2], this.scratch));
      for (let k = 0; k < 3; k++) { box[k] = Math.min(box[k], rest[o + k]); box[k + 3] = Math.max(box[k + 3], rest[o + k]); }
    }
    // The grid covers the rest shape and a margin; hair that swings farther out meets no other there.
    const reach = GRID_MARGIN;
    this.grid = settings.volume > 0 || settings.friction > 0 ? new HairGrid(box.map((v, k) => v + (k < 3 ? -reach : reach))) : null;
  }

  /** The head's pose in the world for the next step: world = rotate(q, head frame) + t. */
  setPose(q: Quat, t: Vec3 = [0, 0, 0]): void {
    const n = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    this.nextQ = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
    this.nextT = [t[0], t[1], t[2]];
  }

  /** Puts the head at pose (q, t) at once, without motion: a cut to a new view of the same still hair, not a turn. */
  resetPose(q: Quat, t: Vec3 = [0, 0, 0]): void {
    this.setPose(q, t);
    this.q = [...this.nextQ];
    this.t = [...this.nextT];
  }

  /** One step of SIM_DT. */
  step(wind?: WindField): void {
    const s = this.settings, dt = SIM_DT;
    const keep = Math.exp(-s.drag * dt);
    const [qx, qy, qz, qw] = this.nextQ;
    // Gravity as the head sees it now, less the preload fixed to the head (its weight in the style's pose).
    const g = s.gravity * CM_PER_M * dt * dt;
    const down = rotate(-qx, -qy, -qz, qw, 0, -g, 0);
    const ax = down[0], ay = down[1] + (s.sagFree ? g : 0), az = down[2];
    // The change of frame: the head's last pose as seen from its next, D = T'^-1 T.
    const d = this.frameChange();
    this.q = this.nextQ; this.t = this.nextT;
    // Hair–hair interaction changes slowly: every other step, at twice the strength. It needs every node
    // predicted first; otherwise each key hair is predicted just before its constraints, while it is in cache.
    const grid = this.grid && this.steps % GRID_EVERY === 0 ? this.grid : null;
    if (grid) {
      for (let k = 0; k < this.count; k++) if (this.active[k]) this.predict(k, keep, ax, ay, az, d, wind);
      this.interact(grid);
    }
    this.motion = 0;
    for (let k = 0; k < this.count; k++) {
      if (!this.active[k]) continue;
      if (!grid) this.predict(k, keep, ax, ay, az, d, wind);
      this.constrain(k);
    }
    this.steps++;
  }

  /** Verlet prediction of key hair k's nodes under gravity (a), wind and the change of frame d. */
  private predict(k: number, keep: number, ax: number, ay: number, az: number, d: Float64Array | null, wind: WindField | undefined): void {
    const n = this.nodes, x = this.x, prev = this.prev, wa = this.wind, dt = SIM_DT;
    for (let j = 1; j < n; j++) {
      const o = (k * n + j) * 3;
      let px = x[o], py = x[o + 1], pz = x[o + 2];
      let vx = (px - prev[o]) * keep, vy = (py - prev[o + 1]) * keep, vz = (pz - prev[o + 2]) * keep;
      if (d) {
        // What the world keeps still moves in the head's frame: carry the node and its motion over.
        const qx = d[0] * px + d[1] * py + d[2] * pz + d[9], qy = d[3] * px + d[4] * py + d[5] * pz + d[10], qz = d[6] * px + d[7] * py + d[8] * pz + d[11];
        const ux = d[0] * vx + d[1] * vy + d[2] * vz, uy = d[3] * vx + d[4] * vy + d[5] * vz, uz = d[6] * vx + d[7] * vy + d[8] * vz;
        px = qx; py = qy; pz = qz; vx = ux; vy = uy; vz = uz;
      }
      let fx = ax, fy = ay, fz = az;
      if (wind && wind(px, py, pz, wa)) { fx += wa[0] * dt * dt; fy += wa[1] * dt * dt; fz += wa[2] * dt * dt; }
      x[o] = px + vx + fx; x[o + 1] = py + vy + fy; x[o + 2] = pz + vz + fz;
      prev[o] = px; prev[o + 1] = py; prev[o + 2] = pz;
    }
  }

  /**
   * Kinetic energy of the last step per unit mass of a node, (cm/s)² summed
   * over the moving nodes, from how far they moved in the head frame (the
   * follow-the-leader correction in the velocities is damping, not motion).
   */
  kineticEnergy(): number {
    return 0.5 * this.motion / (SIM_DT * SIM_DT);
  }

  /** The nodes in the head frame, as Float32 (what key hairs hold). */
  headFrame(out = new Float32Array(this.x.length)): Float32Array {
    out.set(this.x);
    return out;
  }

  /** D = T'^-1 T as a rotation matrix (row-major) and a translation, or null when the pose did not change. */
  private frameChange(): Float64Array | null {
    const [ax, ay, az, aw] = this.q, [bx, by, bz, bw] = this.nextQ;
    if (ax === bx && ay === by && az === bz && aw === bw && this.t[0] === this.nextT[0] && this.t[1] === this.nextT[1] && this.t[2] === this.nextT[2]) return null;
    // conj(b) * a
    const rx = bw * ax - bx * aw - by * az + bz * ay;
    const ry = bw * ay + bx * az - by * aw - bz * ax;
    const rz = bw * az - bx * ay + by * ax - bz * aw;
    const rw = bw * aw + bx * ax + by * ay + bz * az;
    // A matrix turns a node in 9 products where the quaternion takes 18.
    const d = this.change;
    for (let c = 0; c < 3; c++) {
      const col = rotate(rx, ry, rz, rw, c === 0 ? 1 : 0, c === 1 ? 1 : 0, c === 2 ? 1 : 0);
      d[c] = col[0]; d[3 + c] = col[1]; d[6 + c] = col[2];
    }
    const u = rotate(-bx, -by, -bz, bw, this.t[0] - this.nextT[0], this.t[1] - this.nextT[1], this.t[2] - this.nextT[2]);
    d[9] = u[0]; d[10] = u[1]; d[11] = u[2];
    return d;
  }

  /** Splats the predicted nodes, then moves each out of hair denser than loose hair packs and draws its velocity to its neighbours'. */
  private interact(grid: HairGrid): void {
    const s = this.settings, n = this.nodes, x = this.x, prev = this.prev, out = this.scratch;
    grid.clear();
    for (let k = 0; k < this.count; k++) {
      for (let j = 1; j < n; j++) {
        const i = k * n + j, o = i * 3;
        grid.splat(x[o], x[o + 1], x[o + 2], this.hair[k] * this.segment[i], x[o] - prev[o], x[o + 1] - prev[o + 1], x[o + 2] - prev[o + 2]);
      }
    }
    const packed = s.packing / FIBRE_AREA;
    const friction = 1 - (1 - s.friction) ** GRID_EVERY, volume = Math.min(1, s.volume * GRID_EVERY);
    for (let k = 0; k < this.count; k++) {
      if (!this.active[k]) continue;
      for (let j = 1; j < n; j++) {
        const i = k * n + j, o = i * 3;
        const rho = grid.sample(x[o], x[o + 1], x[o + 2], out);
        // Friction: velocity toward the local mean.
        let dx = (out[3] - (x[o] - prev[o])) * friction, dy = (out[4] - (x[o + 1] - prev[o + 1])) * friction, dz = (out[5] - (x[o + 2] - prev[o + 2])) * friction;
        if (volume > 0 && rho > packed) {
          // Volume: down the gradient, by the share of the excess, at most a fifth of a segment.
          const gl = hypot3(out[0], out[1], out[2]);
          if (gl > 0) {
            const move = Math.min(0.2 * this.segment[i], volume * (rho - packed) / gl);
            dx -= out[0] / gl * move; dy -= out[1] / gl * move; dz -= out[2] / gl * move;
          }
        }
        x[o] += dx; x[o + 1] += dy; x[o + 2] += dz;
      }
    }
  }

  /**
   * Key hair k's constraints: bending and shape, then length and the body,
   * root first, then the follow-the-leader velocity correction. One pass down
   * the strand with the stages a node apart, nodes in registers: node j bends
   * (which moves its parent too), then j-1, whose bending is done, takes its
   * length from j-2 and leaves the body, then j-2 takes j-1's correction into
   * its velocity.
   */
  private constrain(k: number): void {
    const s = this.settings, n = this.nodes, x = this.x, prev = this.prev, rest = this.rest, first = k * n;
    const bends = this.bends, seg = this.restSegment, inverse = this.inverseSegment, segment = this.segment;
    const shape = s.shape, shapeStep = shape > 0 ? 1 / ((n - 1) * s.shapeReach) : 1;
    const checked = this.checked, slope = this.body.sdf.slope;
    const keep = 1 - s.bodyFriction, feed = s.ftlDamping;
    // The frame carried down the strand: it maps rest segments to the current ones.
    let fx = 0, fy = 0, fz = 0, fw = 1;
    // a: node j-2, done but for its velocity; b: node j-1, bending; c: node j. The root is done from the start.
    const root = first * 3;
    let ax = x[root], ay = x[root + 1], az = x[root + 2], bx = ax, by = ay, bz = az;
    // Node j-1's correction by length and body; whether j-1 and j-2 touch the body.
    let kx = 0, ky = 0, kz = 0, touchB = 0, touchA = 0, motion = 0;
    for (let j = 1; j <= n + 1; j++) {
      let cx = 0, cy = 0, cz = 0;
      if (j < n) {
        // Bending: segment j toward its rest direction in the frame. The correction is shared by the segment's
        // two nodes, as TressFX's local shape constraint does: a one-sided pull on the child would be a
        // follower force, and flutter.
        const i = first + j, o = i * 3;
        cx = x[o]; cy = x[o + 1]; cz = x[o + 2];
        // Rest segment, turned by the frame f, which is not kept of unit length (that would cost a square root
        // and a division a node, in the chain that each node waits on): v + 2/|f|² (w (f × v) + f × (f × v)).
        const ex = seg[o], ey = seg[o + 1], ez = seg[o + 2];
        const tx = fy * ez - fz * ey, ty = fz * ex - fx * ez, tz = fx * ey - fy * ex;
        const h = 2 / (fx * fx + fy * fy + fz * fz + fw * fw);
        const rsx = ex + h * (fw * tx + fy * tz - fz * ty);
        const rsy = ey + h * (fw * ty + fz * tx - fx * tz);
        const rsz = ez + h * (fw * tz + fx * ty - fy * tx);
        const bend = bends[j];
        const dx = (bx + rsx - cx) * bend, dy = (by + rsy - cy) * bend, dz = (bz + rsz - cz) * bend;
        const share = j === 1 ? 1 : 0.5;
        cx += dx * share; cy += dy * share; cz += dz * share;
        if (j > 1) { bx -= dx * 0.5; by -= dy * 0.5; bz -= dz * 0.5; }
        const reach = j * shapeStep;
        if (reach < 1) {
          const pull = shape * (1 - reach);
          cx += (rest[o] - cx) * pull; cy += (rest[o + 1] - cy) * pull; cz += (rest[o + 2] - cz) * pull;
        }
        // Carry the frame on: the least rotation from the turned rest segment to the segment now.
        const sx = cx - bx, sy = cy - by, sz = cz - bz, il = inverse[i];
        if (il !== 0) {
          // The frame keeps lengths, so the turned rest segment is a unit vector times its rest length.
          const ux = rsx * il, uy = rsy * il, uz = rsz * il;
          // From the unit u to s: (|s| + u·s, u × s), halved by the rest length to stay near unit length. |s| by one
          // Newton step from the rest length: exact at rest, and a stretch ε turns the frame short by ε²/4 of its turn.
          const sl = 0.5 * ((sx * sx + sy * sy + sz * sz) * il + segment[i]), w = sl + ux * sx + uy * sy + uz * sz;
          if (w > 1e-9 * sl) {
            const half = 0.5 * il;
            const rx = (uy * sz - uz * sy) * half, ry = (uz * sx - ux * sz) * half, rz = (ux * sy - uy * sx) * half, rw = w * half;
            const qx = rw * fx + rx * fw + ry * fz - rz * fy;
            const qy = rw * fy - rx * fz + ry * fw + rz * fx;
            const qz = rw * fz + rx * fy - ry * fx + rz * fw;
            fw = rw * fw - rx * fx - ry * fy - rz * fz;
            fx = qx; fy = qy; fz = qz;
          }
        }
      }
      if (j >= 2 && j <= n) {
        // Node j-1: length, then the body; a push is followed by the length again, as in followTheLeader.
        const i = first + j - 1, o = i * 3, len = segment[i];
        const yx = bx, yy = by, yz = bz;
        const ex = bx - ax, ey = by - ay, ez = bz - az;
        const l = Math.sqrt(ex * ex + ey * ey + ez * ez);
        if (l > 1e-12) { const f = len / l; bx = ax + ex * f; by = ay + ey * f; bz = az + ez * f; }
        x[o] = bx; x[o + 1] = by; x[o + 2] = bz;
        touchB = 0;
        // A node that has not gone farther from where it was last clear than the field's slope allows is clear still.
        const ci = i * 4, qx = bx - checked[ci], qy = by - checked[ci + 1], qz = bz - checked[ci + 2];
        if (qx * qx + qy * qy + qz * qz >= checked[ci + 3]) {
          for (let round = 0; round < 2 && this.collide(i); round++) { touchB = 1; this.toLength(o, o - 3, len); }
          // The store rounds to floats: a micrometre less.
          const slack = touchB ? 0 : this.clearBy / slope - 1e-4;
          checked[ci] = bx; checked[ci + 1] = by; checked[ci + 2] = bz; checked[ci + 3] = slack > 0 ? slack * slack : -1;
          bx = x[o]; by = x[o + 1]; bz = x[o + 2];
        }
        kx = bx - yx; ky = by - yy; kz = bz - yz;
      }
      if (j >= 3) {
        // Node j-2's velocity: its child's correction, partly, as its own (Müller 2012, Eq. 9).
        const o = (first + j - 2) * 3;
        let px = prev[o], py = prev[o + 1], pz = prev[o + 2];
        const mx = ax - px, my = ay - py, mz = az - pz;
        motion += mx * mx + my * my + mz * mz;
        if (j <= n) { px += feed * kx; py += feed * ky; pz += feed * kz; }
        if (touchA) { px = ax + (px - ax) * keep; py = ay + (py - ay) * keep; pz = az + (pz - az) * keep; }
        prev[o] = px; prev[o + 1] = py; prev[o + 2] = pz;
      }
      touchA = touchB;
      ax = bx; ay = by; az = bz;
      bx = cx; by = cy; bz = cz;
    }
    this.motion += motion;
  }

  /** Puts node o at distance len from node p, toward where it is. */
  private toLength(o: number, p: number, len: number): void {
    const x = this.x;
    const ex = x[o] - x[p], ey = x[o + 1] - x[p + 1], ez = x[o + 2] - x[p + 2];
    const l = hypot3(ex, ey, ez);
    if (l < 1e-12) return;
    const f = len / l;
    x[o] = x[p] + ex * f; x[o + 1] = x[p + 1] + ey * f; x[o + 2] = x[p + 2] + ez * f;
  }

  /** Pushes node i out of the body to its clearance; true if it was in. Leaves in clearBy how far it was clear of it (if at all). */
  private collide(i: number): boolean {
    const o = i * 3, x = this.x, g = this.scratch, sdf = this.body.sdf;
    const want = this.clearance[i];
    const d = sampleSdf(sdf, x[o], x[o + 1], x[o + 2], g);
    this.clearBy = d - want;
    if (d >= want) return false;
    const gl = hypot3(g[0], g[1], g[2]);
    if (gl > 1e-9) {
      const m = (want - d) / gl;
      x[o] += g[0] * m; x[o + 1] += g[1] * m; x[o + 2] += g[2] * m;
      return true;
    }
    const p = this.pushed;
    p[0] = x[o]; p[1] = x[o + 1]; p[2] = x[o + 2];
    if (!pushOut(this.body.buffers, p, 0, want)) return false;
    x[o] = p[0]; x[o + 1] = p[1]; x[o + 2] = p[2];
    return true;
  }
}

const turned = new Float64Array(3);
/** (x, y, z) turned by the unit quaternion (qx, qy, qz, qw), in a shared scratch: copy it before the next call. */
function rotate(qx: number, qy: number, qz: number, qw: number, x: number, y: number, z: number): Float64Array {
  // v + 2w (q × v) + 2 q × (q × v)
  const cx = qy * z - qz * y, cy = qz * x - qx * z, cz = qx * y - qy * x;
  turned[0] = x + 2 * (qw * cx + qy * cz - qz * cy);
  turned[1] = y + 2 * (qw * cy + qz * cx - qx * cz);
  turned[2] = z + 2 * (qw * cz + qx * cy - qy * cx);
  return turned;
}

/** Math.hypot is slow on this hot path. */
function hypot3(x: number, y: number, z: number): number {
  return Math.sqrt(x * x + y * y + z * z);
}
