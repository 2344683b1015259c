/**
 * Curlers (the paper §4.1.3): the perm pseudo-code, position += cos(angle) *
 * radius * dir1 + sin(angle) * radius * dir2 with the angle growing by the
 * progressive angle at each node, made length-true. The hair is wound, from the
 * node nearest the curler to the tip, around a roller of the given radius that
 * lies beside it (toward the sample's direction) and runs along the hair's
 * former path: nodes lie on circles of that radius about the roller's axis, each
 * segment keeps its length, and the curl springs up as a real one does. 'wave'
 * swings the hair from side to side in one plane instead; 'ringlet' is a
 * corkscrew that narrows to half its radius toward the tip.
 * Each wisp is curled once per stroke.
 */
import { walkCurve } from '../core/walk-curve.ts';
import { FramedPolyline } from '../core/framed-polyline.ts';
import { followTheLeader } from '../core/follow-the-leader.ts';
import { keySegment } from '../core/hair-model.ts';
import { falloffWeight } from './falloff.ts';
import { touchWisp } from './groom.ts';
import type { StrokeStep } from './stroke-context.ts';
import type { ToolParams } from './tool-params.ts';

export function curlerStep(s: StrokeStep, params: ToolParams<'curler'>): number {
  const { groom } = s;
  const keys = groom.model.keys, ko = keys.offsets(), kp = keys.positions();
  const [px, py, pz] = s.sample.position;
  const reach2 = params.radius * params.radius;
  const buffers = groom.prepared.buffers;
  let curled = 0;
  for (const w of s.wisps) {
    if (s.once[w]) continue;
    const segment = keySegment(groom.model, w, groom.params.length, groom.params.segments);
    const first = ko[w], count = ko[w + 1] - first;
    // The node nearest the curler, within its reach.
    let j0 = -1, best = reach2;
    for (let j = 1; j < count - 1; j++) {
      const o = (first + j) * 3;
      const d2 = (kp[o] - px) ** 2 + (kp[o + 1] - py) ** 2 + (kp[o + 2] - pz) ** 2;
      if (d2 < best) { best = d2; j0 = j; }
    }
    if (j0 < 0) continue;
    const radius = params.curlRadius * params.strength * falloffWeight(params.falloff, Math.sqrt(best) / params.radius);
    if (radius <= 0) continue;
    s.once[w] = 1;
    touchWisp(groom, w);
    const axis = new FramedPolyline(kp, first + j0, count - j0, s.sample.direction);
    const out = keys.positionsForWrite();
    walkCurve(out, first + j0, count - j0, segment, curlCurve(axis, count - j0, radius, params.angle * Math.PI / 180, segment, params.shape, s.handedness), segment / 16);
    followTheLeader(out, first, count, segment, buffers, j0 + 1);
    curled++;
  }
  return curled;
}

/** The angle per node, limited so that a step around the circle fits in one segment. */
export function curlStep(radius: number, angle: number, segment: number): { angle: number; advance: number } {
  const maxChord = 0.95 * segment;
  const a = 2 * radius * Math.sin(angle / 2) > maxChord ? 2 * Math.asin(maxChord / (2 * radius)) : angle;
  const chord = 2 * radius * Math.sin(a / 2);
  return { angle: a, advance: Math.sqrt(segment * segment - chord * chord) };
}

/** The curl's path; handedness -1 winds the mirror image (a left-handed helix). */
function curlCurve(axis: FramedPolyline, nodes: number, radius: number, angle: number, segment: number, shape: 'helix' | 'wave' | 'ringlet', handedness: number) {
  const p = new Float64Array(3), e1 = new Float64Array(3), e2 = new Float64Array(3);
  if (shape === 'wave') {
    const rate = angle / segment;
    return (u: number, out: Float64Array) => {
      axis.at(u, p, e1, e2);
      const s = radius * Math.sin(rate * u);
      for (let k = 0; k < 3; k++) out[k] = p[k] + s * e1[k];
    };
  }
  const step = curlStep(radius, angle, segment);
  const rate = step.angle / step.advance;
  // A ringlet narrows to half its radius over the axis length the curl takes up.
  const taper = shape === 'ringlet' ? 0.5 / Math.max(1e-6, (nodes - 1) * step.advance) : 0;
  return (u: number, out: Float64Array) => {
    axis.at(u, p, e1, e2);
    const a = rate * u, c = Math.cos(a), sn = handedness * Math.sin(a);
    const r = radius * Math.max(0.5, 1 - taper * u);
    // The roller's axis is r * e1 beside the hair; the hair winds about it.
    for (let k = 0; k < 3; k++) out[k] = p[k] + r * (e1[k] - c * e1[k] - sn * e2[k]);
  };
}
