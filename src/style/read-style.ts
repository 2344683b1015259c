/**
 * Reads a style document from outside: migrates older versions, then checks
 * every field before anything is applied. The first bad field is reported by its
 * JSON path ("operations[2].params.radius") and the reason.
 */
import { REGION_NAMES } from '../core/hair-area.ts';
import { ParamError, resolveParams } from '../core/params.ts';
import type { Vec3 } from '../core/vec3.ts';
import type { ParamSpec, ToolName } from '../tools/tool-params.ts';
import { TOOL_PARAMS } from '../tools/tool-params.ts';
import type { SelectionSpec, RegionName } from '../tools/selection.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import { normalizeSample } from '../tools/tool-sample.ts';
import type { Operation } from './operation.ts';
import { OPERATION_TOOLS } from './operation.ts';
import type { HeadReference, ReferenceImage, ReferenceView, ScalpEdit, StyleDocument } from './style-document.ts';
import { operationToJson, REFERENCE_VIEWS, STYLE_FORMAT, STYLE_VERSION, type ImportedHairReference } from './style-document.ts';
import { axesProblem, SIGNED_AXES, type SignedAxis } from '../core/axes.ts';
import type { ColourDab, HairColour } from '../core/hair-colour.ts';
import { describe, fieldChecks, isObject, join, type Json } from './json-fields.ts';
import { MAX_PART_POINTS, MAX_PARTS, PART_REACH, type Parting } from '../core/parting.ts';
import { MODIFIER_KINDS, MODIFIER_PARAMS, type Modifier, type ModifierKind } from '../tools/modifiers/modifier-params.ts';

export class StyleError extends Error {
  constructor(readonly path: string, readonly reason: string) {
    super(path ? `${path}: ${reason}` : reason);
    this.name = 'StyleError';
  }
}

const { object, onlyKeys, finite, integer, boolean, string, array, parseJson } = fieldChecks(StyleError);

/** The largest style document read: the replay budget's samples take about 30 MB, an edited scalp of a big head as much again. */
export const MAX_STYLE_BYTES = 256 << 20;

/**
 * The most operations and stroke samples, all together, a document may ask to
 * replay (each operation counts one, each sample of its path one more): a long
 * session records a few hundred thousand; the path and operation caps alone allowed 10^11.
 */
export const MAX_REPLAY_STEPS = 1_000_000;

/** Coordinates are kept to a box well around any head, cm. */
const REACH = 1000;

function vec3(v: Json, path: string): Vec3 {
  const a = array(v, path, 3, 3);
  return [finite(a[0], join(path, 0), -REACH, REACH), finite(a[1], join(path, 1), -REACH, REACH), finite(a[2], join(path, 2), -REACH, REACH)];
}

function sample(v: Json, path: string): ToolSample {
  const a = array(v, path, 6, 6);
  const n = a.map((x, i) => finite(x, join(path, i), -REACH, REACH));
  if (!(Math.hypot(n[3], n[4], n[5]) > 1e-6)) throw new StyleError(path, 'the direction (entries 3 to 5) must not be zero');
  return normalizeSample({ position: [n[0], n[1], n[2]], direction: [n[3], n[4], n[5]] });
}

function selection(v: Json, path: string): SelectionSpec | undefined {
  if (v === undefined) return undefined;
  const o = object(v, path);
  onlyKeys(o, path, ['regions', 'spheres', 'set', 'invert']);
  const out: SelectionSpec = {};
  if (o.regions !== undefined) {
    out.regions = array(o.regions, join(path, 'regions'), 1, REGION_NAMES.length).map((r, i) => {
      if (!REGION_NAMES.includes(r as RegionName)) throw new StyleError(join(join(path, 'regions'), i), `unknown region ${describe(r)} (regions: ${REGION_NAMES.join(', ')})`);
      return r as RegionName;
    });
  }
  if (o.spheres !== undefined) {
    out.spheres = array(o.spheres, join(path, 'spheres'), 1, 10_000).map((s, i) => {
      const p = join(join(path, 'spheres'), i), so = object(s, p);
      onlyKeys(so, p, ['centre', 'radius']);
      return { centre: vec3(so.centre, join(p, 'centre')), radius: finite(so.radius, join(p, 'radius'), 0, REACH) };
    });
  }
  if (o.set !== undefined) out.set = string(o.set, join(path, 'set'));
  if (o.invert !== undefined) out.invert = boolean(o.invert, join(path, 'invert'), false);
  return out;
}

function toolParams(tool: ToolName, v: Json, path: string): Record<string, number | string> {
  return specParams(TOOL_PARAMS[tool], v, path);
}

