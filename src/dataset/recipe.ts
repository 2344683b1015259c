/**
 * A dataset recipe (`*.coif-recipe.json`): the distributions each sample of a
 * hairstyle dataset is drawn from (heads, modeling parameters, operations with
 * their odds, modifiers, colour, views) and the outputs to write. Read from
 * outside, so every field is checked and the first bad one is reported by its
 * JSON path, as style documents are.
 */
import { PARAM_RANGES, type ModelParams } from '../core/params.ts';
import { REGION_NAMES } from '../core/hair-area.ts';
import { TOOL_PARAMS, type ParamSpec } from '../tools/tool-params.ts';
import { MODIFIER_KINDS, MODIFIER_PARAMS, type ModifierKind } from '../tools/modifiers/modifier-params.ts';
import { LIGHT_PRESETS } from '../render/render-settings.ts';
import type { RenderEngine } from '../render/render-request.ts';
import type { RegionName } from '../tools/selection.ts';
import { describe, fieldChecks, isObject, join, type Json } from '../style/json-fields.ts';

export const RECIPE_FORMAT = 'coif-recipe';
export const RECIPE_VERSION = 1;

export class RecipeError extends Error {
  constructor(readonly path: string, readonly reason: string) {
    super(path ? `${path}: ${reason}` : reason);
    this.name = 'RecipeError';
  }
}

const { object, onlyKeys, finite, integer, string, array, parseJson } = fieldChecks(RecipeError);

/** A value drawn per sample: fixed, uniform between two numbers (whole numbers for a whole-number field), or one of a list by weight. */
export type Draw<T extends number | string> =
  | { fixed: T }
  | { uniform: [number, number]; integer: boolean }
  | { choice: T[]; weights: number[] };

/** What a sample can write: its style document, strands (USC-HairSalon .data, PLY, Alembic), renders and per-view maps. */
export const OUTPUT_KINDS = ['style', 'data', 'ply', 'abc', 'render', 'orientation', 'depth', 'mask'] as const;
export type OutputKind = typeof OUTPUT_KINDS[number];
/** Outputs drawn per view (the others are one per sample). */
export const VIEW_OUTPUTS: readonly OutputKind[] = ['render', 'orientation', 'depth', 'mask'];

/** Comb strokes: over the top toward the back, from the crown down the side at a drawn azimuth, across the top to one side. */
export const COMB_DIRECTIONS = ['back', 'down', 'left', 'right'] as const;
/** Brushes dragged along a key hair drawn at random (from the regions given). */
export const BRUSH_OPS = ['puff', 'smooth', 'clump', 'grab', 'length', 'fluff'] as const;
export type BrushOp = typeof BRUSH_OPS[number];
export const RECIPE_OPS = ['cut', 'fringe', 'curls', 'braid', 'comb', 'settle', ...BRUSH_OPS] as const;
export type RecipeOpKind = typeof RECIPE_OPS[number];

type Draws = Record<string, Draw<number | string>>;

interface OpBase { odds: number }
export type RecipeOperation = OpBase & (
  /** A straight sweep of the scissors across the whole head at `height` (cm, head frame), `slope` cm higher at the back than the front. */
  | { op: 'cut'; height: Draw<number>; slope: Draw<number> }
  /** The fringe combed down over the forehead and cut at `height`. */
  | { op: 'fringe'; height: Draw<number> }
  /** `count` curler clicks on key hairs drawn at random, `along` their length (0..1), mirrored with the odds `symmetry`. */
  | { op: 'curls'; count: Draw<number>; along: Draw<number>; symmetry: number; params: Draws }
  /** One braid down the back, or (with the odds `pigtails`) one on each side. */
  | { op: 'braid'; pigtails: number; params: Draws }
  | { op: 'comb'; direction: Draw<string>; count: Draw<number>; params: Draws }
  | { op: 'settle'; params: Draws }
  | { op: BrushOp; count: Draw<number>; regions: RegionName[]; symmetry: number; params: Draws }
);

