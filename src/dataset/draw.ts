/** Drawing a recipe's values from a seeded stream. */
import type { Random } from '../core/random.ts';
import type { Draw } from './recipe.ts';

/** Drawn decimals are kept to 4 places, so documents read well and a value reads back as written. */
const round4 = (x: number) => Math.round(x * 1e4) / 1e4;

/** One value of `d`; a draw always takes exactly one number from the stream, so values drawn after it never shift. */
export function drawValue<T extends number | string>(d: Draw<T>, random: Random): T {
  const u = random();
  if ('fixed' in d) return d.fixed;
  if ('uniform' in d) {
    const [lo, hi] = d.uniform;
    return (d.integer ? lo + Math.min(hi - lo, Math.floor(u * (hi - lo + 1))) : Math.min(hi, Math.max(lo, round4(lo + u * (hi - lo))))) as T;
  }
  const total = d.weights.reduce((a, b) => a + b, 0);
  let pick = u * total;
  for (let i = 0; i < d.choice.length; i++) {
    pick -= d.weights[i];
    if (pick < 0 && d.weights[i] > 0) return d.choice[i];
  }
  // Rounding left the pick at the end: the last choice with weight.
  for (let i = d.choice.length - 1; ; i--) if (d.weights[i] > 0) return d.choice[i];
}

/** Every draw of a table, in the table's key order. */
export function drawAll(draws: Record<string, Draw<number | string>>, random: Random): Record<string, number | string> {
  const out: Record<string, number | string> = {};
  for (const [k, d] of Object.entries(draws)) out[k] = drawValue(d, random);
  return out;
}
