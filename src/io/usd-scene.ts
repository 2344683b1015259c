/**
 * A USD stage (`.usda`) of the whole scene, for other renderers: the groom as
 * `coif export` writes it (BasisCurves with widths and displayColor) with the
 * hair's look as primvars, the head as a Mesh with normals, a Camera and one
 * DistantLight per light, and RenderSettings naming the camera and the image
 * size. Everything is given in the stage's frame (its units and up axis).
 * The curves are usd-curves.ts's prims, with the look primvars added to them.
 */
import type { HeadMesh } from '../core/head-mesh.ts';
import type { Vec3 } from '../core/vec3.ts';
import { floatText as num } from './float-text.ts';
import type { PerStrand, StrandLook } from './strand-look.ts';
import { UsdText, writeCurvesPrim, type CurvesPrimvar, type UsdCurves } from './usd-curves.ts';

export interface SceneCamera {
  position: Vec3;
  target: Vec3;
  /** The image's up (need not be unit nor square to the view). */
  up: Vec3;
  /** Vertical field of view, degrees; width / height of the image. */
  fov: number;
  aspect: number;
  /** Near and far clipping distances. */
  clip: [number, number];
}

export interface SceneLight {
  /** Direction toward the light (need not be unit). */
  direction: Vec3;
  /** Linear RGB in 0..1, and the renderer's intensity: a white Lambert surface facing the light shows color × intensity. */
  color: Vec3;
  intensity: number;
  shadows: boolean;
}

export interface UsdScene {
  curves: UsdCurves[];
  /** The look of each set of curves, in the order of `curves`. */
  looks: StrandLook[];
  head: HeadMesh;
  camera: SceneCamera;
  lights: SceneLight[];
  /** Image width and height, pixels. */
  resolution: [number, number];
}

/** A sensor 24 mm high (a full-frame camera's): only its ratio to the focal length sets the view. */
const APERTURE_MM = 24;

type Rows = [Vec3, Vec3, Vec3];

const unit = (v: Vec3): Vec3 => { const l = Math.hypot(...v); return [v[0] / l, v[1] / l, v[2] / l]; };
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/**
 * The camera's axes as a USD camera has them (it looks down its -z, +y up):
 * rows x, y, z. Throws where it looks from its target or along its up.
 */
export function cameraAxes(position: Vec3, target: Vec3, up: Vec3): Rows {
  const back: Vec3 = [position[0] - target[0], position[1] - target[1], position[2] - target[2]];
  if (!(Math.hypot(...back) > 0)) throw new Error('the camera is at its target');
  const z = unit(back), side = cross(up, z);
  if (!(Math.hypot(...side) > 1e-6 * Math.hypot(...up))) throw new Error('the camera looks straight along its up direction');
  const x = unit(side);
  return [x, cross(z, x), z];
}

