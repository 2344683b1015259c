/**
 * Strands drawn as shaded line segments: Kajiya-Kay diffuse and specular from the
 * strand tangent (REFERENCE "Shading"), darker toward the root for depth: the
 * viewport's quick look while the hair or the view moves. Selected hair is tinted
 * with the accent colour and locked hair with a cool grey. The hair is one
 * colour, or each point its own (the groom's colour: setStrandColours).
 */
import { BufferAttribute, BufferGeometry, Color, LineSegments, ShaderMaterial, Vector3 } from 'three';

export interface HairLook {
  color: Color;
  specular: number;
  shininess: number;
}

export const DEFAULT_LOOK: HairLook = { color: new Color(0x5a3a22), specular: 0.35, shininess: 60 };

const vertexShader = /* glsl */ `
  attribute vec3 tangent;
  attribute float along;
  attribute float flag;
  attribute float tint;
  attribute vec3 strandColour;
  varying vec3 vTangent;
  varying float vFlag;
  varying float vTint;
  varying vec3 vView;
  varying float vAlong;
  varying vec3 vColour;
  void main() {
    vColour = strandColour;
    vec4 viewPos = modelViewMatrix * vec4(position, 1.0);
    vTangent = normalize(mat3(modelViewMatrix) * tangent);
    vView = -viewPos.xyz;
    vAlong = along;
    vFlag = flag;
    vTint = tint;
    gl_Position = projectionMatrix * viewPos;
  }
`;

const fragmentShader = /* glsl */ `
  uniform vec3 color;
  uniform vec3 lightDir;
  uniform vec3 fillDir;
  uniform float specular;
  uniform float shininess;
  uniform float showSelection;
  uniform float showWisps;
  uniform float useStrandColour;
  varying vec3 vTangent;
  varying float vFlag;
  varying float vTint;
  varying vec3 vView;
  varying float vAlong;
  varying vec3 vColour;
  float kajiyaKay(vec3 T, vec3 L, vec3 E, out float spec) {
    float tl = dot(T, L), te = dot(T, E);
    float sinTL = sqrt(max(0.0, 1.0 - tl * tl)), sinTE = sqrt(max(0.0, 1.0 - te * te));
    spec = pow(max(0.0, sinTL * sinTE - tl * te), shininess);
    return sinTL;
  }
  void main() {
    vec3 T = normalize(vTangent);
    vec3 E = normalize(vView);
    float s1, s2;
    float d1 = kajiyaKay(T, lightDir, E, s1);
    float d2 = kajiyaKay(T, fillDir, E, s2);
    // Roots sit in the shade of the hair above them.
    float depth = mix(0.45, 1.0, smoothstep(0.0, 0.35, vAlong));
    vec3 c = mix(color, vColour, useStrandColour) * (0.25 + 0.75 * d1 + 0.3 * d2) * depth + vec3(specular * (s1 + 0.3 * s2)) * depth;
    // Each wisp in its own hue, shaded as the hair is.
    vec3 hue = clamp(abs(mod(vTint * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    c = mix(c, hue * (0.3 + 0.7 * d1) * depth + vec3(specular * s1) * depth, showWisps);
    // The bits of src/core/strand-flags.ts: 1 selected, 2 locked, 4 hidden (another region is isolated).
    // Rounded first: an interpolated 2.0 may arrive as 1.9999.
    float f = floor(vFlag + 0.5);
    if (f > 3.5) discard;
    float selected = showSelection * mod(f, 2.0), locked = step(1.5, f);
    c = mix(c, c * vec3(0.7, 0.85, 1.3) + vec3(0.03, 0.05, 0.1), locked);
    c = mix(c, vec3(1.0, 0.62, 0.25) * (0.35 + 0.65 * d1), 0.55 * selected);
    gl_FragColor = vec4(c, 1.0);
  }
`;

/** Per-point unit tangents (central differences inside, one-sided at the ends) and arc fraction, for strands s0 .. s1 - 1. */
function strandFrames(points: Float32Array, offsets: Uint32Array, tangent: Float32Array, along: Float32Array, s0 = 0, s1 = offsets.length - 1): void {
  for (let s = s0; s < s1; s++) {
    const first = offsets[s], last = offsets[s + 1] - 1;
    for (let i = first; i <= last; i++) {
      const a = Math.max(first, i - 1) * 3, b = Math.min(last, i + 1) * 3;
      const tx = points[b] - points[a], ty = points[b + 1] - points[a + 1], tz = points[b + 2] - points[a + 2];
      const l = Math.sqrt(tx * tx + ty * ty + tz * tz) || 1;
      tangent[i * 3] = tx / l; tangent[i * 3 + 1] = ty / l; tangent[i * 3 + 2] = tz / l;
      along[i] = last > first ? (i - first) / (last - first) : 0;
    }
  }
}