/** Parameters by their specs (a tool's or a modifier's): each one given checked, each one left out at its default. */
function specParams(specs: Record<string, ParamSpec>, v: Json, path: string): Record<string, number | string> {
  const o = v === undefined ? {} : object(v, path);
  onlyKeys(o, path, Object.keys(specs));
  const out: Record<string, number | string> = {};
  for (const [name, spec] of Object.entries(specs)) {
    const x = o[name], p = join(path, name);
    if (x === undefined) { out[name] = spec.default; continue; }
    if (spec.kind === 'choice') {
      if (typeof x !== 'string' || !spec.values.includes(x)) throw new StyleError(p, `must be one of ${spec.values.join(', ')} (got ${describe(x)})`);
      out[name] = x;
    } else {
      out[name] = finite(x, p, spec.min, spec.max);
      if (spec.integer && !Number.isInteger(x)) throw new StyleError(p, `must be an integer (got ${x})`);
    }
  }
  return out;
}

function operation(v: Json, path: string): Operation {
  const o = object(v, path);
  const tool = o.tool;
  if (typeof tool !== 'string' || !(OPERATION_TOOLS as readonly string[]).includes(tool)) {
    throw new StyleError(join(path, 'tool'), `unknown tool ${describe(tool)} (tools: ${OPERATION_TOOLS.join(', ')})`);
  }
  const t = tool as Operation['tool'];
  switch (t) {
    case 'lock':
      onlyKeys(o, path, ['tool', 'selection', 'locked', 'symmetry']);
      return { tool: t, selection: selection(o.selection, join(path, 'selection')), locked: boolean(o.locked, join(path, 'locked'), true), symmetry: boolean(o.symmetry, join(path, 'symmetry'), false) };
    case 'set': {
      onlyKeys(o, path, ['tool', 'name', 'selection', 'remove']);
      const remove = boolean(o.remove, join(path, 'remove'), false);
      return { tool: t, name: string(o.name, join(path, 'name')), selection: selection(o.selection, join(path, 'selection')), ...(remove ? { remove } : {}) };
    }
    case 'settle':
      onlyKeys(o, path, ['tool', 'params', 'selection', 'symmetry']);
      return {
        tool: t, params: toolParams(t, o.params, join(path, 'params')) as never,
        selection: selection(o.selection, join(path, 'selection')), symmetry: boolean(o.symmetry, join(path, 'symmetry'), false),
      };
    case 'braid': {
      onlyKeys(o, path, ['tool', 'params', 'clusters', 'symmetry']);
      const clusters = array(o.clusters, join(path, 'clusters'), 3, 3).map((c, i) => selection(c, join(join(path, 'clusters'), i)) ?? {});
      return { tool: t, params: toolParams(t, o.params, join(path, 'params')) as never, clusters: clusters as [SelectionSpec, SelectionSpec, SelectionSpec], symmetry: boolean(o.symmetry, join(path, 'symmetry'), false) };
    }
    default: {
      onlyKeys(o, path, ['tool', 'params', 'path', 'selection', 'symmetry']);
      const samples = array(o.path, join(path, 'path'), 1, 100_000).map((s, i) => sample(s, join(join(path, 'path'), i)));
      return {
        tool: t, params: toolParams(t, o.params, join(path, 'params')) as never, path: samples,
        selection: selection(o.selection, join(path, 'selection')), symmetry: boolean(o.symmetry, join(path, 'symmetry'), false),
      };
    }
  }
}

/** The most modifiers a style may list. */
export const MAX_MODIFIERS = 64;

function modifier(v: Json, path: string): Modifier {
  const o = object(v, path);
  onlyKeys(o, path, ['kind', 'enabled', 'seed', 'scope', 'params']);
  const kind = o.kind as ModifierKind;
  if (typeof kind !== 'string' || !MODIFIER_KINDS.includes(kind)) throw new StyleError(join(path, 'kind'), `unknown modifier ${describe(kind)} (modifiers: ${MODIFIER_KINDS.join(', ')})`);
  const scope = selection(o.scope, join(path, 'scope'));
  return {
    kind, enabled: boolean(o.enabled, join(path, 'enabled'), true), seed: o.seed === undefined ? 1 : integer(o.seed, join(path, 'seed'), 0, 0xffffffff),
    ...(scope ? { scope } : {}), params: specParams(MODIFIER_PARAMS[kind], o.params, join(path, 'params')),
  } as Modifier;
}

function modifierList(v: Json, path: string): Modifier[] {
  return array(v, path, 0, MAX_MODIFIERS).map((m, i) => modifier(m, join(path, i)));
}

