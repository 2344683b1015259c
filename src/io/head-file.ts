/**
 * Heads in: glTF/GLB and OBJ files parsed with three's loaders, merged into one
 * welded triangle mesh and normalised to the head frame. Every failure is a
 * HeadFileError naming the file and the reason; nothing is half-loaded.
 */
import { BufferAttribute, BufferGeometry, LoadingManager, Mesh, type Object3D } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import type { HeadMesh } from '../core/head-mesh.ts';
import { computeVertexNormals, meshBounds } from '../core/head-mesh.ts';
import { fitToFrame, measureLandmarks, moveToFrame, type HeadLandmarks } from '../core/head-frame.ts';
import { COIF_AXES, toCoifAxes, type Axes } from '../core/axes.ts';

export class HeadFileError extends Error {
  constructor(readonly file: string, readonly reason: string) {
    super(`${file}: ${reason}`);
    this.name = 'HeadFileError';
  }
}

/** Fewest and most triangles a head may have. */
const MIN_TRIANGLES = 100;
const MAX_TRIANGLES = 4_000_000;
/** The largest head file read: MAX_TRIANGLES unwelded, with normals and texture coordinates, take about 400 MB. */
export const MAX_HEAD_FILE_BYTES = 512 << 20;
/** Top of head to chin, cm: the scale of a head that comes without shoulders. */
const HEAD_LENGTH = 23.5;

export const HEAD_FILE_EXTENSIONS = ['.glb', '.gltf', '.obj', '.ply'] as const;

/**
 * Parses a head file and fits it to the frame of `reference` (the mannequin's
 * landmarks). `fileName` picks the format by its extension and names the file in errors.
 */
export async function parseHeadFile(fileName: string, data: ArrayBuffer | Uint8Array, reference: HeadLandmarks): Promise<HeadMesh> {
  return (await readHeadFile(fileName, data, reference)).head;
}

/**
 * parseHeadFile, and the fit it made: `toFrame` moves points in the file's
 * coordinates (strands made on this head) the way the head was moved into the head frame.
 */
export async function readHeadFile(fileName: string, data: ArrayBuffer | Uint8Array, reference: HeadLandmarks, axes: Axes = COIF_AXES): Promise<{ head: HeadMesh; toFrame(points: Float32Array): void }> {
  const bytes = data instanceof Uint8Array ? data : new Uint8Array(data);
  if (bytes.byteLength === 0) throw new HeadFileError(fileName, 'the file is empty');
  const ext = fileName.slice(fileName.lastIndexOf('.')).toLowerCase();
  let root: Object3D;
  try {
    if (ext === '.glb' || ext === '.gltf') {
      checkGltfSize(fileName, bytes, ext);
      root = await parseGltf(bytes);
    }
    else if (ext === '.obj') root = new OBJLoader().parse(new TextDecoder().decode(bytes));
    else if (ext === '.ply') root = new Mesh(new PLYLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer));
    else throw new HeadFileError(fileName, `unsupported format "${ext}" (expected ${HEAD_FILE_EXTENSIONS.join(', ')})`);
  } catch (e) {
    if (e instanceof HeadFileError) throw e;
    throw new HeadFileError(fileName, `not a readable ${ext.slice(1).toUpperCase()} file (${(e as Error)?.message ?? e})`);
  }
  const { positions, indices } = collectTriangles(fileName, root);
  const head: HeadMesh = { name: fileName.replace(/^.*[\\/]/, ''), positions, indices, normals: new Float32Array(0) };
  let from: HeadLandmarks, scale: number;
  try {
    // A head in another frame is turned into Coif's before it is measured (the points fitted with it are turned the same way).
    toCoifAxes(positions, axes);
    from = measureLandmarks(positions);
    ({ scale } = fitToFrame(positions, from, reference, HEAD_LENGTH));
  } catch (e) {
    throw new HeadFileError(fileName, (e as Error).message);
  }
  head.normals = computeVertexNormals(positions, indices);
  return { head, toFrame: (points) => moveToFrame(points, from, reference, scale) };
}

/** Most nodes, and meshes' primitives placed by them, a glTF head may have: a scan has a handful; three's loader makes an object of each. */
const MAX_GLTF_OBJECTS = 10_000;

const tooManyTriangles = (fileName: string) => new HeadFileError(fileName, `its meshes' instances hold more than ${MAX_TRIANGLES} triangles, the most a head may have`);

interface GltfJson {
  nodes?: { mesh?: unknown }[];
  meshes?: { primitives?: { mode?: unknown; indices?: unknown; attributes?: { POSITION?: unknown } }[] }[];
  accessors?: { count?: unknown }[];
}

/**
 * The nodes, mesh instances and their triangles counted from a glTF's JSON
 * before three's loader builds anything: it makes an object per node and per
 * primitive a node places, so a small file of many instances would cost
 * gigabytes. Every node counts as placed (the loader keeps a node under one
 * parent, so no node is placed twice). JSON that is not a glTF is left to the loader to refuse.
 */
