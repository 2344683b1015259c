/**
 * WGSL: the hair's shading at a point, `shadeHair(T, E, along, seed, world, pigment)`:
 * the physically based hair BSDF (hair-bsdf.ts: Marschner's R, TT, TRT and
 * multiple scattering) for the strand's own material (of its own `pigment`,
 * as packPigments packs a strand's, or of the uniform's melanin where
 * pigment.x is negative), each light through its
 * transmittance from the deep opacity maps, plus an ambient share of the
 * fibre's colour. Expects `scene: Scene`, `hairShading: HairShading` and
 * TRANSMITTANCE_WGSL.
 */
import { HAIR_BSDF_WGSL } from '../hair-bsdf.ts';
import { AMBIENT, SURFACE_BIAS } from '../render-look.ts';

export const HAIR_SHADING_WGSL = /* wgsl */ `
${HAIR_BSDF_WGSL}
fn shadeHair(T: vec3f, E: vec3f, along: f32, seed: f32, world: vec3f, pigment: vec4f) -> vec3f {
  var m: HairMaterial;
  if (pigment.x < 0.0) { m = strandMaterial(hairShading, seed, along); } else { m = strandPigmentMaterial(hairShading, seed, along, pigment); }
  // Chiang 2016 eq. 9: the colour of a mass of such fibres, lit from all around.
  var c = exp(-sqrt(m.absorption) * hairColourFactor(m.radialRoughness)) * ${AMBIENT};
  for (var i = 0u; i < scene.samples.w; i++) {
    let light = scene.lights[i];
    c += light.color.rgb * hairShade(T, light.dir.xyz, E, m, transmittance(i, world, ${SURFACE_BIAS}, max(${SURFACE_BIAS}, light.layers.x)));
  }
  return c;
}
`;
