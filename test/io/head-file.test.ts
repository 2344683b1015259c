import { readFileSync } from 'node:fs';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { describe, expect, it } from 'vitest';
import { createMannequin } from '../../src/core/mannequin.ts';
import { measureLandmarks } from '../../src/core/head-frame.ts';
import { HeadFileError, parseHeadFile } from '../../src/io/head-file.ts';
import { hasShared, LEE_PERRY_SMITH } from '../shared-assets.ts';

const reference = measureLandmarks(createMannequin().positions);

/** An OBJ of the mannequin itself, scaled to metres and shifted: loading must undo both. */
function mannequinObj(scale: number, shift: number[]): string {
  const m = createMannequin();
  const lines: string[] = [];
  for (let i = 0; i < m.positions.length; i += 3) lines.push(`v ${m.positions[i] * scale + shift[0]} ${m.positions[i + 1] * scale + shift[1]} ${m.positions[i + 2] * scale + shift[2]}`);
  for (let t = 0; t < m.indices.length; t += 3) lines.push(`f ${m.indices[t] + 1} ${m.indices[t + 1] + 1} ${m.indices[t + 2] + 1}`);
  return lines.join('\n');
}

async function reason(name: string, data: Uint8Array | string): Promise<string> {
  try {
    await parseHeadFile(name, typeof data === 'string' ? new TextEncoder().encode(data) : data, reference);
  } catch (e) {
    expect(e).toBeInstanceOf(HeadFileError);
    expect((e as Error).message.startsWith(`${name}: `)).toBe(true);
    return (e as HeadFileError).reason;
  }
  throw new Error('expected the file to be refused');
}

describe('head files', () => {
  it('loads an OBJ in other units and places it in the head frame', async () => {
    const m = createMannequin();
    const head = await parseHeadFile('bust.obj', new TextEncoder().encode(mannequinObj(0.01, [0.3, 1.5, -0.2])), reference);
    expect(head.indices.length).toBe(m.indices.length);
    // Same landmarks as the mannequin: the fit recovered scale and offset.
    const l = measureLandmarks(head.positions);
    expect(l.top).toBeCloseTo(reference.top, 2);
    expect(l.scaleLength).toBeCloseTo(reference.scaleLength, 2);
    expect(l.centreX).toBeCloseTo(reference.centreX, 2);
    expect(l.centreZ).toBeCloseTo(reference.centreZ, 2);
    for (let i = 0; i < head.normals.length; i += 3) expect(Math.hypot(head.normals[i], head.normals[i + 1], head.normals[i + 2])).toBeCloseTo(1, 4);
  });

  it.skipIf(!hasShared)('loads the lee-perry-smith GLB as one welded mesh', async () => {
    const head = await parseHeadFile('LeePerrySmith.glb', readFileSync(LEE_PERRY_SMITH), reference);
    expect(head.indices.length / 3).toBe(17_684);
    // UV seams are welded: fewer vertices than the file's 9,279 split ones.
    expect(head.positions.length / 3).toBeLessThan(9_279);
  });

  it('refuses an empty file', async () => {
    expect(await reason('head.glb', new Uint8Array(0))).toBe('the file is empty');
  });

  it('refuses an unknown format', async () => {
    expect(await reason('head.stl', 'solid x')).toMatch(/unsupported format "\.stl"/);
  });

  it('refuses a file that is not a mesh', async () => {
    expect(await reason('notes.obj', 'just some text\nwith no vertices')).toBe('it contains no triangle mesh');
    expect(await reason('tiny.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3')).toMatch(/only 1 triangles/);
  });

  it('refuses a broken GLB or glTF', async () => {
    expect(await reason('broken.glb', 'glTF\u0002\u0000\u0000\u0000garbage')).toMatch(/^not a readable GLB file/);
    expect(await reason('broken.gltf', '{"asset": {"version": "2.0"}, "meshes": [')).toMatch(/^not a readable GLTF file/);
  });

  it('never fetches a URL a glTF names: it is refused, naming the URL, and no request is made', async () => {
    let requests = 0;
    const server = createServer((_, res) => { requests++; res.end('x'); });
    await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
    try {
      const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/head.bin`;
      const gltf = { asset: { version: '2.0' }, buffers: [{ byteLength: 36, uri: url }], bufferViews: [{ buffer: 0, byteLength: 36 }], accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3' }], meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }], nodes: [{ mesh: 0 }], scenes: [{ nodes: [0] }], scene: 0 };
      expect(await reason('outside.gltf', JSON.stringify(gltf))).toContain(`it names an outside file "${url}"`);
      expect(requests).toBe(0);
    } finally {
      server.close();
    }
  });

  it('refuses coordinates that are not numbers', async () => {
    const obj = mannequinObj(1, [0, 0, 0]).replace(/^v [^\n]*/m, 'v nan 0 0');
    expect(await reason('nan.obj', obj)).toMatch(/not a finite number/);
  });
});