export interface RecipeModifier { kind: ModifierKind; odds: number; params: Draws }

export interface RecipeColour { melanin: Draw<number>; redness: Draw<number>; tipMelanin?: Draw<number>; tipRedness?: Draw<number>; variation: Draw<number> }

/** A camera about the cranium: azimuth 0 looks from the front (+z), 90 from +x; elevation up from the horizontal; distance and fov as the renderer's camera. */
export interface RecipeView { name: string; azimuth: Draw<number>; elevation: Draw<number>; distance: Draw<number>; fov: number }

/** preset: the renderer's final look, or the app's rendered shading (interactive: cheaper, fewer samples and simpler shadows). */
export interface RecipeRender { size: number; filter: 1 | 2 | 4; lights: string; engine: RenderEngine; preset: 'final' | 'interactive' }

export interface Recipe {
  /** Seed of the whole dataset: sample i's seed is derived from it and i. */
  seed: number;
  /** 'mannequin' or a head file (relative to the recipe), chosen by weight. */
  heads: { head: string; weight: number }[];
  params: Partial<Record<Exclude<keyof ModelParams, 'seed'>, Draw<number>>>;
  operations: RecipeOperation[];
  modifiers: RecipeModifier[];
  colour?: RecipeColour;
  views: RecipeView[];
  render: RecipeRender;
  outputs: OutputKind[];
  /** A groom whose longest strand is shorter than this (cm) fails: a cut above every root leaves no hair. */
  minLength: number;
}

const MAX_ENTRIES = 256;
const VIEW_NAME = /^[a-z0-9][a-z0-9-]{0,31}$/;

/** A number drawn within [min, max] (whole numbers where `whole`). */
function numberDraw(v: Json, path: string, min: number, max: number, whole = false): Draw<number> {
  const one = (x: Json, p: string) => (whole ? integer(x, p, min, max) : finite(x, p, min, max));
  if (typeof v === 'number') return { fixed: one(v, path) };
  if (Array.isArray(v)) {
    const [lo, hi] = array(v, path, 2, 2).map((x, i) => one(x, join(path, i)));
    if (lo > hi) throw new RecipeError(path, `a range must go from low to high (got ${lo} to ${hi})`);
    return { uniform: [lo, hi], integer: whole };
  }
  return choiceDraw(v, path, (x, p) => one(x, p), 'a number, a range [low, high] or {"choice": [...]}');
}

/** One of `values` (fixed or by choice). */
function nameDraw<T extends string>(v: Json, path: string, values: readonly T[]): Draw<T> {
  const one = (x: Json, p: string): T => {
    if (typeof x !== 'string' || !values.includes(x as T)) throw new RecipeError(p, `must be one of ${values.join(', ')} (got ${describe(x)})`);
    return x as T;
  };
  if (typeof v === 'string') return { fixed: one(v, path) };
  return choiceDraw(v, path, one, `one of ${values.join(', ')} or {"choice": [...]}`);
}

function choiceDraw<T extends number | string>(v: Json, path: string, one: (x: Json, p: string) => T, expected: string): Draw<T> {
  if (!isObject(v) || !('choice' in v)) throw new RecipeError(path, `must be ${expected} (got ${describe(v)})`);
  onlyKeys(v, path, ['choice', 'weights']);
  const choice = array(v.choice, join(path, 'choice'), 1, MAX_ENTRIES).map((x, i) => one(x, join(join(path, 'choice'), i)));
  const weights = v.weights === undefined ? choice.map(() => 1)
    : array(v.weights, join(path, 'weights'), choice.length, choice.length).map((w, i) => finite(w, join(join(path, 'weights'), i), 0, 1e9));
  if (!(weights.reduce((a, b) => a + b, 0) > 0)) throw new RecipeError(join(path, 'weights'), 'must not all be 0');
  return { choice, weights };
}

