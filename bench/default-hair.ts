/**
 * The default hair (DEFAULT_PARAMS, as `coif model` and `coif export` grow it)
 * on the mannequin and on the Lee Perry-Smith scan from ../shared, each head
 * loaded and fitted as the CLI does. The scan is left out, with a notice on
 * stderr, where ../shared is absent.
 */
import { existsSync } from 'node:fs';
import { prepareHead } from '../src/core/hair-model.ts';
import { growDrapedHair } from '../src/physics/grown-hair.ts';
import type { HeadMesh } from '../src/core/head-mesh.ts';
import { DEFAULT_PARAMS, type ModelParams } from '../src/core/params.ts';
import type { Strands } from '../src/core/strands.ts';
import { loadHead } from '../src/cli/load-head.ts';
import { LEE_PERRY_SMITH } from '../test/shared-assets.ts';

export interface DefaultHair {
  /** Short name for case names and files: "mannequin", "lee-perry-smith". */
  name: string;
  head: HeadMesh;
  strands: Strands;
}

/** `params`: changes to DEFAULT_PARAMS (settleSteps and faceClear 0: the paper's hair). */
export async function defaultHairs(params: Partial<ModelParams> = {}): Promise<DefaultHair[]> {
  const files: [string, string | undefined][] = [['mannequin', undefined]];
  if (existsSync(LEE_PERRY_SMITH)) files.push(['lee-perry-smith', LEE_PERRY_SMITH]);
  else console.warn(`notice: ${LEE_PERRY_SMITH} is absent; the Lee Perry-Smith head is left out`);
  const hairs: DefaultHair[] = [];
  for (const [name, file] of files) {
    const head = await loadHead(file);
    const { model } = growDrapedHair(prepareHead(head, DEFAULT_PARAMS.collisionResolution), { ...DEFAULT_PARAMS, ...params });
    hairs.push({ name, head, strands: model.strands });
  }
  return hairs;
}