/** Levels of detail: every LOD_STRIDES[k]-th strand. */
export const LOD_STRIDES = [16, 8, 4, 2, 1] as const;

/**
 * Geometry for strands (flat points + offsets): positions, per-point tangents and
 * arc fraction. The segments are indexed coarse level first (strands 0, 16, 32...,
 * then the other multiples of 8, and so on), so that the first
 * `userData.lodCount[stride]` indices draw every stride-th strand: a level of
 * detail is a draw range, with no buffers of its own.
 */
export function buildHairGeometry(points: Float32Array, offsets: Uint32Array): BufferGeometry {
  const n = points.length / 3;
  const tangent = new Float32Array(n * 3);
  const along = new Float32Array(n);
  strandFrames(points, offsets, tangent, along);
  let segments = 0;
  for (let s = 0; s + 1 < offsets.length; s++) segments += Math.max(0, offsets[s + 1] - offsets[s] - 1);
  const index = new Uint32Array(segments * 2);
  const lodCount: Record<number, number> = {};
  let k = 0;
  LOD_STRIDES.forEach((stride, level) => {
    const coarser = level > 0 ? LOD_STRIDES[level - 1] : 0;
    for (let s = 0; s + 1 < offsets.length; s += stride) {
      if (coarser && s % coarser === 0) continue;
      for (let i = offsets[s]; i + 1 < offsets[s + 1]; i++) { index[k++] = i; index[k++] = i + 1; }
    }
    lodCount[stride] = k;
  });
  const g = new BufferGeometry();
  g.userData.lodCount = lodCount;
  g.setAttribute('position', new BufferAttribute(points, 3));
  g.setAttribute('tangent', new BufferAttribute(tangent, 3));
  g.setAttribute('along', new BufferAttribute(along, 1));
  g.setIndex(new BufferAttribute(index, 1));
  g.computeBoundingSphere();
  return g;
}

/** New positions for the same strand layout (a tool moved the hair): no new buffers. */
export function moveHairGeometry(g: BufferGeometry, points: Float32Array, offsets: Uint32Array): void {
  const position = g.getAttribute('position') as BufferAttribute, tangent = g.getAttribute('tangent') as BufferAttribute;
  (position.array as Float32Array).set(points);
  strandFrames(points, offsets, tangent.array as Float32Array, g.getAttribute('along').array as Float32Array);
  position.needsUpdate = true;
  tangent.needsUpdate = true;
}

/**
 * New positions for some strands (ranges of (first strand, count) pairs, their
 * points one after another in `points`), written into `all` (the whole hair's
 * points) and the geometry; only those ranges are uploaded.
 */
export function patchHairGeometry(g: BufferGeometry, offsets: Uint32Array, all: Float32Array, strands: Uint32Array, points: Float32Array): void {
  const pos = g.getAttribute('position').array as Float32Array;
  let at = 0;
  for (let k = 0; k < strands.length; k += 2) {
    const s0 = strands[k], s1 = s0 + strands[k + 1], a = offsets[s0] * 3, n = offsets[s1] * 3 - a;
    all.set(points.subarray(at, at + n), a);
    if (pos !== all) pos.set(points.subarray(at, at + n), a);
    at += n;
    strandsMoved(g, offsets, s0, s1);
  }
}

/**
 * Strands s0 .. s1 - 1 of `g` (its points split by `offsets`) were written over
 * in its position array: their tangents are made again and only their ranges
 * uploaded; the bounds are stale (three makes them again where it needs them).
 */
export function strandsMoved(g: BufferGeometry, offsets: Uint32Array, s0: number, s1: number): void {
  const position = g.getAttribute('position') as BufferAttribute, tangent = g.getAttribute('tangent') as BufferAttribute;
  strandFrames(position.array as Float32Array, offsets, tangent.array as Float32Array, g.getAttribute('along').array as Float32Array, s0, s1);
  const a = offsets[s0] * 3, n = offsets[s1] * 3 - a;
  position.addUpdateRange(a, n);
  tangent.addUpdateRange(a, n);
  position.needsUpdate = true;
  tangent.needsUpdate = true;
  g.boundingBox = null;
  g.boundingSphere = null;
}