/** Checks a modifier list made in code exactly as a document's would be, and returns a fresh copy. */
export function checkModifiers(list: readonly Modifier[]): Modifier[] {
  return modifierList(JSON.parse(JSON.stringify(list)), 'modifiers');
}

function headReference(v: Json, path: string): HeadReference {
  const o = object(v, path);
  onlyKeys(o, path, ['name', 'file', 'vertices', 'triangles']);
  const out: HeadReference = {
    name: string(o.name, join(path, 'name')),
    vertices: finite(o.vertices, join(path, 'vertices'), 3, 1e8),
    triangles: finite(o.triangles, join(path, 'triangles'), 1, 1e8),
  };
  if (o.file !== undefined) out.file = string(o.file, join(path, 'file'));
  return out;
}

/** Parting lines drawn on the scalp. */
function parts(v: Json, path: string): Parting[] {
  return array(v, path, 0, MAX_PARTS).map((p, i) => {
    const pp = join(path, i), o = object(p, pp);
    onlyKeys(o, pp, ['points', 'reach']);
    const points = array(o.points, join(pp, 'points'), 2, MAX_PART_POINTS).map((q, j) => vec3(q, join(join(pp, 'points'), j)));
    return { points, reach: finite(o.reach, join(pp, 'reach'), PART_REACH.min, PART_REACH.max) };
  });
}

/** The edited scalp: triangles of the named head, ascending, each with a region; growth directions whole. */
function scalpEdit(v: Json, path: string, head: HeadReference): ScalpEdit {
  const o = object(v, path);
  onlyKeys(o, path, ['area', 'growth']);
  const out: ScalpEdit = {};
  if (o.area !== undefined) {
    const a = object(o.area, join(path, 'area'));
    onlyKeys(a, join(path, 'area'), ['triangles', 'regions']);
    const tp = join(join(path, 'area'), 'triangles'), rp = join(join(path, 'area'), 'regions');
    const triangles = array(a.triangles, tp, 1, head.triangles).map((t, i) => integer(t, join(tp, i), 0, head.triangles - 1));
    const regions = array(a.regions, rp, triangles.length, triangles.length).map((r, i) => integer(r, join(rp, i), 0, REGION_NAMES.length - 1));
    for (let i = 1; i < triangles.length; i++) if (triangles[i] <= triangles[i - 1]) throw new StyleError(join(tp, i), 'triangles must be listed in ascending order, each once');
    out.area = { triangles, regions };
  }
  if (o.growth !== undefined) {
    const g = object(o.growth, join(path, 'growth'));
    onlyKeys(g, join(path, 'growth'), ['whorl', 'twist', 'parting', 'regions', 'parts']);
    const gp = join(path, 'growth');
    const parting = object(g.parting, join(gp, 'parting'));
    onlyKeys(parting, join(gp, 'parting'), ['enabled', 'x']);
    out.growth = {
      whorl: vec3(g.whorl, join(gp, 'whorl')),
      twist: finite(g.twist, join(gp, 'twist'), -20, 20),
      parting: { enabled: boolean(parting.enabled, join(join(gp, 'parting'), 'enabled'), false), x: finite(parting.x, join(join(gp, 'parting'), 'x'), -REACH, REACH) },
      regions: array(g.regions, join(gp, 'regions'), REGION_NAMES.length, REGION_NAMES.length).map((r, i) => {
        const rp = join(join(gp, 'regions'), i), ro = object(r, rp);
        onlyKeys(ro, rp, ['dir', 'weight']);
        return { dir: vec3(ro.dir, join(rp, 'dir')), weight: finite(ro.weight, join(rp, 'weight'), 0, 1) };
      }),
    };
    if (g.parts !== undefined) out.growth.parts = parts(g.parts, join(gp, 'parts'));
  }
  return out;
}

/** The most colour dabs a document holds: hours of painting. */
export const MAX_COLOUR_DABS = 100_000;

