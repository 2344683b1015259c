/**
 * The hair in motion while the app's Physics is on: the key hairs simulated
 * (GuideSim with LIVE_SETTINGS) in the head frame under the head's pose and the
 * dryer's wind, stepped at SIM_DT on the page's clock, and the strands the view
 * draws while moving (every stride-th) following them (followGuides). It is a
 * view: the session is never changed. The styled key hairs are the rest shape,
 * taken again after every change of the hair; what is shown is the style's own
 * strands, with the style's modifiers (frizz, curls…) as the view shows them,
 * moved by the displacement the simulation gives them (so a stroke's changes
 * show in motion too). When the motion dies down the view goes back to the
 * style's own strands.
 *
 * Times are the page's performance.now() milliseconds; positions head frame cm.
 */
import { slerp } from '../physics/head-motion.ts';
import { followGuides } from '../physics/follow-guides.ts';
import { GuideSim, LIVE_SETTINGS, SIM_DT, type Quat, type WindField } from '../physics/guide-sim.ts';
import { bodySdf } from '../physics/body-sdf.ts';
import { dryerField } from '../tools/dryer.ts';
import type { StyleSession } from '../style/style-session.ts';
import type { HairMotionMessage, PoseMessage } from './editor-protocol.ts';

/** Steps one pose may catch up; a longer stall is dropped, not replayed. */
export const MAX_STEPS = 4;
/** Mean node speed, cm/s, below which the hair counts as still… */
const REST_SPEED = 0.3;
/** …for this many steps in a row: then the style's own strands are shown again. */
export const REST_STEPS = 20;
/**
 * The dryer's field is the paper's displacement per sample (cm at 1 cm from the
 * nozzle); as an acceleration it is taken per step, and strengthened so that
 * the default dryer at its stand-off moves the hair about as much as its weight.
 */
const WIND_GAIN = 8 / (SIM_DT * SIM_DT);

type MotionTimes = HairMotionMessage['ms'];

export class LivePhysics {
  private sim: GuideSim | null = null;
  /** The session whose key hairs the simulation rests on, and those key hairs as they were. */
  private session: StyleSession | null = null;
  private rest = new Float32Array(0);
  /** The simulation's clock (page ms), and the pose of its last step. */
  private time = NaN;
  private q: [number, number, number, number] = [0, 0, 0, 1];
  private quietSteps = 0;
  /** The view shows the motion (not the style's strands). */
  private moving = false;
  /** The whole strand layout, of which the followed strands are written; the simulated key hairs. */
  private out = new Float32Array(0);
  private keys = new Float32Array(0);
  /** The followed strands of the rest shape, packed, for the stride they were followed at. */
  private restFollow: { stride: number; points: Float32Array } | null = null;
  private which: { stride: number; strands: number; list: Uint32Array } | null = null;
  private readonly windOut = new Float64Array(3);

  /** The hair changed: the rest shape is taken again at the next pose, and the view shows the new style. */
  restyle(): void {
    this.sim = null;
    this.moving = false;
  }

  /** Physics turned on or off: the next pose starts from rest. */
  reset(): void {
    this.restyle();
    this.session = null;
    this.out = new Float32Array(0);
    this.time = NaN;
  }

  /**
   * Steps the simulation up to `msg.time` (whole steps, at most MAX_STEPS) and
   * answers with the strands to show: new ones, none new (the view keeps the
   * last), or none at all once the hair is still (the view shows the style).
   */
  frame(session: StyleSession, msg: PoseMessage): { message: HairMotionMessage; transfer: ArrayBuffer[] } {
    const times: MotionTimes = { steps: 0, stepMs: 0, followMs: 0 };
    const sim = this.simFor(session, msg.q);
    const turned = msg.q.some((v, k) => v !== this.q[k]);
    if (Number.isNaN(this.time)) this.time = msg.time;
    // A frame of the page's clock is a step, however its time rounds.
    let steps = Math.floor((msg.time - this.time) / (SIM_DT * 1000) + 1e-6);
    if (steps > MAX_STEPS) { this.time = msg.time - MAX_STEPS * SIM_DT * 1000; steps = MAX_STEPS; }
    // At rest, with the head still and no wind, a step changes nothing: the clock just moves on.
    if (!this.moving && !turned && !msg.wind) {
      this.time += Math.max(0, steps) * SIM_DT * 1000;
      return this.answer(msg.stride, null, times);
    }
    const wind = msg.wind ? this.windField(msg.wind) : undefined;
    const t0 = performance.now();
    const from = this.q;
    for (let s = 1; s <= steps; s++) {
      sim.setPose(slerp(from, msg.q, s / steps));
      sim.step(wind);
      this.time += SIM_DT * 1000;
      // A steady turn may hold the hair still in the head frame, off the style: only a still head lets it rest.
      const still = !turned && !msg.wind && sim.kineticEnergy() < 0.5 * REST_SPEED * REST_SPEED * sim.count * (sim.nodes - 1);
      this.quietSteps = still ? this.quietSteps + 1 : 0;
    }
    if (steps > 0) this.q = [msg.q[0], msg.q[1], msg.q[2], msg.q[3]];
    times.steps = Math.max(0, steps);
    times.stepMs = performance.now() - t0;
    this.moving = this.quietSteps < REST_STEPS;
    // No step since the last answer: the view keeps what it shows.
    if (!this.moving || steps <= 0) return this.answer(msg.stride, null, times);
    const t1 = performance.now();
    const points = this.follow(session, sim, msg.stride);
    times.followMs = performance.now() - t1;
    return this.answer(msg.stride, points, times);
  }

