/**
 * Modeling parameters for fresh hair from the page's address (`?density=20`,
 * any parameter by name), checked like any other: a lighter start on a slow
 * machine, or for a test. Other query keys (such as `xr`) are left alone.
 */
import { PARAM_RANGES, ParamError, resolveParams, type ModelParams } from '../core/params.ts';

export function paramsFromAddress(search: string, base: ModelParams): { params: ModelParams; error?: string } {
  const given: Record<string, unknown> = {};
  for (const [key, value] of new URLSearchParams(search)) if (Object.hasOwn(PARAM_RANGES, key)) given[key] = value;
  if (Object.keys(given).length === 0) return { params: base };
  try {
    return { params: resolveParams(given, base) };
  } catch (e) {
    if (e instanceof ParamError) return { params: base, error: `in the address, ${e.message}` };
    throw e;
  }
}