/** The hair's colour: pigment 0..1 at root and tip, variation and seed, the dabs painted on the scalp. */
function hairColour(v: Json, path: string): HairColour {
  const o = object(v, path);
  onlyKeys(o, path, ['melanin', 'redness', 'tipMelanin', 'tipRedness', 'variation', 'seed', 'paint']);
  const unit = (key: string) => finite(o[key], join(path, key), 0, 1);
  const out: HairColour = { melanin: unit('melanin'), redness: unit('redness'), variation: unit('variation'), seed: integer(o.seed, join(path, 'seed'), 0, 0xffffffff) };
  if (o.tipMelanin !== undefined) out.tipMelanin = unit('tipMelanin');
  if (o.tipRedness !== undefined) out.tipRedness = unit('tipRedness');
  if (o.paint !== undefined) {
    const pp = join(path, 'paint');
    out.paint = array(o.paint, pp, 0, MAX_COLOUR_DABS).map((d, i): ColourDab => {
      const dp = join(pp, i), od = object(d, dp);
      onlyKeys(od, dp, ['centre', 'radius', 'melanin', 'redness', 'strength']);
      return {
        centre: vec3(od.centre, join(dp, 'centre')), radius: finite(od.radius, join(dp, 'radius'), 0.01, 100),
        melanin: finite(od.melanin, join(dp, 'melanin'), 0, 1), redness: finite(od.redness, join(dp, 'redness'), 0, 1), strength: finite(od.strength, join(dp, 'strength'), 0, 1),
      };
    });
  }
  return out;
}

/** Checks a colour made in code as one read from a document would be; returns a fresh copy. */
export function checkHairColour(c: HairColour): HairColour {
  return hairColour(JSON.parse(JSON.stringify(c)), 'colour');
}

/**
 * Checks an operation made in code (the UI, tests) exactly as one read from a
 * document would be, and returns a fresh copy: what a session records can always
 * be written and read back.
 */
export function checkOperation(op: Operation): Operation {
  return operation(JSON.parse(JSON.stringify(operationToJson(op))), 'operation');
}

/** Checks one tool sample; returns it with a unit direction. */
export function checkSample(s: ToolSample, path = 'sample'): ToolSample {
  if (!isObject(s) || !Array.isArray(s.position) || !Array.isArray(s.direction)) throw new StyleError(path, `must have a position and a direction (got ${describe(s)})`);
  return sample([...s.position, ...s.direction], path);
}

/** A reference image's height (cm) and how far its centre may be from the head frame's origin (cm). */
export const REFERENCE_SCALE = { min: 1, max: 500 };
export const REFERENCE_REACH = 200;

/** The reference photos: one a view at most, each naming its file. */
function referenceList(v: Json, path: string): ReferenceImage[] {
  const seen = new Set<string>();
  return array(v, path, 0, REFERENCE_VIEWS.length).map((r, i): ReferenceImage => {
    const rp = join(path, i), o = object(r, rp);
    onlyKeys(o, rp, ['view', 'file', 'opacity', 'scale', 'offset', 'visible']);
    const view = o.view as ReferenceView;
    if (!REFERENCE_VIEWS.includes(view)) throw new StyleError(join(rp, 'view'), `must be one of ${REFERENCE_VIEWS.join(', ')} (got ${describe(o.view)})`);
    if (seen.has(view)) throw new StyleError(join(rp, 'view'), `the ${view} view has a reference image already (one a view)`);
    seen.add(view);
    const offset = array(o.offset, join(rp, 'offset'), 2, 2).map((x, j) => finite(x, join(join(rp, 'offset'), j), -REFERENCE_REACH, REFERENCE_REACH));
    return {
      view, file: string(o.file, join(rp, 'file')), opacity: finite(o.opacity, join(rp, 'opacity'), 0, 1),
      scale: finite(o.scale, join(rp, 'scale'), REFERENCE_SCALE.min, REFERENCE_SCALE.max), offset: [offset[0], offset[1]],
      visible: boolean(o.visible, join(rp, 'visible'), true),
    };
  });
}

/** Checks reference images made in code (the app) as a document's are; returns a fresh copy. */
export function checkReferences(list: readonly ReferenceImage[]): ReferenceImage[] {
  return referenceList(JSON.parse(JSON.stringify(list)), 'references');
}

/** Migrations from each older version to the next. */
const MIGRATIONS: Record<number, (doc: Record<string, Json>) => Record<string, Json>> = {
  // Version 2 added the optional edited `scalp`; a version 1 document has none and reads as it is.
  1: (doc) => ({ ...doc, version: 2 }),
  // Version 3 added the optional imported `hair`; a version 2 document grows its hair and reads as it is.
  2: (doc) => ({ ...doc, version: 3 }),
  // Version 4 grows hair away from the face (params.faceClear), drapes it (params.settleSteps) and adds the
  // settle operation; older hair did neither.
  3: (doc) => ({ ...doc, version: 4, ...(doc.params === undefined || isObject(doc.params) ? { params: { ...doc.params, faceClear: 0, settleSteps: 0 } } : {}) }),
  // Version 5 added the grooming toolbox (new brushes, modifiers, hair colour, parts, reference images), all
  // optional: a version 4 document reads as it is.
  4: (doc) => ({ ...doc, version: 5 }),
};