/** Draws of a tool's or a modifier's parameters, each within its spec. */
function specDraws(specs: Record<string, ParamSpec>, v: Json, path: string, fixed: readonly string[] = []): Draws {
  const o = v === undefined ? {} : object(v, path);
  onlyKeys(o, path, Object.keys(specs).filter((k) => !fixed.includes(k)));
  const out: Draws = {};
  for (const [k, x] of Object.entries(o)) {
    const spec = specs[k], p = join(path, k);
    out[k] = spec.kind === 'number' ? numberDraw(x, p, spec.min, spec.max, spec.integer) : nameDraw(x, p, spec.values);
  }
  return out;
}

const odds = (v: Json, path: string, fallback: number) => (v === undefined ? fallback : finite(v, path, 0, 1));
const count = (v: Json, path: string, fallback: number) => (v === undefined ? { fixed: fallback } : numberDraw(v, path, 0, 40, true));

function operation(v: Json, path: string): RecipeOperation {
  const o = object(v, path);
  const op = o.op;
  if (typeof op !== 'string' || !(RECIPE_OPS as readonly string[]).includes(op)) throw new RecipeError(join(path, 'op'), `must be one of ${RECIPE_OPS.join(', ')} (got ${describe(op)})`);
  const base = { odds: odds(o.odds, join(path, 'odds'), 1) };
  const p = (k: string) => join(path, k);
  switch (op as RecipeOpKind) {
    case 'cut':
      onlyKeys(o, path, ['op', 'odds', 'height', 'slope']);
      return { op: 'cut', ...base, height: numberDraw(o.height, p('height'), -100, 100), slope: o.slope === undefined ? { fixed: 0 } : numberDraw(o.slope, p('slope'), -50, 50) };
    case 'fringe':
      onlyKeys(o, path, ['op', 'odds', 'height']);
      return { op: 'fringe', ...base, height: numberDraw(o.height, p('height'), -100, 100) };
    case 'curls':
      onlyKeys(o, path, ['op', 'odds', 'count', 'along', 'symmetry', 'params']);
      return {
        op: 'curls', ...base, count: count(o.count, p('count'), 4), along: o.along === undefined ? { fixed: 0.6 } : numberDraw(o.along, p('along'), 0, 1),
        symmetry: odds(o.symmetry, p('symmetry'), 1), params: specDraws(TOOL_PARAMS.curler, o.params, p('params')),
      };
    case 'braid':
      onlyKeys(o, path, ['op', 'odds', 'pigtails', 'params']);
      return { op: 'braid', ...base, pigtails: odds(o.pigtails, p('pigtails'), 0), params: specDraws(TOOL_PARAMS.braid, o.params, p('params')) };
    case 'comb':
      onlyKeys(o, path, ['op', 'odds', 'direction', 'count', 'params']);
      return {
        op: 'comb', ...base, direction: o.direction === undefined ? { fixed: 'back' } : nameDraw(o.direction, p('direction'), COMB_DIRECTIONS),
        count: count(o.count, p('count'), 1), params: specDraws(TOOL_PARAMS.comb, o.params, p('params')),
      };
    case 'settle':
      onlyKeys(o, path, ['op', 'odds', 'params']);
      return { op: 'settle', ...base, params: specDraws(TOOL_PARAMS.settle, o.params, p('params')) };
    default: {
      onlyKeys(o, path, ['op', 'odds', 'count', 'regions', 'symmetry', 'params']);
      const regions = o.regions === undefined ? [] : array(o.regions, p('regions'), 1, REGION_NAMES.length).map((r, i) => {
        if (!REGION_NAMES.includes(r as RegionName)) throw new RecipeError(join(p('regions'), i), `unknown region ${describe(r)} (regions: ${REGION_NAMES.join(', ')})`);
        return r as RegionName;
      });
      return {
        op: op as BrushOp, ...base, count: count(o.count, p('count'), 1), regions, symmetry: odds(o.symmetry, p('symmetry'), 0),
        params: specDraws(TOOL_PARAMS[op as BrushOp], o.params, p('params')),
      };
    }
  }
}