/** Two strand offset arrays split the points alike: buffers made for one hold the other. */
export function sameLayout(a: Uint32Array, b: Uint32Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * Per-strand flags (src/core/strand-flags.ts) onto every point of the strand.
 * Floats, not bytes: a 1-byte vertex attribute is unaligned for ANGLE, which then
 * converts the whole buffer on the CPU at every draw (seconds for 2M points on SwiftShader).
 */
export function setStrandFlags(g: BufferGeometry, offsets: Uint32Array, flags: Uint8Array): void {
  let attr = g.getAttribute('flag') as BufferAttribute | undefined;
  const n = offsets[offsets.length - 1];
  if (!attr || attr.count !== n) { attr = new BufferAttribute(new Float32Array(n), 1); g.setAttribute('flag', attr); }
  const out = attr.array as Float32Array;
  for (let s = 0; s + 1 < offsets.length; s++) out.fill(flags[s], offsets[s], offsets[s + 1]);
  attr.needsUpdate = true;
}

export function createHairMaterial(look: HairLook = DEFAULT_LOOK): ShaderMaterial {
  return new ShaderMaterial({
    vertexShader, fragmentShader,
    uniforms: {
      color: { value: look.color.clone() },
      // Directions to the lights in view space: a key from upper left, a fill from the right.
      lightDir: { value: new Vector3(-0.5, 0.7, 0.5).normalize() },
      fillDir: { value: new Vector3(0.8, 0.1, 0.3).normalize() },
      specular: { value: look.specular },
      shininess: { value: look.shininess },
      showSelection: { value: 1 },
      showWisps: { value: 0 },
      useStrandColour: { value: 0 },
    },
  });
}

/** A linear colour (0..1) as these lines' `color` takes it: display gamma, brightened as the Kajiya-Kay terms darken it. */
export const lineColour = (linear: number): number => linear ** (1 / 2.2) * 1.6;

/**
 * Each point's own colour (linear RGB, three numbers a point, as hair-colour.ts
 * computes them) in place of the material's one colour; null: that one colour again.
 */
export function setStrandColours(g: BufferGeometry, material: ShaderMaterial, colours: Float32Array | null): void {
  material.uniforms.useStrandColour.value = colours ? 1 : 0;
  if (!colours) { g.deleteAttribute('strandColour'); return; }
  const out = new Float32Array(colours.length);
  for (let i = 0; i < colours.length; i++) out[i] = lineColour(colours[i]);
  g.setAttribute('strandColour', new BufferAttribute(out, 3));
}

/** Strands `strands` of `colours` (as setStrandColours takes them) written over the colours drawn, and only those uploaded. */
export function patchStrandColours(g: BufferGeometry, offsets: Uint32Array, colours: Float32Array, strands: readonly number[]): void {
  const attr = g.getAttribute('strandColour') as BufferAttribute | undefined;
  if (!attr) return;
  const out = attr.array as Float32Array;
  for (const s of strands) {
    const a = offsets[s] * 3, b = offsets[s + 1] * 3;
    for (let i = a; i < b; i++) out[i] = lineColour(colours[i]);
    attr.addUpdateRange(a, b - a);
  }
  attr.needsUpdate = true;
}

/** One hue per wisp (strands wispOffsets[w] .. wispOffsets[w + 1] - 1), from a hash of w so neighbours differ. */
export function setWispTints(g: BufferGeometry, offsets: Uint32Array, wispOffsets: Uint32Array): void {
  const n = offsets[offsets.length - 1];
  let attr = g.getAttribute('tint') as BufferAttribute | undefined;
  if (!attr || attr.count !== n) { attr = new BufferAttribute(new Float32Array(n), 1); g.setAttribute('tint', attr); }
  const out = attr.array as Float32Array;
  for (let w = 0; w + 1 < wispOffsets.length; w++) {
    const tint = (Math.imul(w + 1, 2654435761) >>> 0) / 4294967296;
    out.fill(tint, offsets[wispOffsets[w]], offsets[wispOffsets[w + 1]]);
  }
  attr.needsUpdate = true;
}

/** A drawable for strands; dispose its geometry when replacing it. */
export function createHairLines(points: Float32Array, offsets: Uint32Array, material: ShaderMaterial): LineSegments {
  const g = buildHairGeometry(points, offsets);
  setStrandFlags(g, offsets, new Uint8Array(offsets.length - 1));
  setWispTints(g, offsets, Uint32Array.of(0, offsets.length - 1));
  const lines = new LineSegments(g, material);
  lines.frustumCulled = false;
  return lines;
}
