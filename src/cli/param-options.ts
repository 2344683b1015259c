/**
 * Modeling parameters given as command-line options, refused with messages
 * that name the option the user typed (`--wisp-size`, `--hairs`), never the
 * parameter behind it.
 */
import { describeRange, PARAM_RANGES, ParamError, resolveParams, type ModelParams } from '../core/params.ts';
import type { ImportedHairReference } from '../style/style-document.ts';
import { UsageError } from './usage-error.ts';

const option = (name: string) => `--${name.replace(/[A-Z]/g, (c) => '-' + c.toLowerCase())}`;

/** `values` (by parameter name, as typed: `{ wispSize: '8' }` for `--wisp-size 8`) over `base`. */
export function paramsFromOptions(values: Partial<Record<keyof ModelParams, string>>, base: Readonly<ModelParams>): ModelParams {
  try {
    return resolveParams(values, base);
  } catch (e) {
    if (!(e instanceof ParamError)) throw e;
    const name = e.param as keyof ModelParams;
    throw new UsageError(`${option(name)} must be ${describeRange(name)} (got "${values[name]}")`);
  }
}

/** The strand count `--hairs` gives, checked to be a whole number; its range depends on the head (densityForHairs). */
export function parseHairs(v: string | undefined): number | undefined {
  if (v === undefined) return undefined;
  const n = Number(v);
  if (v.trim() === '' || !Number.isInteger(n) || n < 1) throw new UsageError(`--hairs must be a whole number of strands (got "${v}")`);
  return n;
}

/**
 * The density (pores/cm²) that grows about `hairs` strands on `areaCm2` of hair
 * area, refusing a count that the density's range cannot grow there.
 */
export function densityForHairs(hairs: number, areaCm2: number): number {
  const { min, max, unit } = PARAM_RANGES.density;
  const fewest = Math.ceil(min * areaCm2), most = Math.floor(max * areaCm2);
  if (hairs < fewest || hairs > most) {
    const n = (x: number) => x.toLocaleString('en');
    throw new UsageError(`--hairs must be between ${n(fewest)} and ${n(most)} strands on this head (${areaCm2.toFixed(1)} cm² of hair area at ${min} to ${max} ${unit}) (got ${n(hairs)})`);
  }
  return hairs / areaCm2;
}

/** Refuses `--hairs` for a style on imported strands (`hair`): they are the file's, never regrown. */
export function refuseHairsOnImported(hair: ImportedHairReference | undefined): void {
  if (hair) throw new UsageError(`--hairs: the style starts from the ${hair.strands} strands imported from ${hair.file}, which are not regrown`);
}