function modifier(v: Json, path: string): RecipeModifier {
  const o = object(v, path);
  onlyKeys(o, path, ['kind', 'odds', 'params']);
  if (!MODIFIER_KINDS.includes(o.kind as ModifierKind)) throw new RecipeError(join(path, 'kind'), `must be one of ${MODIFIER_KINDS.join(', ')} (got ${describe(o.kind)})`);
  const kind = o.kind as ModifierKind;
  return { kind, odds: odds(o.odds, join(path, 'odds'), 1), params: specDraws(MODIFIER_PARAMS[kind], o.params, join(path, 'params')) };
}

function colour(v: Json, path: string): RecipeColour {
  const o = object(v, path);
  onlyKeys(o, path, ['melanin', 'redness', 'tipMelanin', 'tipRedness', 'variation']);
  const share = (k: string, fallback?: number) => (o[k] === undefined ? (fallback === undefined ? undefined : { fixed: fallback }) : numberDraw(o[k], join(path, k), 0, 1));
  return {
    melanin: share('melanin', 0.5)!, redness: share('redness', 0.2)!, variation: share('variation', 0.1)!,
    ...(o.tipMelanin !== undefined ? { tipMelanin: share('tipMelanin') } : {}), ...(o.tipRedness !== undefined ? { tipRedness: share('tipRedness') } : {}),
  };
}

function view(v: Json, path: string): RecipeView {
  const o = object(v, path);
  onlyKeys(o, path, ['name', 'azimuth', 'elevation', 'distance', 'fov']);
  const name = string(o.name, join(path, 'name'));
  if (!VIEW_NAME.test(name)) throw new RecipeError(join(path, 'name'), `must be 1 to 32 lower-case letters, digits and dashes, as it names files (got ${describe(name)})`);
  return {
    name,
    azimuth: numberDraw(o.azimuth ?? 0, join(path, 'azimuth'), -360, 360),
    elevation: numberDraw(o.elevation ?? 0, join(path, 'elevation'), -89, 89),
    distance: numberDraw(o.distance ?? 90, join(path, 'distance'), 20, 1000),
    fov: finite(o.fov ?? 35, join(path, 'fov'), 1, 170),
  };
}

const ENGINES: readonly RenderEngine[] = ['auto', 'webgpu', 'webgl'];

function render(v: Json, path: string): RecipeRender {
  const o = object(v ?? {}, path);
  onlyKeys(o, path, ['size', 'filter', 'lights', 'engine', 'preset']);
  const preset = o.preset ?? 'final';
  if (preset !== 'final' && preset !== 'interactive') throw new RecipeError(join(path, 'preset'), `must be final or interactive (got ${describe(preset)})`);
  const filter = integer(o.filter ?? 2, join(path, 'filter'), 1, 4);
  if (filter === 3) throw new RecipeError(join(path, 'filter'), 'must be 1, 2 or 4 (got 3)');
  const lights = o.lights ?? 'studio';
  if (typeof lights !== 'string' || !(lights in LIGHT_PRESETS)) throw new RecipeError(join(path, 'lights'), `must be one of ${Object.keys(LIGHT_PRESETS).join(', ')} (got ${describe(lights)})`);
  const engine = o.engine ?? 'auto';
  if (!ENGINES.includes(engine as RenderEngine)) throw new RecipeError(join(path, 'engine'), `must be one of ${ENGINES.join(', ')} (got ${describe(engine)})`);
  return { size: integer(o.size ?? 512, join(path, 'size'), 16, 4096), filter: filter as 1 | 2 | 4, lights, engine: engine as RenderEngine, preset };
}

