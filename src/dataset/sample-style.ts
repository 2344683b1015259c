/**
 * One sample of a recipe: its seed, head, modeling parameters, operations,
 * modifiers, colour and views, drawn from the recipe's seed and the sample's
 * index alone, so sample i is the same whether made alone, in a run of
 * thousands, on this machine or on a cluster node. Each kind of draw has its
 * own stream (and each operation its own), so adding one to a recipe never
 * shifts the others.
 */
import { createRandom, deriveSeed, type Random } from '../core/random.ts';
import { resolveParams, type ModelParams } from '../core/params.ts';
import type { HairModel, PreparedHead } from '../core/hair-model.ts';
import type { HairColour } from '../core/hair-colour.ts';
import type { Vec3 } from '../core/vec3.ts';
import { StyleSession } from '../style/style-session.ts';
import type { HeadReference } from '../style/style-document.ts';
import type { Modifier } from '../tools/modifiers/modifier-params.ts';
import { defaultModifierParams } from '../tools/modifiers/modifier-params.ts';
import { drawAll, drawValue } from './draw.ts';
import { drawOperation } from './recipe-operations.ts';
import type { Recipe } from './recipe.ts';
import { SampleError } from './sample-error.ts';

const enum Stream { Head, Params, Operations, Modifiers, Colour, Views }

/** Sample i's seed (also its hair's seed). */
export const sampleSeed = (recipe: Recipe, index: number) => deriveSeed(recipe.seed, index);

/** Sample i's name: its files' folder. */
export const sampleId = (index: number) => `s${String(index).padStart(6, '0')}`;

const stream = (seed: number, stage: Stream, sub = 0): Random => createRandom(deriveSeed(deriveSeed(seed, stage), sub));

/** The head sample i grows on: an entry of recipe.heads ('mannequin' or a file). */
export function sampleHead(recipe: Recipe, index: number): string {
  return drawValue({ choice: recipe.heads.map((h) => h.head), weights: recipe.heads.map((h) => h.weight) }, stream(sampleSeed(recipe, index), Stream.Head));
}

export function sampleParams(recipe: Recipe, index: number): ModelParams {
  const seed = sampleSeed(recipe, index), random = stream(seed, Stream.Params);
  const drawn: Record<string, number> = {};
  for (const [k, d] of Object.entries(recipe.params)) drawn[k] = drawValue(d, random);
  return resolveParams({ ...drawn, seed });
}

export interface SampleCamera { position: Vec3; target: Vec3; fov: number }
export interface SampleView { name: string; azimuth: number; elevation: number; distance: number; camera: SampleCamera }

/** The cameras look at the head's middle, a little below the cranium centre (as the renderer's final camera). */
const VIEW_TARGET: Vec3 = [0, -3, 0];

export function sampleViews(recipe: Recipe, index: number): SampleView[] {
  const random = stream(sampleSeed(recipe, index), Stream.Views);
  return recipe.views.map((v) => {
    const azimuth = drawValue(v.azimuth, random), elevation = drawValue(v.elevation, random), distance = drawValue(v.distance, random);
    const a = azimuth * Math.PI / 180, e = elevation * Math.PI / 180;
    const position: Vec3 = [VIEW_TARGET[0] + distance * Math.sin(a) * Math.cos(e), VIEW_TARGET[1] + distance * Math.sin(e), VIEW_TARGET[2] + distance * Math.cos(a) * Math.cos(e)];
    return { name: v.name, azimuth, elevation, distance, camera: { position, target: VIEW_TARGET, fov: v.fov } };
  });
}

function sampleColour(recipe: Recipe, seed: number): HairColour | undefined {
  const c = recipe.colour;
  if (!c) return undefined;
  const random = stream(seed, Stream.Colour);
  const melanin = drawValue(c.melanin, random), redness = drawValue(c.redness, random), variation = drawValue(c.variation, random);
  const tipMelanin = c.tipMelanin && drawValue(c.tipMelanin, random), tipRedness = c.tipRedness && drawValue(c.tipRedness, random);
  return { melanin, redness, ...(tipMelanin !== undefined ? { tipMelanin } : {}), ...(tipRedness !== undefined ? { tipRedness } : {}), variation, seed: Math.floor(random() * 0x100000000) };
}

function sampleModifiers(recipe: Recipe, seed: number): Modifier[] {
  const out: Modifier[] = [];
  recipe.modifiers.forEach((m, i) => {
    const random = stream(seed, Stream.Modifiers, i);
    if (!(random() < m.odds)) return;
    const params = { ...defaultModifierParams(m.kind), ...drawAll(m.params, random) };
    out.push({ kind: m.kind, enabled: true, seed: Math.floor(random() * 0x100000000), params } as Modifier);
  });
  return out;
}

/** What was drawn for a sample, for its manifest record. */
export interface SampleDraws {
  head: string;
  params: ModelParams;
  operations: Record<string, unknown>[];
  modifiers: Modifier[];
  colour?: HairColour;
  views: SampleView[];
}

/**
 * Grows and styles sample i on its head (prepared as sampleHead says): the
 * session holds its style document, `shown` the hair with its modifiers. Throws SampleError when the groom it draws
 * leaves no hair at least recipe.minLength long.
 */
export function styleSample(recipe: Recipe, index: number, prepared: PreparedHead, head: HeadReference): { session: StyleSession; shown: HairModel; draws: SampleDraws } {
  const seed = sampleSeed(recipe, index), params = sampleParams(recipe, index);
  const session = StyleSession.grow(prepared, params, head, { limit: 1, strandBudget: 0 });
  const operations: Record<string, unknown>[] = [];
  recipe.operations.forEach((op, i) => {
    const { ops, drawn } = drawOperation(op, session.model, stream(seed, Stream.Operations, i));
    if (!drawn) return;
    operations.push(drawn);
    for (const o of ops) session.apply(o);
  });
  const modifiers = sampleModifiers(recipe, seed);
  if (modifiers.length) session.setModifiers(modifiers);
  const colour = sampleColour(recipe, seed);
  if (colour) session.setColour(colour);
  const shown = session.shownModel(), longest = longestStrand(shown);
  if (!(longest >= recipe.minLength)) {
    throw new SampleError(`no strand is ${recipe.minLength} cm long or more (the longest is ${longest.toFixed(2)} cm)`);
  }
  return { session, shown, draws: { head: sampleHead(recipe, index), params, operations, modifiers, ...(colour ? { colour } : {}), views: sampleViews(recipe, index) } };
}

function longestStrand(model: HairModel): number {
  const s = model.strands;
  let best = 0;
  for (let i = 0; i < s.strandCount; i++) best = Math.max(best, s.strandLength(i));
  return best;
}