/** The imported hair a style starts from. */
function importedHair(v: Json, path: string): ImportedHairReference {
  const o = object(v, path);
  onlyKeys(o, path, ['file', 'units', 'up', 'front', 'madeOn', 'strands', 'points']);
  const units = o.units;
  if (units !== 'auto' && units !== 'cm' && units !== 'm' && units !== 'mm') throw new StyleError(join(path, 'units'), `must be "auto", "cm", "m" or "mm" (got ${describe(units)})`);
  const axis = (v: Json, key: string): SignedAxis => {
    if (!SIGNED_AXES.includes(v as SignedAxis)) throw new StyleError(join(path, key), `must be one of ${SIGNED_AXES.join(', ')} (got ${describe(v)})`);
    return v as SignedAxis;
  };
  const up = axis(o.up, 'up'), front = axis(o.front, 'front');
  const problem = axesProblem({ up, front });
  if (problem) throw new StyleError(join(path, 'front'), problem);
  const out: ImportedHairReference = {
    file: string(o.file, join(path, 'file')), units, up, front,
    strands: integer(o.strands, join(path, 'strands'), 1, 1e8), points: integer(o.points, join(path, 'points'), 2, 1e9),
  };
  if (o.madeOn !== undefined) out.madeOn = string(o.madeOn, join(path, 'madeOn'));
  return out;
}

/** Checks a parsed document and returns it typed; throws StyleError naming the first bad field. */
export function readStyleDocument(json: Json): StyleDocument {
  let o = object(json, '');
  if (o.format !== STYLE_FORMAT) throw new StyleError('format', `must be "${STYLE_FORMAT}": this is not a Coif style document (got ${describe(o.format)})`);
  const version = o.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) throw new StyleError('version', `must be a whole number from 1 (got ${describe(version)})`);
  if (version > STYLE_VERSION) throw new StyleError('version', `this document is version ${version}, newer than this Coif reads (up to ${STYLE_VERSION}); update Coif to open it`);
  for (let v = version; v < STYLE_VERSION; v++) o = MIGRATIONS[v](o);
  onlyKeys(o, '', ['format', 'version', 'head', 'params', 'hair', 'scalp', 'colour', 'operations', 'modifiers', 'references']);
  const head = headReference(o.head, 'head');
  let params;
  const given = object(o.params ?? {}, 'params');
  // Numbers only: the command line's conversion of strings does not apply to documents.
  for (const [k, v] of Object.entries(given)) if (typeof v !== 'number') throw new StyleError(join('params', k), `must be a number (got ${describe(v)})`);
  try {
    params = resolveParams(given);
  } catch (e) {
    if (e instanceof ParamError) throw new StyleError(join('params', e.param), e.message);
    throw e;
  }
  const hair = o.hair === undefined ? undefined : importedHair(o.hair, 'hair');
  const scalp = o.scalp === undefined ? undefined : scalpEdit(o.scalp, 'scalp', head);
  const colour = o.colour === undefined ? undefined : hairColour(o.colour, 'colour');
  const ops = array(o.operations ?? [], 'operations', 0, MAX_REPLAY_STEPS);
  // Counted before any is checked, so that a document over the budget is refused at once.
  let steps = 0;
  ops.forEach((op, i) => {
    const path = isObject(op) && Array.isArray(op.path) ? op.path : undefined;
    steps += 1 + (path?.length ?? 0);
    if (steps > MAX_REPLAY_STEPS) throw new StyleError(path ? join(join('operations', i), 'path') : join('operations', i), `the document asks to replay more than ${MAX_REPLAY_STEPS} operations and samples in all`);
  });
  const operations = ops.map((op, i) => operation(op, join('operations', i)));
  const modifiers = o.modifiers === undefined ? [] : modifierList(o.modifiers, 'modifiers');
  const references = o.references === undefined ? [] : referenceList(o.references, 'references');
  return { head, params, ...(hair ? { hair } : {}), ...(scalp ? { scalp } : {}), ...(colour ? { colour } : {}), operations, ...(modifiers.length ? { modifiers } : {}), ...(references.length ? { references } : {}) };
}

/** Parses and checks document text; `file` names it in the error. */
export function parseStyleDocument(text: string, file: string): StyleDocument {
  const json = parseJson(text, file);
  try {
    return readStyleDocument(json);
  } catch (e) {
    if (e instanceof StyleError) throw new StyleError(e.path, `${e.reason} (in ${file})`);
    throw e;
  }
}
