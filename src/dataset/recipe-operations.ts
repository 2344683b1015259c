/**
 * A recipe's operation turned into the style operations of one sample: its
 * values drawn, and its tool paths laid where the sample's hair is (on its key
 * hairs, or over its scalp at the scalp's own radius), so one recipe works on
 * every head the scalp detection accepts.
 */
import type { HairModel } from '../core/hair-model.ts';
import { CRANIUM_CENTRE, REGION_NAMES } from '../core/hair-area.ts';
import type { Random } from '../core/random.ts';
import type { Vec3 } from '../core/vec3.ts';
import type { Operation, StrokeOperation } from '../style/operation.ts';
import { defaultToolParams, type ToolName } from '../tools/tool-params.ts';
import type { SelectionSpec } from '../tools/selection.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import { drawAll, drawValue } from './draw.ts';
import type { BrushOp, RecipeOperation } from './recipe.ts';
import { SampleError } from './sample-error.ts';

const DEG = Math.PI / 180;
const UP: Vec3 = [0, 1, 0];
const round3 = (v: readonly number[]): Vec3 => [Math.round(v[0] * 1e3) / 1e3, Math.round(v[1] * 1e3) / 1e3, Math.round(v[2] * 1e3) / 1e3];
const sample = (position: readonly number[], direction: readonly number[] = UP): ToolSample => {
  const d = Math.hypot(direction[0], direction[1], direction[2]);
  return { position: round3(position), direction: [direction[0] / d, direction[1] / d, direction[2] / d] };
};

/** The scalp's radius about the cranium centre, cm: the median over the key hairs' roots. */
export function scalpRadius(model: HairModel): number {
  const p = model.keys.positions(), off = model.keys.offsets(), n = model.keys.strandCount;
  const d = new Float64Array(n);
  for (let w = 0; w < n; w++) {
    const i = off[w] * 3;
    d[w] = Math.hypot(p[i] - CRANIUM_CENTRE[0], p[i + 1] - CRANIUM_CENTRE[1], p[i + 2] - CRANIUM_CENTRE[2]);
  }
  d.sort();
  return n ? d[n >> 1] : 10;
}

/** A point at `r` cm from the cranium centre, at an azimuth from the front (+z) toward +x and an elevation, degrees. */
function onSphere(azimuth: number, elevation: number, r: number): Vec3 {
  const a = azimuth * DEG, e = elevation * DEG;
  return [CRANIUM_CENTRE[0] + r * Math.sin(a) * Math.cos(e), CRANIUM_CENTRE[1] + r * Math.sin(e), CRANIUM_CENTRE[2] + r * Math.cos(a) * Math.cos(e)];
}

/** Samples about 1 cm apart from `from` to `to` (each [azimuth, elevation]) at radius r. */
function arc(from: [number, number], to: [number, number], r: number): ToolSample[] {
  const span = Math.hypot(to[0] - from[0], to[1] - from[1]) * DEG * r;
  const n = Math.max(2, Math.ceil(span));
  return Array.from({ length: n + 1 }, (_, i) => sample(onSphere(from[0] + (to[0] - from[0]) * i / n, from[1] + (to[1] - from[1]) * i / n, r)));
}

/**
 * Samples about 1 cm apart on the vertical circle of radius rho about the cranium
 * centre moved by `shift`, from angle `from` to `to` (degrees from `axis`, a
 * horizontal unit vector, toward up).
 */
function circleArc(shift: Vec3, axis: Vec3, from: number, to: number, rho: number): ToolSample[] {
  const n = Math.max(2, Math.ceil(Math.abs(to - from) * DEG * rho));
  return Array.from({ length: n + 1 }, (_, i) => {
    const a = (from + (to - from) * i / n) * DEG, c = Math.cos(a) * rho, s = Math.sin(a) * rho;
    return sample([CRANIUM_CENTRE[0] + shift[0] + c * axis[0], CRANIUM_CENTRE[1] + shift[1] + s, CRANIUM_CENTRE[2] + shift[2] + c * axis[2]]);
  });
}