  private answer(stride: number, points: Float32Array<ArrayBuffer> | null, ms: MotionTimes): { message: HairMotionMessage; transfer: ArrayBuffer[] } {
    return { message: { type: 'hairMotion', moving: this.moving, stride, points, ms }, transfer: points ? [points.buffer] : [] };
  }

  /** The simulation resting on the session's key hairs, made at pose `q` where there is none. */
  private simFor(session: StyleSession, q: Quat): GuideSim {
    if (this.sim && this.session === session && this.rest.length === session.model.keys.positions().length) return this.sim;
    const model = session.model, ko = model.keys.offsets(), count = model.keys.strandCount;
    const nodes = count > 0 ? ko[1] - ko[0] : 0;
    const hair = new Float32Array(count);
    for (let w = 0; w < count; w++) hair[w] = model.wispOffsets[w + 1] - model.wispOffsets[w];
    this.rest = model.keys.positions().slice();
    const body = { sdf: bodySdf(session.prepared.head), buffers: session.prepared.buffers };
    const sim = new GuideSim(body, this.rest, nodes, count, new Uint8Array(count).fill(1), hair, { ...LIVE_SETTINGS, gravity: session.params.gravity });
    sim.resetPose(q);
    this.sim = sim;
    this.session = session;
    this.q = [q[0], q[1], q[2], q[3]];
    this.quietSteps = REST_STEPS;
    if (this.out.length !== model.strands.positions().length) this.out = new Float32Array(model.strands.positions().length);
    this.keys = new Float32Array(this.rest.length);
    this.restFollow = null;
    return sim;
  }

  /**
   * Strands 0, stride, 2 stride…, packed one after another: the style's own,
   * moved by how far the fast follow of the simulated key hairs lies from the
   * fast follow of their rest. Still hair is the style's (exactly, without
   * modifiers), and the follow's own error (no collision, no
   * follow-the-leader) never shows. The modifiers' displacement of each node
   * at rest moves with it, as the strands' own shape does: evaluating them
   * again on the moved strands each frame, as the bake does on its regrown
   * ones, costs several times the frame (bench:physics, live physics frame).
   */
  private follow(session: StyleSession, sim: GuideSim, stride: number): Float32Array<ArrayBuffer> {
    const model = session.model, which = this.strandsOf(model.strands.strandCount, stride), so = model.strands.offsets();
    if (this.restFollow?.stride !== stride) {
      followGuides(model, this.rest, session.params, which, this.out);
      const rest = this.shifted(so, which, this.out, null, null), all = model.strands.positions(), shown = session.shownPoints();
      // Less what the modifiers move each node by at rest, so that the strands moved are the ones the style shows.
      let at = 0;
      if (shown !== all) for (const i of which) for (let k = so[i] * 3; k < so[i + 1] * 3; k++, at++) rest[at] -= shown[k] - all[k];
      this.restFollow = { stride, points: rest };
    }
    followGuides(model, sim.headFrame(this.keys), session.params, which, this.out);
    return this.shifted(so, which, model.strands.positions(), this.out, this.restFollow.points);
  }

  /** Strands `which` of `all`, one after another, plus (where given) `moved` less `rest` (packed) at each point. */
  private shifted(so: Uint32Array, which: Uint32Array, all: Float32Array, moved: Float32Array | null, rest: Float32Array | null): Float32Array<ArrayBuffer> {
    let total = 0;
    for (const i of which) total += so[i + 1] - so[i];
    const points = new Float32Array(total * 3);
    let at = 0;
    for (const i of which) {
      const a = so[i] * 3, b = so[i + 1] * 3;
      if (moved && rest) for (let k = a; k < b; k++, at++) points[at] = all[k] + moved[k] - rest[at];
      else { points.set(all.subarray(a, b), at); at += b - a; }
    }
    return points;
  }

  private strandsOf(strands: number, stride: number): Uint32Array {
    const w = this.which;
    if (w && w.stride === stride && w.strands === strands) return w.list;
    const list = new Uint32Array(Math.ceil(strands / stride));
    for (let k = 0; k < list.length; k++) list[k] = k * stride;
    this.which = { stride, strands, list };
    return list;
  }

  private windField({ sample, params }: NonNullable<PoseMessage['wind']>): WindField {
    const out = this.windOut;
    return (x, y, z, acc) => {
      if (!dryerField(sample, params.strength, params.radius, params.cone, params.falloff, x, y, z, out)) return false;
      acc[0] = out[0] * WIND_GAIN; acc[1] = out[1] * WIND_GAIN; acc[2] = out[2] * WIND_GAIN;
      return true;
    };
  }
}
