import { describe, expect, it } from 'vitest';
import { withReferences, writeStyleDocument, type ReferenceImage, type StyleDocument } from '../../src/style/style-document.ts';
import { checkReferences, parseStyleDocument, readStyleDocument, StyleError } from '../../src/style/read-style.ts';
import { resolveParams } from '../../src/core/params.ts';
import { defaultToolParams } from '../../src/tools/tool-params.ts';

const REFS: ReferenceImage[] = [
  { view: 'front', file: 'client front.jpg', opacity: 0.6, scale: 31.5, offset: [0.5, -2], visible: true },
  { view: 'back', file: 'back.webp', opacity: 1, scale: 28, offset: [-1, 3.25], visible: false },
];
const doc: StyleDocument = {
  head: { name: 'mannequin', vertices: 1200, triangles: 2400 }, params: resolveParams({}),
  operations: [{ tool: 'comb', params: defaultToolParams('comb'), path: [{ position: [5, 12, 4], direction: [0, 0, 1] }], symmetry: false }],
};
const json = () => JSON.parse(writeStyleDocument({ ...doc, references: REFS })) as Record<string, unknown> & { references: Record<string, unknown>[] };
const pathOf = (v: unknown) => { try { readStyleDocument(v); } catch (e) { if (e instanceof StyleError) return `${e.path}: ${e.reason}`; throw e; } return 'no error'; };

describe('reference images in the style document', () => {
  it('are written after everything else and read back as they were', () => {
    const text = writeStyleDocument({ ...doc, references: REFS });
    expect(parseStyleDocument(text, 'a.coif.json').references).toEqual(REFS);
    // The app adds them to the editor's text: the same bytes as the document written with them.
    expect(withReferences(writeStyleDocument(doc), REFS)).toBe(text);
    expect(withReferences(writeStyleDocument(doc), [])).toBe(writeStyleDocument(doc));
    expect(Object.keys(JSON.parse(text)).at(-1)).toBe('references');
  });

  it('are optional: a document without them has none, and an empty list is not written', () => {
    expect(readStyleDocument(JSON.parse(writeStyleDocument(doc)))).not.toHaveProperty('references');
    expect(writeStyleDocument({ ...doc, references: [] })).toBe(writeStyleDocument(doc));
    const o = json();
    delete o.references[0].visible;
    expect(readStyleDocument(o).references?.[0].visible).toBe(true);
  });

  it('refuses a bad entry by its JSON path', () => {
    const bad = (change: (o: ReturnType<typeof json>) => void) => { const o = json(); change(o); return pathOf(o); };
    expect(bad((o) => { o.references[1].view = 'top'; })).toMatch(/^references\[1\]\.view: must be one of front, side, back/);
    expect(bad((o) => { o.references[1].view = 'front'; })).toMatch(/^references\[1\]\.view: the front view has a reference image already/);
    expect(bad((o) => { o.references[0].opacity = 1.5; })).toMatch(/^references\[0\]\.opacity: must be between 0 and 1/);
    expect(bad((o) => { o.references[0].scale = 0; })).toMatch(/^references\[0\]\.scale: must be between/);
    expect(bad((o) => { o.references[1].offset = [1, 'up']; })).toMatch(/^references\[1\]\.offset\[1\]: must be a number/);
    expect(bad((o) => { o.references[1].offset = [1]; })).toMatch(/^references\[1\]\.offset: must hold 2 entries/);
    expect(bad((o) => { o.references[0].file = ''; })).toMatch(/^references\[0\]\.file: must be a name/);
    expect(bad((o) => { o.references[0].visible = 'yes'; })).toMatch(/^references\[0\]\.visible: must be true or false/);
    expect(bad((o) => { o.references[0].bytes = 'AAAA'; })).toMatch(/^references\[0\]\.bytes: unknown field/);
    expect(bad((o) => { (o as Record<string, unknown>).references = { view: 'front' }; })).toMatch(/^references: must be a list/);
    expect(bad((o) => { o.references.push({ ...o.references[0], view: 'side' }, { ...o.references[0], view: 'side' }); })).toMatch(/^references: must hold 0 to 3 entries/);
  });

  it('made in code are checked as a document’s are, and copied', () => {
    const copy = checkReferences(REFS);
    expect(copy).toEqual(REFS);
    copy[0].offset[0] = 9;
    expect(REFS[0].offset[0]).toBe(0.5);
    expect(() => checkReferences([{ ...REFS[0], opacity: -0.1 }])).toThrow('references[0].opacity');
  });
});
