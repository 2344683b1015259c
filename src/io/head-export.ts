/**
 * The head mesh out beside the hair: OBJ (v, vn and f lines) or binary glTF
 * (one mesh, one primitive of POSITION, NORMAL and indices). Written here
 * rather than with three's GLTFExporter, which needs the DOM's FileReader
 * and so does not run in Node, where `coif export` does.
 */
import type { HeadMesh } from '../core/head-mesh.ts';
import { floatText as num } from './float-text.ts';

export function writeHeadObj(head: HeadMesh): Uint8Array {
  const p = head.positions, n = head.normals, idx = head.indices;
  const out: string[] = [`# ${head.name}: ${p.length / 3} vertices, ${idx.length / 3} triangles (Coif)`, `o ${head.name.replace(/\s+/g, '_') || 'head'}`];
  for (let i = 0; i < p.length; i += 3) out.push(`v ${num(p[i])} ${num(p[i + 1])} ${num(p[i + 2])}`);
  for (let i = 0; i < n.length; i += 3) out.push(`vn ${num(n[i])} ${num(n[i + 1])} ${num(n[i + 2])}`);
  for (let i = 0; i < idx.length; i += 3) {
    const a = idx[i] + 1, b = idx[i + 1] + 1, c = idx[i + 2] + 1;
    out.push(`f ${a}//${a} ${b}//${b} ${c}//${c}`);
  }
  return new TextEncoder().encode(out.join('\n') + '\n');
}

export function writeHeadGlb(head: HeadMesh, metersPerUnit: number): Uint8Array {
  const p = head.positions, count = p.length / 3;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) { lo[i % 3] = Math.min(lo[i % 3], p[i]); hi[i % 3] = Math.max(hi[i % 3], p[i]); }
  const posBytes = p.byteLength, norBytes = head.normals.byteLength, idxBytes = head.indices.byteLength;
  const bin = new Uint8Array(posBytes + norBytes + idxBytes);
  bin.set(new Uint8Array(p.buffer, p.byteOffset, posBytes), 0);
  bin.set(new Uint8Array(head.normals.buffer, head.normals.byteOffset, norBytes), posBytes);
  bin.set(new Uint8Array(head.indices.buffer, head.indices.byteOffset, idxBytes), posBytes + norBytes);
  // glTF is in metres: the node scales the file's units to them, so the numbers stay those of the hair files beside it.
  const json = {
    asset: { version: '2.0', generator: 'Coif' }, scene: 0, scenes: [{ nodes: [0] }],
    nodes: [{ name: head.name, mesh: 0, ...(metersPerUnit !== 1 ? { scale: [metersPerUnit, metersPerUnit, metersPerUnit] } : {}) }],
    meshes: [{ name: head.name, primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2 }] }],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: posBytes, target: 34962 },
      { buffer: 0, byteOffset: posBytes, byteLength: norBytes, target: 34962 },
      { buffer: 0, byteOffset: posBytes + norBytes, byteLength: idxBytes, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count, type: 'VEC3', min: lo, max: hi },
      { bufferView: 1, componentType: 5126, count, type: 'VEC3' },
      { bufferView: 2, componentType: 5125, count: head.indices.length, type: 'SCALAR' },
    ],
  };
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLen = (text.length + 3) & ~3, binLen = (bin.length + 3) & ~3;
  const out = new Uint8Array(12 + 8 + jsonLen + 8 + binLen);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // "glTF"
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLen, true);
  view.setUint32(16, 0x4e4f534a, true); // "JSON"
  out.fill(0x20, 20, 20 + jsonLen);
  out.set(text, 20);
  view.setUint32(20 + jsonLen, binLen, true);
  view.setUint32(24 + jsonLen, 0x004e4942, true); // "BIN\0"
  out.set(bin, 28 + jsonLen);
  return out;
}