/** A key hair drawn at random among those rooted in `regions` (any, when none), or -1 if none is. */
function drawKeyHair(model: HairModel, regions: readonly string[], random: Random): number {
  const wanted = regions.map((r) => REGION_NAMES.indexOf(r as typeof REGION_NAMES[number]));
  const wisps = model.wispOffsets.length - 1, u = random();
  const pool: number[] = [];
  for (let w = 0; w < wisps; w++) if (!wanted.length || wanted.includes(model.region[model.wispOffsets[w]])) pool.push(w);
  return pool.length ? pool[Math.min(pool.length - 1, Math.floor(u * pool.length))] : -1;
}

/** Node positions of key hair w from `t0` to `t1` of its nodes (shares of the way along). */
function alongKey(model: HairModel, w: number, t0: number, t1: number): Vec3[] {
  const p = model.keys.positions(), off = model.keys.offsets(), a = off[w], n = off[w + 1] - a;
  const i0 = Math.round(t0 * (n - 1)), i1 = Math.max(i0 + 1, Math.round(t1 * (n - 1)));
  const out: Vec3[] = [];
  for (let i = i0; i <= Math.min(i1, n - 1); i++) out.push([p[(a + i) * 3], p[(a + i) * 3 + 1], p[(a + i) * 3 + 2]]);
  return out;
}

/** The horizontal direction from the head's vertical axis out through `p`. */
function outward(p: Vec3): Vec3 {
  const x = p[0] - CRANIUM_CENTRE[0], z = p[2] - CRANIUM_CENTRE[2];
  return Math.hypot(x, z) > 1e-6 ? [x, 0, z] : [1, 0, 0];
}

function stroke(tool: ToolName, params: Record<string, number | string>, path: ToolSample[], symmetry = false, selection?: SelectionSpec): StrokeOperation {
  return { tool, params: { ...defaultToolParams(tool), ...params }, path, symmetry, ...(selection ? { selection } : {}) } as StrokeOperation;
}

const BACK_BRAID: SelectionSpec[] = [{ regions: ['back left', 'top left'] }, { regions: ['nape', 'crown'] }, { regions: ['back right', 'top right'] }];
const SIDE_BRAID: SelectionSpec[] = [{ regions: ['top left'] }, { regions: ['side left'] }, { regions: ['back left'] }];

/** Where a brush stroke runs along its key hair (shares of the way), by brush. */
const BRUSH_SPAN: Record<BrushOp, [number, number]> = { puff: [0.05, 0.3], smooth: [0.2, 0.95], clump: [0.3, 0.95], grab: [0.7, 0.7], length: [0.6, 1], fluff: [0.3, 0.8] };

/**
 * The operations `op` draws for this sample, from `random`, on the hair as it
 * is now (`model`, the result of the operations before it), with what was drawn.
 * Returns none when its odds say no.
 */
