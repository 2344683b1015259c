import { describe, expect, it } from 'vitest';
import { parseStyleDocument, readStyleDocument, StyleError } from '../../src/style/read-style.ts';
import { STYLE_VERSION, writeStyleDocument } from '../../src/style/style-document.ts';
import { DEFAULT_PARAMS } from '../../src/core/params.ts';

const valid = () => ({
  format: 'coif-style', version: 1,
  head: { name: 'mannequin', vertices: 18000, triangles: 36000 },
  params: { ...DEFAULT_PARAMS },
  operations: [
    { tool: 'comb', params: { radius: 2 }, path: [[0, 1, 2, 0, 0, 1], [0, 0, 2, 0, 0, 2]], symmetry: true },
    { tool: 'braid', clusters: [{ regions: ['back left'] }, { regions: ['nape'] }, { spheres: [{ centre: [-3, 0, -9], radius: 2 }] }] },
    { tool: 'set', name: 'fringe', selection: { regions: ['fringe left', 'fringe right'] } },
    { tool: 'lock', selection: { set: 'fringe', invert: true } },
  ],
});

/** The error a change to a valid document gives. */
function errorOf(change: (d: ReturnType<typeof valid> & Record<string, unknown>) => void): StyleError {
  const d = valid() as ReturnType<typeof valid> & Record<string, unknown>;
  change(d);
  try {
    readStyleDocument(JSON.parse(JSON.stringify(d)));
  } catch (e) {
    expect(e).toBeInstanceOf(StyleError);
    return e as StyleError;
  }
  throw new Error('expected the document to be refused');
}

describe('reading style documents', () => {
  it('reads a valid document, fills defaults, normalises directions, and writes it back the same', () => {
    const doc = readStyleDocument(valid());
    const comb = doc.operations[0];
    expect(comb.tool).toBe('comb');
    if (comb.tool !== 'comb') return;
    expect(comb.params).toEqual({ radius: 2, strength: 0.8, falloff: 'smooth' });
    expect(comb.path[1].direction).toEqual([0, 0, 1]);
    const again = readStyleDocument(JSON.parse(writeStyleDocument(doc)));
    expect(again).toEqual(doc);
    // Read as version 1, written as the current version.
    expect(JSON.parse(writeStyleDocument(doc)).version).toBe(STYLE_VERSION);
  });

  it('reads the imported hair a version 3 document starts from, and refuses a bad one naming the field', () => {
    const base = { format: 'coif-style', version: 3, head: { name: 'mannequin', vertices: 10, triangles: 10 }, params: {}, operations: [] };
    const hair = { file: 'bangs.hair', units: 'mm', up: '+x', front: '-y', strands: 100, points: 1165, madeOn: 'head.ply' };
    expect(readStyleDocument({ ...base, hair }).hair).toEqual(hair);
    expect(() => readStyleDocument({ ...base, hair: { ...hair, units: 'inch' } })).toThrow('hair.units: must be "auto", "cm", "m" or "mm" (got "inch")');
    expect(() => readStyleDocument({ ...base, hair: { ...hair, strands: 0 } })).toThrow(/^hair\.strands: /);
    expect(() => readStyleDocument({ ...base, hair: { ...hair, front: '+x' } })).toThrow('hair.front: up +x and front +x lie along one axis');
    expect(() => readStyleDocument({ ...base, hair: { ...hair, colour: 1 } })).toThrow(/^hair\.colour: unknown field/);
  });

  it('names the JSON path of the first bad field and why', () => {
    const cases: [(d: ReturnType<typeof valid> & Record<string, unknown>) => void, string, RegExp][] = [
      [(d) => { (d.operations[0].params as Record<string, unknown>).radius = 'big'; }, 'operations[0].params.radius', /must be a number \(got "big"\)/],
      [(d) => { (d.operations[0].params as Record<string, unknown>).radius = 500; }, 'operations[0].params.radius', /between 0.1 and 100/],
      [(d) => { (d.operations[0].params as Record<string, unknown>).bristles = 3; }, 'operations[0].params.bristles', /unknown field/],
      [(d) => { (d.operations[0].path as unknown[])[1] = [0, 0, 0, 0, 0, 0]; }, 'operations[0].path[1]', /direction .* must not be zero/],
      [(d) => { (d.operations[0].path as unknown[])[0] = [0, 1, 2]; }, 'operations[0].path[0]', /must hold 6 entries/],
      [(d) => { (d.operations[1] as Record<string, unknown>).clusters = [{}, {}]; }, 'operations[1].clusters', /must hold 3 entries/],
      [(d) => { (d.operations[1].clusters as Record<string, unknown>[])[0] = { regions: ['fringe middle'] }; }, 'operations[1].clusters[0].regions[0]', /unknown region "fringe middle"/],
      [(d) => { (d.operations[3] as Record<string, unknown>).locked = 'yes'; }, 'operations[3].locked', /true or false/],
      [(d) => { d.operations[2] = { tool: 'perm' } as never; }, 'operations[2].tool', /unknown tool "perm" \(tools: comb, scissors/],
      [(d) => { (d.params as Record<string, unknown>).density = -4; }, 'params.density', /density must be between 1 and 1000/],
      [(d) => { d.head = { name: 'x' } as never; }, 'head.vertices', /must be a number/],
      [(d) => { d.format = 'blender'; }, 'format', /not a Coif style document/],
      [(d) => { Reflect.set(d.params, 'toString', 1); }, 'params.toString', /unknown parameter "toString"/],
      [(d) => { (d.params as Record<string, unknown>).length = '24'; }, 'params.length', /must be a number \(got "24"\)/],
      [(d) => { d.extra = 1; }, 'extra', /unknown field/],
    ];
    for (const [change, path, reason] of cases) {
      const e = errorOf(change);
      expect(e.path).toBe(path);
      expect(e.message).toMatch(reason);
      expect(e.message.startsWith(path + ': ')).toBe(true);
    }
  });

  it('names a deeply nested value in a typed field by its size, with a StyleError rather than a RangeError', () => {
    let deep: unknown = [];
    for (let i = 0; i < 100_000; i++) deep = [deep];
    // Read as it is (errorOf's JSON round trip would overflow the stack itself).
    const read = (name: unknown) => () => readStyleDocument({ ...valid(), head: { ...valid().head, name } });
    expect(read(deep)).toThrow(new StyleError('head.name', 'must be a name of 1 to 200 characters (got a list of 1 entry)'));
    expect(read({ a: deep })).toThrow(new StyleError('head.name', 'must be a name of 1 to 200 characters (got an object)'));
  });

  it('refuses a newer version with a clear message, and text that is not JSON', () => {
    const e = errorOf((d) => { d.version = STYLE_VERSION + 1; });
    expect(e.message).toBe(`version: this document is version ${STYLE_VERSION + 1}, newer than this Coif reads (up to ${STYLE_VERSION}); update Coif to open it`);
    expect(() => parseStyleDocument('{"format": "coif-style",', 'broken.coif.json')).toThrow(/broken.coif.json: not valid JSON/);
    expect(() => parseStyleDocument('{"format": "coif-style", "version": 1, "head": 3}', 'h.coif.json')).toThrow(/^head: must be an object \(got 3\) \(in h.coif.json\)$/);
  });
});
