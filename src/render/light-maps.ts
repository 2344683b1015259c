/**
 * The maps each shadow-casting light needs (the paper §5.1): a shadow map of the
 * head and a density map of the hair, as a deep opacity map (Yuksel and Keyser
 * 2008; REFERENCE "Self-shadowing"): the depth of the first hair seen from the
 * light, then the hair's opacity summed in three layers behind it (and the rest
 * in a fourth channel). Lights are directional, seen through an orthographic
 * camera that frames the whole scene.
 */
import {
  AddEquation, CustomBlending, DepthTexture, FloatType, HalfFloatType, Matrix4, NearestFilter, OneFactor, OrthographicCamera,
  RGBAFormat, Scene, ShaderMaterial, Vector3, WebGLRenderTarget, type Camera, type LineSegments, type Mesh, type Sphere, type WebGLRenderer,
} from 'three';
import { frameLight } from './render-look.ts';

/** Layer ends behind the first hair, cm: the deep opacity map's three layers. */
export const LAYERS_CM: [number, number, number] = [0.6, 2, 6];

export class LightMaps {
  readonly headDepth: WebGLRenderTarget;
  readonly hairDepth: WebGLRenderTarget;
  readonly opacity: WebGLRenderTarget;
  readonly camera = new OrthographicCamera();
  /** World to the maps' clip space. */
  readonly matrix = new Matrix4();
  /** Layer ends in the maps' depth units (0..1 over the camera's range). */
  readonly layers = new Vector3();
  /** What the maps were last drawn for (the renderer's cache key). */
  key = '';

  constructor(readonly size: number) {
    const depthTarget = () => {
      const t = new WebGLRenderTarget(size, size, { depthBuffer: true });
      t.depthTexture = new DepthTexture(size, size, FloatType);
      t.depthTexture.minFilter = t.depthTexture.magFilter = NearestFilter;
      return t;
    };
    this.headDepth = depthTarget();
    this.hairDepth = depthTarget();
    this.opacity = new WebGLRenderTarget(size, size, { type: HalfFloatType, format: RGBAFormat, depthBuffer: false, minFilter: NearestFilter, magFilter: NearestFilter });
  }

  /** Frames `bounds` from `direction` (toward the light). */
  aim(direction: Vector3, bounds: Sphere): void {
    const c = frameLight(this.camera, direction, bounds.center, bounds.radius);
    c.updateMatrixWorld();
    c.updateProjectionMatrix();
    this.matrix.multiplyMatrices(c.projectionMatrix, c.matrixWorldInverse);
    const range = c.far - c.near;
    this.layers.set(LAYERS_CM[0] / range, LAYERS_CM[1] / range, LAYERS_CM[2] / range);
  }

  /** Renders the three maps: head depth, first-hair depth, layered hair opacity. */
  render(renderer: WebGLRenderer, head: Mesh | null, hair: LineSegments | null, strandOpacity: number): void {
    const scene = depthScene;
    renderer.setClearColor(0x000000, 0);
    // Head depth.
    renderer.setRenderTarget(this.headDepth);
    renderer.clear(true, true, true);
    if (head) draw(renderer, scene, head, depthOnly, this.camera);
    // First hair depth.
    renderer.setRenderTarget(this.hairDepth);
    renderer.clear(true, true, true);
    if (hair) draw(renderer, scene, hair, depthOnly, this.camera);
    // Opacity per layer.
    opacityMaterial.uniforms.firstHair.value = this.hairDepth.depthTexture;
    opacityMaterial.uniforms.layers.value.copy(this.layers);
    opacityMaterial.uniforms.strandOpacity.value = strandOpacity;
    opacityMaterial.uniforms.size.value = this.size;
    renderer.setRenderTarget(this.opacity);
    renderer.clear(true, false, false);
    if (hair) draw(renderer, scene, hair, opacityMaterial, this.camera);
    renderer.setRenderTarget(null);
  }

  dispose(): void {
    for (const t of [this.headDepth, this.hairDepth, this.opacity]) { t.depthTexture?.dispose(); t.dispose(); }
  }
}

const depthScene = new Scene();

/** Draws one object alone, into the bound target, with a material in place of its own. */
export function draw(renderer: WebGLRenderer, scene: Scene, object: Mesh | LineSegments, material: ShaderMaterial, camera: Camera): void {
  const own = object.material, parent = object.parent;
  object.material = material;
  scene.add(object);
  renderer.render(scene, camera);
  scene.remove(object);
  object.material = own;
  parent?.add(object);
}

/** Writes depth only. */
export const depthOnly = new ShaderMaterial({
  vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
  fragmentShader: 'void main() { gl_FragColor = vec4(0.0); }',
  colorWrite: false,
});

const opacityMaterial = new ShaderMaterial({
  uniforms: { firstHair: { value: null }, layers: { value: new Vector3() }, strandOpacity: { value: 0.05 }, size: { value: 1024 } },
  vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
  fragmentShader: /* glsl */ `
    uniform sampler2D firstHair;
    uniform vec3 layers;
    uniform float strandOpacity;
    uniform float size;
    void main() {
      float z0 = texture2D(firstHair, gl_FragCoord.xy / size).r;
      float t = gl_FragCoord.z - z0;
      vec4 o = t < layers.x ? vec4(1, 0, 0, 0) : t < layers.y ? vec4(0, 1, 0, 0) : t < layers.z ? vec4(0, 0, 1, 0) : vec4(0, 0, 0, 1);
      gl_FragColor = o * strandOpacity;
    }`,
  blending: CustomBlending, blendEquation: AddEquation, blendSrc: OneFactor, blendDst: OneFactor,
  depthTest: false, depthWrite: false, transparent: true,
});

/** GLSL: transmittance toward light `i` at a world position, from its maps (0 behind the head). */
export function transmittanceChunk(i: number): string {
  return /* glsl */ `
  uniform mat4 lightMatrix${i};
  uniform sampler2D headDepth${i};
  uniform sampler2D hairDepth${i};
  uniform sampler2D opacity${i};
  uniform vec3 layers${i};
  float transmittance${i}(vec3 world, float bias) {
    vec4 p = lightMatrix${i} * vec4(world, 1.0);
    vec3 q = p.xyz * 0.5 + 0.5;
    if (q.x < 0.0 || q.x > 1.0 || q.y < 0.0 || q.y > 1.0) return 1.0;
    if (q.z - bias > texture2D(headDepth${i}, q.xy).r) return 0.0;
    float t = q.z - bias - texture2D(hairDepth${i}, q.xy).r;
    if (t <= 0.0) return 1.0;
    vec4 o = texture2D(opacity${i}, q.xy);
    vec3 l = layers${i};
    float omega = o.r * clamp(t / l.x, 0.0, 1.0) + o.g * clamp((t - l.x) / (l.y - l.x), 0.0, 1.0)
      + o.b * clamp((t - l.y) / (l.z - l.y), 0.0, 1.0) + (t > l.z ? o.a : 0.0);
    return exp(-omega);
  }`;
}

/** Sets the uniforms `transmittanceChunk(i)` reads. */
export function bindLightMaps(uniforms: Record<string, { value: unknown }>, i: number, maps: LightMaps): void {
  uniforms[`lightMatrix${i}`] = { value: maps.matrix };
  uniforms[`headDepth${i}`] = { value: maps.headDepth.depthTexture };
  uniforms[`hairDepth${i}`] = { value: maps.hairDepth.depthTexture };
  uniforms[`opacity${i}`] = { value: maps.opacity.texture };
  uniforms[`layers${i}`] = { value: maps.layers };
}

