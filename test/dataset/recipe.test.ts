import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseRecipe, readRecipe, RecipeError } from '../../src/dataset/recipe.ts';
import { drawValue } from '../../src/dataset/draw.ts';
import { sampleParams, sampleSeed, sampleViews } from '../../src/dataset/sample-style.ts';
import { createRandom } from '../../src/core/random.ts';

const base = { format: 'coif-recipe', version: 1 };

function refusal(recipe: unknown): string {
  try {
    readRecipe(recipe);
  } catch (e) {
    expect(e).toBeInstanceOf(RecipeError);
    return (e as Error).message;
  }
  throw new Error('the recipe was accepted');
}

describe('dataset recipes', () => {
  it('reads the example recipe', () => {
    const r = parseRecipe(readFileSync('examples/hairstyles.coif-recipe.json', 'utf8'), 'hairstyles.coif-recipe.json');
    expect(r.views.map((v) => v.name)).toEqual(['front', 'side']);
    expect(r.operations.length).toBeGreaterThan(5);
    expect(r.outputs).toContain('orientation');
  });

  it('refuses bad recipes, naming the field by its JSON path', () => {
    expect(refusal({ ...base, format: 'coif-style' })).toMatch(/^format: must be "coif-recipe"/);
    expect(refusal({ ...base, version: 2 })).toMatch(/^version: must be 1/);
    expect(refusal({ ...base, params: { length: [30, 10] } })).toMatch(/^params\.length: a range must go from low to high/);
    expect(refusal({ ...base, params: { density: [1, 5000] } })).toMatch(/^params\.density\[1\]: must be between 1 and 1000/);
    expect(refusal({ ...base, params: { wispSize: 2.5 } })).toMatch(/^params\.wispSize: must be a whole number/);
    expect(refusal({ ...base, params: { seed: 3 } })).toMatch(/^params\.seed: is drawn per sample/);
    expect(refusal({ ...base, params: { hairyness: 3 } })).toMatch(/^params\.hairyness: unknown parameter/);
    expect(refusal({ ...base, operations: [{ op: 'perm' }] })).toMatch(/^operations\[0\]\.op: must be one of cut, fringe/);
    expect(refusal({ ...base, operations: [{ op: 'cut', height: [-10, -5] }, { op: 'curls', params: { shape: { choice: ['helix', 'zigzag'] } } }] }))
      .toMatch(/^operations\[1\]\.params\.shape\.choice\[1\]: must be one of helix, wave, ringlet/);
    expect(refusal({ ...base, operations: [{ op: 'cut' }] })).toMatch(/^operations\[0\]\.height: must be a number, a range/);
    expect(refusal({ ...base, operations: [{ op: 'cut', height: -5, odds: 2 }] })).toMatch(/^operations\[0\]\.odds: must be between 0 and 1/);
    expect(refusal({ ...base, operations: [{ op: 'puff', regions: ['scalp'] }] })).toMatch(/^operations\[0\]\.regions\[0\]: unknown region/);
    expect(refusal({ ...base, modifiers: [{ kind: 'frizz', params: { amount: 7 } }] })).toMatch(/^modifiers\[0\]\.params\.amount: must be between 0 and 2/);
    expect(refusal({ ...base, views: [{ name: 'Front View' }] })).toMatch(/^views\[0\]\.name: must be 1 to 32 lower-case/);
    expect(refusal({ ...base, views: [{ name: 'a' }, { name: 'a' }] })).toMatch(/^views\[1\]\.name: "a" names two views/);
    expect(refusal({ ...base, views: [], outputs: ['render'] })).toMatch(/^views: must hold a view for the outputs render/);
    expect(refusal({ ...base, outputs: ['pdf'] })).toMatch(/^outputs\[0\]: must be one of style, data/);
    expect(refusal({ ...base, render: { filter: 3 } })).toMatch(/^render\.filter: must be 1, 2 or 4/);
    expect(refusal({ ...base, render: { preset: 'draft' } })).toMatch(/^render\.preset: must be final or interactive/);
    expect(refusal({ ...base, heads: [{ head: 'a.glb', weight: 0 }] })).toMatch(/^heads: the weights must not all be 0/);
    expect(refusal({ ...base, colour: { melanin: { choice: [0.2], weights: [0] } } })).toMatch(/^colour\.melanin\.weights: must not all be 0/);
    expect(refusal({ ...base, extra: 1 })).toMatch(/^extra: unknown field/);
    expect(() => parseRecipe('{"format": "coif-recipe",', 'r.json')).toThrow(/r\.json: not valid JSON/);
  });

  it('draws each kind of value within its bounds, and a sample from its seed and index alone', () => {
    const random = createRandom(7);
    for (let k = 0; k < 200; k++) {
      const u = drawValue<number>({ uniform: [2, 5], integer: false }, random);
      expect(u).toBeGreaterThanOrEqual(2);
      expect(u).toBeLessThanOrEqual(5);
      const n = drawValue<number>({ uniform: [2, 5], integer: true }, random);
      expect(Number.isInteger(n) && n >= 2 && n <= 5).toBe(true);
      expect(['a', 'c']).toContain(drawValue({ choice: ['a', 'b', 'c'], weights: [1, 0, 2] }, random));
    }
    const recipe = readRecipe({ ...base, seed: 9, params: { length: [10, 40], wispSize: [8, 64] }, views: [{ name: 'front', azimuth: [-20, 20] }] });
    const other = readRecipe({ ...base, seed: 10, params: { length: [10, 40], wispSize: [8, 64] }, views: [{ name: 'front', azimuth: [-20, 20] }] });
    expect(sampleParams(recipe, 5)).toEqual(sampleParams(recipe, 5));
    expect(sampleParams(recipe, 5).seed).toBe(sampleSeed(recipe, 5));
    expect(sampleParams(recipe, 5)).not.toEqual(sampleParams(recipe, 6));
    expect(sampleParams(recipe, 5)).not.toEqual(sampleParams(other, 5));
    // Views draw from their own stream: adding a parameter draw leaves them as they were.
    const more = readRecipe({ ...base, seed: 9, params: { length: [10, 40], wispSize: [8, 64], stiffness: [1000, 9000] }, views: [{ name: 'front', azimuth: [-20, 20] }] });
    expect(sampleViews(more, 5)).toEqual(sampleViews(recipe, 5));
    const lengths = Array.from({ length: 64 }, (_, i) => sampleParams(recipe, i).length);
    expect(Math.min(...lengths)).toBeGreaterThanOrEqual(10);
    expect(Math.max(...lengths)).toBeLessThanOrEqual(40);
    expect(new Set(lengths).size).toBeGreaterThan(50);
  });
});