/** A light's axes: it shines down its -z, so +z points toward the light. */
function lightAxes(direction: Vec3): Rows {
  const z = unit(direction), x = unit(cross(Math.abs(z[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0], z));
  return [x, cross(z, x), z];
}

const tuple = (v: ArrayLike<number>) => `(${Array.from(v, num).join(', ')})`;
const transform = ([x, y, z]: Rows, at: Vec3) => [
  `matrix4d xformOp:transform = ( ${[[...x, 0], [...y, 0], [...z, 0], [...at, 1]].map(tuple).join(', ')} )`,
  'uniform token[] xformOpOrder = ["xformOp:transform"]',
];
const indent = (lines: string[], by: string) => lines.map((l) => (l ? by + l : l));

/** The look as primvars of a set of curves: constant where one value holds for all, else one per curve. */
function lookPrimvars(look: StrandLook): CurvesPrimvar[] {
  const pv = (name: string, value: PerStrand): CurvesPrimvar => ({ name, value });
  return [
    // Without melanin the hair is its displayColor.
    ...(look.melanin === undefined ? [] : [pv('melanin', look.melanin), pv('melaninRedness', look.redness)]),
    ...(look.tipMelanin === undefined ? [] : [pv('tipMelanin', look.tipMelanin)]), pv('roughness', look.roughness),
    pv('radialRoughness', look.radialRoughness), pv('cuticleTilt', look.cuticleTilt), pv('ior', look.ior),
  ];
}

function writeHead(out: UsdText, head: HeadMesh, at: string): void {
  const p = head.positions, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) { lo[i % 3] = Math.min(lo[i % 3], p[i]); hi[i % 3] = Math.max(hi[i % 3], p[i]); }
  const body = at + '    ';
  out.lines([`${at}def Mesh "Head"`, `${at}{`,
    // A scan is already as fine as it is meant to be: no subdivision surface.
    `${body}uniform token subdivisionScheme = "none"`]);
  out.add(`${body}int[] faceVertexCounts = `); out.list(new Uint8Array(head.indices.length / 3).fill(3), String); out.line('');
  out.add(`${body}int[] faceVertexIndices = `); out.list(head.indices, String); out.line('');
  out.add(`${body}point3f[] points = `); out.tuples(p, 3); out.line('');
  out.primvar(body, 'normal3f[] normals', 'vertex', () => out.tuples(head.normals, 3));
  out.add(`${body}float3[] extent = `); out.tuples(p.length ? [...lo, ...hi] : [0, 0, 0, 0, 0, 0], 3); out.line('');
  out.line(`${at}}`);
}
/** The camera, its focal length and apertures in tenths of a stage unit, as UsdGeomCamera has them. */
function cameraPrim(c: SceneCamera, metersPerUnit: number): string[] {
  const aperture = APERTURE_MM / (100 * metersPerUnit);
  const focal = aperture / 2 / Math.tan(c.fov * Math.PI / 360);
  return [
    'def Camera "Camera"', '{',
    '    token projection = "perspective"',
    `    float focalLength = ${num(focal)}`,
    `    float verticalAperture = ${num(aperture)}`,
    `    float horizontalAperture = ${num(aperture * c.aspect)}`,
    `    float2 clippingRange = ${tuple(c.clip)}`,
    ...indent(transform(cameraAxes(c.position, c.target, c.up), c.position), '    '),
    '}',
  ];
}

/** Lights far off as the camera is, each toward its light from the camera's target (a distant light's place does not change its light). */
function lightPrims(lights: SceneLight[], camera: SceneCamera): string[] {
  const far = Math.hypot(...camera.position.map((v, i) => v - camera.target[i]));
  return lights.flatMap((l, i) => {
    const axes = lightAxes(l.direction), at = camera.target.map((v, k) => v + axes[2][k] * far) as Vec3;
    return [
      `def DistantLight "Light${i + 1}" (`, '    prepend apiSchemas = ["ShadowAPI"]', ')', '{',
      `    color3f inputs:color = ${tuple(l.color)}`,
      // Normalized, a distant light's intensity is the illuminance it gives a surface facing it; a
      // Lambert surface then shows albedo × illuminance / π, which the renderer shows as albedo × intensity.
      `    float inputs:intensity = ${num(l.intensity * Math.PI)}`,
      '    bool inputs:normalize = 1',
      `    bool inputs:shadow:enable = ${l.shadows ? 1 : 0}`,
      ...indent(transform(axes, at), '    '),
      '}',
    ];
  });
}

export function writeUsdScene(scene: UsdScene, options: { metersPerUnit: number; upAxis: 'Y' | 'Z' }): Uint8Array {
  if (scene.looks.length !== scene.curves.length) throw new Error(`USD scene: ${scene.looks.length} looks for ${scene.curves.length} sets of curves`);
  const out = new UsdText();
  out.lines([
    '#usda 1.0', '(', '    defaultPrim = "Scene"', '    doc = "Written by Coif: the hair, the head, the camera and the lights"',
    `    metersPerUnit = ${options.metersPerUnit}`, `    upAxis = "${options.upAxis}"`, '    renderSettingsPrimPath = "/Render/Settings"', ')', '',
    'def Xform "Scene" (', '    kind = "assembly"', ')', '{',
    '    def Xform "Groom" (', '        kind = "component"', '    )', '    {',
  ]);
  scene.curves.forEach((c, i) => writeCurvesPrim(out, c, '        ', lookPrimvars(scene.looks[i])));
  out.lines(['    }', '']);
  writeHead(out, scene.head, '    ');
  out.lines([
    ...indent(['', ...cameraPrim(scene.camera, options.metersPerUnit), '', 'def Scope "Lights"', '{', ...indent(lightPrims(scene.lights, scene.camera), '    '), '}'], '    '),
    '}', '',
    'def Scope "Render"', '{',
    '    def RenderSettings "Settings"', '    {',
    '        rel camera = </Scene/Camera>',
    `        uniform int2 resolution = (${scene.resolution[0]}, ${scene.resolution[1]})`,
    '    }', '}', '',
  ]);
  return out.bytes();
}
