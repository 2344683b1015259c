/**
 * Makes one sample of a dataset: styles it (src/dataset/sample-style.ts), then
 * writes what the recipe asks for into DIR/samples/<id>/, each file atomically,
 * and its record (sample.json) last, so a sample whose record is there and
 * whose files match it is complete, whatever killed a run before.
 */
import { createHash } from 'node:crypto';
import { mkdirSync, readdirSync, rmSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { PNG } from 'pngjs';
import { prepareHead, type PreparedHead } from '../core/hair-model.ts';
import type { HeadMesh } from '../core/head-mesh.ts';
import type { Recipe } from '../dataset/recipe.ts';
import { SampleError } from '../dataset/sample-error.ts';
import { sampleHead, sampleId, sampleParams, sampleSeed, styleSample, type SampleDraws } from '../dataset/sample-style.ts';
import { headReference, writeStyleDocument } from '../style/style-document.ts';
import { exportGroom } from '../io/groom-export.ts';
import { writeAtomically } from '../io/write-atomically.ts';
import { depthPng, maskPng, orientationPng, strandMaps } from '../render/strand-maps.ts';
import { LIGHT_PRESETS } from '../render/render-settings.ts';
import type { RenderRequest } from '../render/render-request.ts';
import type { RenderReply } from './render-page-host.ts';
import { loadHead } from './load-head.ts';

export interface SampleFile { name: string; bytes: number; sha256: string }

/** A sample's manifest record. */
export interface SampleRecord {
  id: string;
  index: number;
  seed: number;
  head: string;
  /** What was drawn: parameters, operations, modifiers, colour, views (absent where the sample failed before). */
  drawn?: Omit<SampleDraws, 'head'>;
  strands?: number;
  files: SampleFile[];
  /** Stage times, ms. */
  ms: Record<string, number>;
  /** Why the sample has no groom (a draw the hair cannot take), or why writing it failed. */
  error?: string;
  /** The error was not the groom's (a render page that died, a full disk): a rerun makes the sample again. */
  transient?: boolean;
}

/** Draws a render in the worker's Chromium (render-page-host.ts). */
export type SampleRenderer = (request: RenderRequest) => Promise<RenderReply>;

/** What a worker keeps from sample to sample: heads read and prepared once. */
export class SampleMaker {
  private readonly heads = new Map<string, { mesh: HeadMesh; prepared: Map<number, PreparedHead> }>();

  constructor(readonly recipe: Recipe, readonly recipeFile: string, readonly out: string, private readonly render?: SampleRenderer) {}

  /** The folder of sample i. */
  folder(index: number): string {
    return join(this.out, 'samples', sampleId(index));
  }

  /** Makes sample i and returns its record (also written as its sample.json); a groom that fails is recorded, not thrown. */
  async make(index: number): Promise<SampleRecord> {
    const id = sampleId(index), folder = this.folder(index), ms: Record<string, number> = {};
    const headName = sampleHead(this.recipe, index);
    const record: SampleRecord = { id, index, seed: sampleSeed(this.recipe, index), head: headName, drawn: undefined, strands: undefined, files: [], ms };
    mkdirSync(folder, { recursive: true });
    // Files a killed run left half-written (never renamed into place).
    for (const f of readdirSync(folder)) if (f.startsWith('.') && f.endsWith('.tmp')) rmSync(join(folder, f), { force: true });
    let t = performance.now();
    const lap = (stage: string) => { const now = performance.now(); ms[stage] = Math.round(now - t); t = now; };
    // Failures while styling are the groom's (the same draw fails again); later ones are the machine's.
    let styled = false;
    try {
      const { mesh, prepared, file } = await this.head(headName, sampleParams(this.recipe, index).collisionResolution);
      lap('head');
      const { session, shown: model, draws } = styleSample(this.recipe, index, prepared, headReference(mesh, file && relative(folder, file)));
      lap('style');
      styled = true;
      record.drawn = { params: draws.params, operations: draws.operations, modifiers: draws.modifiers, ...(draws.colour ? { colour: draws.colour } : {}), views: draws.views };
      record.strands = model.strands.strandCount;
      const outputs = new Set(this.recipe.outputs);
      const files: { name: string; bytes: Uint8Array }[] = [];
      if (outputs.has('style')) files.push({ name: 'style.coif.json', bytes: new TextEncoder().encode(writeStyleDocument(session.document())) });
      // Research formats in metres (the USC-HairSalon convention); Alembic in cm, Unreal's groom units; y up.
      if (outputs.has('data')) files.push(...exportGroom(model, mesh, 'strands', { format: 'data', units: 'm', up: 'y', curves: 'strands', head: 'none' }));
      if (outputs.has('ply')) files.push(...exportGroom(model, mesh, 'strands', { format: 'ply', units: 'm', up: 'y', curves: 'strands', head: 'none' }, session.colour));
      if (outputs.has('abc')) files.push(...exportGroom(model, mesh, 'strands', { format: 'abc', units: 'cm', up: 'y', curves: 'all', head: 'none' }, session.colour));
      lap('export');
      const size = this.recipe.render.size;
      for (const view of draws.views) {
        if (outputs.has('orientation') || outputs.has('depth') || outputs.has('mask')) {
          const maps = strandMaps(mesh, model.strands, view.camera, size, size);
          if (outputs.has('orientation')) files.push({ name: `orientation-${view.name}.png`, bytes: orientationPng(maps) });
          if (outputs.has('depth')) files.push({ name: `depth-${view.name}.png`, bytes: depthPng(maps) });
          if (outputs.has('mask')) files.push({ name: `mask-${view.name}.png`, bytes: maskPng(maps) });
          lap(`maps-${view.name}`);
        }
        if (outputs.has('render')) {
          if (!this.render) throw new Error('renders were asked for, but this worker has no render page');
          const { render: r } = this.recipe;
          const reply = await this.render({
            preset: r.preset, engine: r.engine, lights: r.lights,
            strands: { points: base64(model.strands.positions()), offsets: base64(model.strands.offsets()) },
            ...(headName === 'mannequin' ? {} : { head: { positions: base64(mesh.positions), normals: base64(mesh.normals), indices: base64(mesh.indices) } }),
            // Each strand in the style's colour, painted and varied (the page gives the settings its root and tip).
            colour: session.colour,
            settings: { lights: LIGHT_PRESETS[r.lights], width: size, height: size, filter: r.filter, camera: view.camera },
          });
          const png = new PNG({ width: reply.width, height: reply.height });
          png.data = Buffer.from(reply.pixels, 'base64');
          files.push({ name: `render-${view.name}.png`, bytes: PNG.sync.write(png) });
          lap(`render-${view.name}`);
        }
      }
      for (const f of files) {
        await writeAtomically(join(folder, f.name), f.bytes);
        record.files.push({ name: f.name, bytes: f.bytes.length, sha256: createHash('sha256').update(f.bytes).digest('hex') });
      }
      lap('write');
    } catch (e) {
      if (!(e instanceof SampleError) && process.env.COIF_DEBUG === '1') process.stderr.write(`${(e as Error).stack}\n`);
      record.error = (e as Error).message || String(e);
      if (styled) record.transient = true;
    }
    await writeAtomically(join(folder, 'sample.json'), JSON.stringify(record) + '\n');
    return record;
  }

  /** The head named by a recipe entry ('mannequin' or a file relative to the recipe), prepared at `resolution`, read once per worker. */
  private async head(name: string, resolution: number): Promise<{ mesh: HeadMesh; prepared: PreparedHead; file?: string }> {
    const file = name === 'mannequin' ? undefined : resolve(dirname(this.recipeFile), name);
    let entry = this.heads.get(name);
    if (!entry) {
      entry = { mesh: await loadHead(file), prepared: new Map() };
      this.heads.set(name, entry);
    }
    let prepared = entry.prepared.get(resolution);
    if (!prepared) {
      prepared = prepareHead(entry.mesh, resolution);
      entry.prepared.set(resolution, prepared);
    }
    return { mesh: entry.mesh, prepared, file };
  }
}

const base64 = (a: Float32Array | Uint32Array) => Buffer.from(a.buffer, a.byteOffset, a.byteLength).toString('base64');