/** Checks a parsed recipe and returns it typed; throws RecipeError naming the first bad field. */
export function readRecipe(json: Json): Recipe {
  const o = object(json, '');
  if (o.format !== RECIPE_FORMAT) throw new RecipeError('format', `must be "${RECIPE_FORMAT}": this is not a Coif dataset recipe (got ${describe(o.format)})`);
  if (o.version !== RECIPE_VERSION) throw new RecipeError('version', `must be ${RECIPE_VERSION}, the version this Coif reads (got ${describe(o.version)})`);
  onlyKeys(o, '', ['format', 'version', 'seed', 'heads', 'params', 'operations', 'modifiers', 'colour', 'views', 'render', 'outputs', 'minLength']);
  const heads = array(o.heads ?? ['mannequin'], 'heads', 1, MAX_ENTRIES).map((h, i) => {
    const p = join('heads', i);
    if (typeof h === 'string') return { head: string(h, p), weight: 1 };
    const ho = object(h, p);
    onlyKeys(ho, p, ['head', 'weight']);
    return { head: string(ho.head, join(p, 'head')), weight: finite(ho.weight ?? 1, join(p, 'weight'), 0, 1e9) };
  });
  if (!(heads.reduce((a, h) => a + h.weight, 0) > 0)) throw new RecipeError('heads', 'the weights must not all be 0');
  const params: Recipe['params'] = {};
  for (const [k, v] of Object.entries(object(o.params ?? {}, 'params'))) {
    if (k === 'seed') throw new RecipeError('params.seed', 'is drawn per sample from the recipe\'s seed: set "seed" at the top');
    if (!Object.hasOwn(PARAM_RANGES, k)) throw new RecipeError(join('params', k), `unknown parameter (parameters: ${Object.keys(PARAM_RANGES).filter((n) => n !== 'seed').join(', ')})`);
    const r = PARAM_RANGES[k as keyof ModelParams];
    params[k as Exclude<keyof ModelParams, 'seed'>] = numberDraw(v, join('params', k), r.min, r.max, r.integer);
  }
  const views = array(o.views ?? [{ name: 'front' }], 'views', 0, 64).map((v, i) => view(v, join('views', i)));
  views.forEach((v, i) => { if (views.findIndex((w) => w.name === v.name) !== i) throw new RecipeError(join(join('views', i), 'name'), `"${v.name}" names two views`); });
  const outputs = array(o.outputs ?? ['style', 'data'], 'outputs', 1, OUTPUT_KINDS.length).map((x, i) => {
    if (!OUTPUT_KINDS.includes(x as OutputKind)) throw new RecipeError(join('outputs', i), `must be one of ${OUTPUT_KINDS.join(', ')} (got ${describe(x)})`);
    return x as OutputKind;
  });
  if (outputs.some((x) => VIEW_OUTPUTS.includes(x)) && views.length === 0) throw new RecipeError('views', `must hold a view for the outputs ${outputs.filter((x) => VIEW_OUTPUTS.includes(x)).join(', ')}`);
  return {
    seed: integer(o.seed ?? 1, 'seed', 0, 0xffffffff),
    heads,
    params,
    operations: array(o.operations ?? [], 'operations', 0, MAX_ENTRIES).map((v, i) => operation(v, join('operations', i))),
    modifiers: array(o.modifiers ?? [], 'modifiers', 0, 64).map((v, i) => modifier(v, join('modifiers', i))),
    ...(o.colour !== undefined ? { colour: colour(o.colour, 'colour') } : {}),
    views,
    render: render(o.render, 'render'),
    outputs: [...new Set(outputs)],
    minLength: finite(o.minLength ?? 1, 'minLength', 0, 200),
  };
}

/** The largest recipe read: recipes are small; a huge one is a mistake. */
export const MAX_RECIPE_BYTES = 4 << 20;

/** Parses and checks recipe text; `file` names it in the error. */
export function parseRecipe(text: string, file: string): Recipe {
  if (text.length > MAX_RECIPE_BYTES) throw new RecipeError('', `${file}: ${text.length} bytes, more than a recipe's ${MAX_RECIPE_BYTES}`);
  const json = parseJson(text, file);
  try {
    return readRecipe(json);
  } catch (e) {
    if (e instanceof RecipeError) throw new RecipeError(e.path, `${e.reason} (in ${file})`);
    throw e;
  }
}