export function drawOperation(op: RecipeOperation, model: HairModel, random: Random): { ops: Operation[]; drawn: Record<string, unknown> | null } {
  if (!(random() < op.odds)) return { ops: [], drawn: null };
  const r = scalpRadius(model);
  switch (op.op) {
    case 'cut': {
      const height = drawValue(op.height, random), slope = drawValue(op.slope, random);
      // A sweep from the front to the back, its blade across the head: higher at the back by the slope.
      const bladeAt = (z: number) => height + slope * (25 - z) / 50;
      // Hair hangs from its roots: a blade above every one of them cuts nothing, and the sample is not what was drawn.
      const g = model.growth.positions;
      let above = true;
      for (let i = 0; i < g.length && above; i += 3) above = g[i + 1] < bladeAt(g[i + 2]);
      if (above) throw new SampleError(`the cut at ${height} cm${slope ? ` (sloping ${slope} cm)` : ''} is above every root: it would cut no hair`);
      const path = [25, 15, 5, -5, -15, -25].map((z) => sample([0, bladeAt(z), z], [1, 0, 0]));
      return { ops: [stroke('scissors', { radius: 30, blade: 'sweep' }, path)], drawn: { op: 'cut', height, slope } };
    }
    case 'fringe': {
      const height = drawValue(op.height, random);
      const fringe: SelectionSpec = { set: 'fringe' };
      const combs = [-15, 15].map((az) => stroke('comb', { radius: 4, strength: 0.8 }, arc([az, 75], [az, 5], r + 1.5), false, fringe));
      const cut = stroke('scissors', { radius: 12, blade: 'sweep' }, [sample([0, height, CRANIUM_CENTRE[2] + r + 10], [1, 0, 0]), sample([0, height, CRANIUM_CENTRE[2] + 2], [1, 0, 0])], false, fringe);
      return { ops: [{ tool: 'set', name: 'fringe', selection: { regions: ['fringe left', 'fringe right'] } }, ...combs, cut], drawn: { op: 'fringe', height } };
    }
    case 'curls': {
      const n = drawValue(op.count, random), along = drawValue(op.along, random), params = drawAll(op.params, random);
      const ops: Operation[] = [];
      for (let i = 0; i < n; i++) {
        const w = drawKeyHair(model, [], random), symmetry = random() < op.symmetry;
        if (w < 0) continue;
        const [p] = alongKey(model, w, along, along);
        ops.push(stroke('curler', params, [sample(p, outward(p))], symmetry));
      }
      return { ops, drawn: { op: 'curls', count: n, along, params } };
    }
    case 'braid': {
      const params = drawAll(op.params, random), pigtails = random() < op.pigtails;
      const clusters = (pigtails ? SIDE_BRAID : BACK_BRAID) as [SelectionSpec, SelectionSpec, SelectionSpec];
      return { ops: [{ tool: 'braid', params: { ...defaultToolParams('braid'), ...params }, clusters, symmetry: pigtails }], drawn: { op: 'braid', pigtails, params } };
    }
    case 'comb': {
      const n = drawValue(op.count, random), params = drawAll(op.params, random);
      const ops: Operation[] = [], directions: string[] = [];
      for (let i = 0; i < n; i++) {
        const direction = drawValue(op.direction, random), offset = random() * 2 - 1;
        directions.push(direction);
        // Over the top toward the nape; from the crown down a side; across the top, toward +x (the head's left) or -x.
        const R = r + 1.5, shift = offset * 5, rho = Math.sqrt(R * R - shift * shift);
        const path = direction === 'back' ? circleArc([shift, 0, 0], [0, 0, 1], 30, 200, rho)
          : direction === 'down' ? arc([offset * 180, 80], [offset * 180, -45], R)
            : circleArc([0, 0, shift], [1, 0, 0], direction === 'left' ? 170 : 10, direction === 'left' ? 10 : 170, rho);
        ops.push(stroke('comb', params, path));
      }
      return { ops, drawn: { op: 'comb', count: n, directions, params } };
    }
    case 'settle': {
      const params = drawAll(op.params, random);
      return { ops: [{ tool: 'settle', params: { ...defaultToolParams('settle'), ...params }, symmetry: false }], drawn: { op: 'settle', params } };
    }
    default: {
      const n = drawValue(op.count, random), params = drawAll(op.params, random), [t0, t1] = BRUSH_SPAN[op.op];
      const ops: Operation[] = [];
      for (let i = 0; i < n; i++) {
        const w = drawKeyHair(model, op.regions, random), symmetry = random() < op.symmetry;
        if (w < 0) continue;
        const nodes = alongKey(model, w, t0, t1);
        // The snake hook pulls the lock out and down from where it takes it; the others run along the hair.
        const path = op.op === 'grab'
          ? Array.from({ length: 6 }, (_, j) => { const o = outward(nodes[0]), l = Math.hypot(o[0], o[2]); return sample([nodes[0][0] + o[0] / l * j * 0.8, nodes[0][1] - j * 0.4, nodes[0][2] + o[2] / l * j * 0.8]); })
          : nodes.map((p, j) => sample(p, j + 1 < nodes.length ? [nodes[j + 1][0] - p[0], nodes[j + 1][1] - p[1], nodes[j + 1][2] - p[2]] : UP));
        ops.push(stroke(op.op, params, path, symmetry));
      }
      return { ops, drawn: { op: op.op, count: n, params } };
    }
  }
}