function checkGltfSize(fileName: string, bytes: Uint8Array, ext: string): void {
  let json: GltfJson;
  try {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    // A GLB: a 12-byte header, then the JSON chunk's length, its type and the JSON.
    const text = ext === '.glb' ? (bytes.length >= 20 && view.getUint32(16, true) === 0x4e4f534a ? bytes.subarray(20, 20 + view.getUint32(12, true)) : new Uint8Array(0)) : bytes;
    json = JSON.parse(new TextDecoder().decode(text)) as GltfJson;
  } catch {
    return;
  }
  const list = <T>(a: T[] | undefined): T[] => (Array.isArray(a) ? a : []);
  const nodes = list(json?.nodes), accessors = list(json?.accessors);
  if (nodes.length > MAX_GLTF_OBJECTS) throw new HeadFileError(fileName, `it has ${nodes.length} nodes; a head may have at most ${MAX_GLTF_OBJECTS}`);
  const count = (i: unknown) => (typeof i === 'number' && typeof accessors[i]?.count === 'number' ? (accessors[i].count as number) : 0);
  const meshes = list(json.meshes).map((m) => {
    const primitives = list(m?.primitives);
    const triangles = primitives.reduce((n, p) => n + ((p?.mode ?? 4) === 4 ? count(p?.indices ?? p?.attributes?.POSITION) / 3 : 0), 0);
    return { parts: primitives.length, triangles };
  });
  let parts = 0, triangles = 0;
  for (const n of nodes) {
    const m = typeof n?.mesh === 'number' ? meshes[n.mesh] : undefined;
    if (!m) continue;
    parts += m.parts;
    triangles += m.triangles;
    if (parts > MAX_GLTF_OBJECTS) throw new HeadFileError(fileName, `its nodes place ${parts} mesh primitives or more; a head may have at most ${MAX_GLTF_OBJECTS}`);
    if (triangles > MAX_TRIANGLES) throw tooManyTriangles(fileName);
  }
}

function parseGltf(bytes: Uint8Array): Promise<Object3D> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  // A head is its file's bytes alone: a buffer or image named by URL would be fetched from wherever the file says.
  const manager = new LoadingManager().setURLModifier((url) => {
    if (/^(data|blob):/.test(url)) return url;
    throw new Error(`it names an outside file "${url.slice(0, 100)}"; a head's buffers and images must be inside it (GLB, or data: URIs)`);
  });
  return new Promise((resolve, reject) => {
    new GLTFLoader(manager).parse(buffer, '', (gltf) => resolve(gltf.scene), (err) => reject(err));
  });
}

/** All triangle meshes under `root`, in world space, merged and welded. */
function collectTriangles(fileName: string, root: Object3D): { positions: Float32Array; indices: Uint32Array } {
  // The meshes first, counted as they are found: a glTF may instance one mesh many times, and each
  // instance is expanded into triangles of its own only once all of them are known to fit the cap.
  const meshes: Mesh[] = [];
  let count = 0;
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    if (!(o instanceof Mesh) || !o.geometry?.attributes?.position) return;
    const mode = (o as Mesh & { drawMode?: number }).drawMode;
    if (mode !== undefined && mode !== 0) return;
    count += (o.geometry.index ?? o.geometry.attributes.position).count;
    if (count / 3 > MAX_TRIANGLES) throw tooManyTriangles(fileName);
    meshes.push(o);
  });
  if (count === 0) throw new HeadFileError(fileName, 'it contains no triangle mesh');
  if (count / 3 < MIN_TRIANGLES) throw new HeadFileError(fileName, `it has only ${Math.floor(count / 3)} triangles; a head needs at least ${MIN_TRIANGLES}`);
  const parts = meshes.map((o) => {
    const g = new BufferGeometry();
    g.setAttribute('position', o.geometry.attributes.position.clone());
    if (o.geometry.index) g.setIndex(o.geometry.index.clone());
    g.applyMatrix4(o.matrixWorld);
    return g.index ? g.toNonIndexed() : g;
  });
  const soup = new Float32Array(count * 3);
  let o = 0;
  for (const g of parts) {
    const a = g.attributes.position;
    for (let i = 0; i < a.count; i++) { soup[o++] = a.getX(i); soup[o++] = a.getY(i); soup[o++] = a.getZ(i); }
  }
  for (let i = 0; i < soup.length; i++) {
    if (!Number.isFinite(soup[i])) throw new HeadFileError(fileName, `vertex ${Math.floor(i / 3)} has a coordinate that is not a finite number`);
  }
  const b = meshBounds(soup);
  const size = Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
  if (!(size > 0)) throw new HeadFileError(fileName, 'all its vertices are at one point');
  // Weld coincident vertices (UV seams, split normals) so the surface is one connected shell.
  const soupGeometry = new BufferGeometry();
  soupGeometry.setAttribute('position', new BufferAttribute(soup, 3));
  const welded = mergeVertices(soupGeometry, size * 1e-6);
  const positions = Float32Array.from(welded.attributes.position.array as ArrayLike<number>);
  const index = welded.index!.array;
  // Drop triangles that welding collapsed.
  const kept: number[] = [];
  for (let t = 0; t < index.length; t += 3) {
    const i0 = index[t], i1 = index[t + 1], i2 = index[t + 2];
    if (i0 !== i1 && i1 !== i2 && i0 !== i2) kept.push(i0, i1, i2);
  }
  return { positions, indices: Uint32Array.from(kept) };
}
