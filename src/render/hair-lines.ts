/**
 * Strands drawn as shaded line segments: Kajiya-Kay diffuse and specular from the
 * strand tangent (REFERENCE "Shading"), darker toward the root for depth. The
 * full renderer (shadows, back-lighting, supersampling) builds on this later.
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
  varying vec3 vTangent;
  varying vec3 vView;
  varying float vAlong;
  void main() {
    vec4 viewPos = modelViewMatrix * vec4(position, 1.0);
    vTangent = normalize(mat3(modelViewMatrix) * tangent);
    vView = -viewPos.xyz;
    vAlong = along;
    gl_Position = projectionMatrix * viewPos;
  }
`;

const fragmentShader = /* glsl */ `
  uniform vec3 color;
  uniform vec3 lightDir;
  uniform vec3 fillDir;
  uniform float specular;
  uniform float shininess;
  varying vec3 vTangent;
  varying vec3 vView;
  varying float vAlong;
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
    vec3 c = color * (0.25 + 0.75 * d1 + 0.3 * d2) * depth + vec3(specular * (s1 + 0.3 * s2)) * depth;
    gl_FragColor = vec4(c, 1.0);
  }
`;

/** Geometry for strands (flat points + offsets): positions, per-point tangents and arc fraction. */
export function buildHairGeometry(points: Float32Array, offsets: Uint32Array): BufferGeometry {
  const n = points.length / 3;
  const tangent = new Float32Array(n * 3);
  const along = new Float32Array(n);
  let segments = 0;
  for (let s = 0; s + 1 < offsets.length; s++) segments += Math.max(0, offsets[s + 1] - offsets[s] - 1);
  const index = new Uint32Array(segments * 2);
  let k = 0;
  for (let s = 0; s + 1 < offsets.length; s++) {
    const first = offsets[s], last = offsets[s + 1] - 1;
    for (let i = first; i <= last; i++) {
      // Central differences inside, one-sided at the ends.
      const a = Math.max(first, i - 1) * 3, b = Math.min(last, i + 1) * 3;
      const tx = points[b] - points[a], ty = points[b + 1] - points[a + 1], tz = points[b + 2] - points[a + 2];
      const l = Math.sqrt(tx * tx + ty * ty + tz * tz) || 1;
      tangent[i * 3] = tx / l; tangent[i * 3 + 1] = ty / l; tangent[i * 3 + 2] = tz / l;
      along[i] = last > first ? (i - first) / (last - first) : 0;
      if (i < last) { index[k++] = i; index[k++] = i + 1; }
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(points, 3));
  g.setAttribute('tangent', new BufferAttribute(tangent, 3));
  g.setAttribute('along', new BufferAttribute(along, 1));
  g.setIndex(new BufferAttribute(index, 1));
  g.computeBoundingSphere();
  return g;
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
    },
  });
}

/** A drawable for strands; dispose its geometry when replacing it. */
export function createHairLines(points: Float32Array, offsets: Uint32Array, material: ShaderMaterial): LineSegments {
  const lines = new LineSegments(buildHairGeometry(points, offsets), material);
  lines.frustumCulled = false;
  return lines;
}
