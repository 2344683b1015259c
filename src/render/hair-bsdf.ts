/**
 * Physically based hair shading for both render engines: the Marschner lobes
 * R, TT and TRT in Karis's real-time form ("Physically based hair shading in
 * Unreal", 2016) with the parameters of Chiang et al. 2016 / Blender's
 * Principled Hair BSDF (roughness, radial roughness, cuticle tilt, IOR,
 * absorption from melanin), and a multiple-scattering term for light that
 * reaches a strand through the hair. `HAIR_BSDF_WGSL` is the GPU's code;
 * the TypeScript functions here are its mirror, number for number, so Node
 * tests check what the GPU runs.
 *
 * Directions are unit vectors in any one frame: T the strand's tangent from
 * root to tip, L toward the light, V toward the eye. theta is the angle of a
 * direction out of the plane normal to T (sin theta = dir . T, so negative
 * toward the root), phi the angle between L and V around T.
 *
 * Units: the result is the radiance toward V per unit irradiance of the light
 * (measured facing it), the fibre's cosine included: the single-scattering
 * lobes integrate over V's sphere (d omega = d sin(theta) d phi) to the share
 * of the light the fibre scatters, at most 1. Multiply by the light's
 * colour times intensity; do not apply the shadow again.
 */
import type { Vec3 } from '../core/vec3.ts';
import type { Rgb } from './render-settings.ts';
import { HAIR_MATERIAL_WGSL, type HairMaterial } from './hair-bsdf-material.ts';

export * from './hair-bsdf-material.ts';

/** The four terms of hairLobes, before the light's transmittance is applied to the first three. */
export interface HairLobes {
  r: Rgb;
  tt: Rgb;
  trt: Rgb;
  /** Multiple scattering, with the transmittance already in it. */
  ms: Rgb;
}

/** Longitudinal width (std. dev. of theta, radians) of R from Chiang's roughness: sqrt of v = (0.726 b + 0.812 b^2 + 3.7 b^20)^2. */
export function longitudinalWidth(roughness: number): number {
  const b = Math.max(roughness, MIN_ROUGHNESS);
  const b2 = b * b, b4 = b2 * b2, b5 = b4 * b, b10 = b5 * b5;
  return 0.726 * b + 0.812 * b2 + 3.7 * b10 * b10;
}

/** Variance (radians^2) of Chiang's logistic azimuthal lobe, s = sqrt(pi/8) (0.265 b + 1.194 b^2 + 5.372 b^22). */
export function azimuthalVariance(radialRoughness: number): number {
  const b = radialRoughness;
  const b2 = b * b, b4 = b2 * b2, b5 = b4 * b, b10 = b5 * b5;
  const s = Math.sqrt(Math.PI / 8) * (0.265 * b + 1.194 * b2 + 5.372 * b10 * b10 * b2);
  return (Math.PI * Math.PI * s * s) / 3;
}

/** Multiple scattering's light, over the albedo squared its two fibres give (see hairLobes). */
const MS_PATHS = 1.7;
/** Below this roughness the lobes would be singular. */
const MIN_ROUGHNESS = 0.02;
/**
 * Spread of the TT and TRT azimuthal lobes that a smooth fibre already has:
 * Karis's fitted lobes, exp(-3.65 cos phi - 3.98) and exp(17 cos phi - 16.78),
 * are von Mises lobes of concentration 3.65 and 17, taken to be at Blender's
 * default radial roughness 0.3; other roughnesses add their own variance.
 */
const TT_SPREAD = 1 / 3.65 - azimuthalVariance(0.3);
const TRT_SPREAD = 1 / 17 - azimuthalVariance(0.3);

/** exp(-x) I0(x) for x >= 0 (Abramowitz and Stegun 9.8.1-2, relative error under 2e-7). */
function besselI0e(x: number): number {
  if (x < 3.75) {
    const t = (x / 3.75) ** 2;
    return Math.exp(-x) * (1 + t * (3.5156229 + t * (3.0899424 + t * (1.2067492 + t * (0.2659732 + t * (0.0360768 + t * 0.0045813))))));
  }
  const t = 3.75 / x;
  return (0.39894228 + t * (0.01328592 + t * (0.00225319 + t * (-0.00157565 + t * (0.00916281 + t * (-0.02057706 + t * (0.02635537 + t * (-0.01647633 + t * 0.00392377)))))))) / Math.sqrt(x);
}

/** Von Mises density in phi around a centre, given the cosine of the angle from it; integrates to 1 over the circle. */
function vonMises(cosFromCentre: number, kappa: number): number {
  return Math.exp(kappa * (cosFromCentre - 1)) / (2 * Math.PI * besselI0e(kappa));
}

/** erf (Abramowitz and Stegun 7.1.26, absolute error under 1.5e-7). */
function erf(x: number): number {
  const ax = Math.abs(x);
  const t = 1 / (1 + 0.3275911 * ax);
  const y = 1 - t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429)))) * Math.exp(-ax * ax);
  return x < 0 ? -y : y;
}

/** Share of a Gaussian lobe in sinL + sinV - shift that falls on the sphere (sinV in -1..1) for one sin(theta). */
function lobeMass(width: number, sin: number, shift: number): number {
  const k = 1 / (Math.SQRT2 * width);
  return Math.max(0.5 * (erf((sin + 1 - shift) * k) - erf((sin - 1 - shift) * k)), 1e-6);
}

/**
 * Longitudinal lobe: Karis's Gaussian in sinL + sinV (peak where that sum is
 * `shift`), divided by the geometric mean of its masses on the sphere seen
 * from L and from V, so a wide (rough) lobe keeps its energy and L and V stay
 * interchangeable.
 */
function longitudinal(width: number, sinL: number, sinV: number, shift: number): number {
  const x = sinL + sinV - shift;
  return Math.exp((-0.5 * x * x) / (width * width)) / (Math.sqrt(2 * Math.PI) * width * Math.sqrt(lobeMass(width, sinL, shift) * lobeMass(width, sinV, shift)));
}

const clamp = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));
const fresnel = (f0: number, cos: number) => f0 + (1 - f0) * (1 - clamp(cos, 0, 1)) ** 5;
/**
 * Schlick's Fresnel averaged over the offsets h of a fibre seen at cos(theta_d) = c:
 * the integral over h of (1 - c sqrt(1 - h^2))^5, expanded, is this polynomial.
 */
const meanFresnel = (f0: number, c: number) =>
  f0 + (1 - f0) * (1 + c * ((-5 * Math.PI) / 4 + c * (20 / 3 + c * ((-15 * Math.PI) / 8 + c * (8 / 3 - (c * 5 * Math.PI) / 32)))));
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/**
 * Length (in fibre radii, before the longitudinal 1 / cos theta_t) of the path
 * through a fibre, 2 cos gamma_t, averaged over the offsets h: with
 * sin gamma_t = a h, the mean of 2 sqrt(1 - a^2 h^2) over h in 0..1.
 */
const meanPath = (a: number) => (Math.asin(a) + a * Math.sqrt(1 - a * a)) / a;
/**
 * Share of the light one fibre does not absorb, as Cycles' lobes R, TT, TRT
 * and TRRT+ sum it: f + (1 - f)^2 t / (1 - f t), for Fresnel f and the
 * transmittance t of one pass.
 */
const fibreAlbedo = (f: number, t: number) => f + ((1 - f) ** 2 * t) / (1 - f * t);

/** The lobes separately (for tests and debug views); hairShade is `lightTransmittance * (r + tt + trt) + ms`. */
export function hairLobes(T: Vec3, L: Vec3, V: Vec3, m: HairMaterial, lightTransmittance: number): HairLobes {
  const sinL = clamp(dot(T, L), -1, 1), sinV = clamp(dot(T, V), -1, 1);
  const thetaD = 0.5 * (Math.asin(sinV) - Math.asin(sinL));
  const cosD = Math.cos(thetaD), sinD = Math.sin(thetaD);
  const Lp: Vec3 = [L[0] - sinL * T[0], L[1] - sinL * T[1], L[2] - sinL * T[2]];
  const Vp: Vec3 = [V[0] - sinV * T[0], V[1] - sinV * T[1], V[2] - sinV * T[2]];
  const cosPhi = clamp(dot(Lp, Vp) / Math.sqrt(Math.max(dot(Lp, Lp) * dot(Vp, Vp), 1e-8)), -1, 1);
  const cosHalfPhi = Math.sqrt(clamp(0.5 + 0.5 * cosPhi, 0, 1));

  const eta = m.ior;
  const f0 = ((eta - 1) / (eta + 1)) ** 2;
  // Bravais' index for the projection on the normal plane, and the refracted longitudinal angle.
  const a = cosD / Math.sqrt(eta * eta - sinD * sinD);
  const cosT = Math.sqrt(1 - (sinD / eta) ** 2);
  const width = longitudinalWidth(m.roughness);
  const alpha = m.cuticleTilt;
  const sigma = m.absorption;

  // R: the scales tilt the mirror, so the highlight moves toward the root (sinL + sinV = -2 alpha).
  const r = longitudinal(width, sinL, sinV, -2 * alpha) * 0.25 * cosHalfPhi * fresnel(f0, Math.sqrt(clamp(0.5 + 0.5 * dot(L, V), 0, 1)));
  // TT and TRT enter and leave with the Fresnel averaged over the fibre's width, so that
  // without absorption R + TT + TRT = f + (1 - f)^2 (1 + f) <= 1 (Karis's values at one
  // offset each give up to 15% more than the light that arrives at grazing angles).
  const f = meanFresnel(f0, cosD);
  // TT: Karis's offset h of the path that leaves toward phi gives its length in the fibre.
  const h = cosHalfPhi * (1 + a * (0.6 - 0.8 * cosPhi));
  const pathTT = (2 * Math.sqrt(clamp(1 - h * h * a * a, 0, 1))) / cosT;
  const tt = longitudinal(0.5 * width, sinL, sinV, alpha) * vonMises(-cosPhi, 1 / (TT_SPREAD + azimuthalVariance(m.radialRoughness))) * (1 - f) ** 2;
  // TRT: Karis's path, twice through the fibre at h = sqrt(3)/2.
  const trt = longitudinal(2 * width, sinL, sinV, 4 * alpha) * vonMises(cosPhi, 1 / (TRT_SPREAD + azimuthalVariance(m.radialRoughness))) * (1 - f) ** 2 * f;

  // Multiple scattering: the hair as a mass lit on the side facing V (Karis's wrapped
  // diffuse on the normal toward the eye, mixed with Kajiya-Kay's). Light scattered
  // more than once has met at least two fibres: its colour is the one-fibre albedo
  // squared, times MS_PATHS for the longer paths (fitted to Cycles on bench:realism's
  // two styles: dark hair's mass is darker than one fibre, blond hair's brighter).
  // Not Chiang's colour of an endless mass of fibres: that hair is a few fibres deep.
  // Each strand the light crosses passes on its forward share af, so that light
  // reaches deeper than the direct light: transmittance^(1 - af).
  const pathMean = meanPath(a) / cosT;
  const wrap = clamp(0.5 + (0.5 * dot(Vp, L)) / Math.sqrt(Math.max(dot(Vp, Vp), 1e-8)), 0, 1);
  const diffuse = (wrap + (Math.sqrt(1 - sinL * sinL) - wrap) * 0.33) / Math.PI;
  const logT = Math.log(Math.max(lightTransmittance, 1e-6));
  return {
    r: m.specularTint.map((t) => r * t) as Rgb,
    tt: sigma.map((s) => tt * Math.exp(-s * pathTT)) as Rgb,
    trt: sigma.map((s) => trt * Math.exp((-s * 3.2) / cosT)) as Rgb,
    ms: sigma.map((s) => MS_PATHS * fibreAlbedo(f, Math.exp(-s * pathMean)) ** 2 * diffuse * Math.exp((1 - (1 - f0) ** 2 * Math.exp(-2 * s)) * logT)) as Rgb,
  };
}

/**
 * Radiance toward V per unit irradiance from L (see the file's head) of a
 * strand of material m, where `lightTransmittance` (0..1) of the light
 * reaches it through the hair (the deep opacity map; 1 unshadowed): the
 * single scattering is dimmed by it, the multiple scattering less so.
 */
export function hairShade(T: Vec3, L: Vec3, V: Vec3, m: HairMaterial, lightTransmittance: number): Rgb {
  const l = hairLobes(T, L, V, m, lightTransmittance);
  return [0, 1, 2].map((k) => lightTransmittance * (l.r[k] + l.tt[k] + l.trt[k]) + l.ms[k]) as Rgb;
}

/**
 * WGSL defining HairMaterial, HairShading (the uniform), strandMaterial,
 * HairLobes, hairLobes and hairShade, the twins of this module's functions,
 * and hairColourFactor(b) (chiangColourFactor: a mass of fibres of absorption
 * sigma has the colour exp(-sqrt(sigma) * hairColourFactor(b))). Its helpers
 * are named hair*; paste it into a shader module before the code that calls
 * them. One strandMaterial and hairShade cost about 0.3 us on SwiftShader.
 */
export const HAIR_BSDF_WGSL = HAIR_MATERIAL_WGSL + /* wgsl */ `
const HAIR_PI = ${Math.PI};
const HAIR_MIN_ROUGHNESS = ${MIN_ROUGHNESS};
const HAIR_TT_SPREAD = ${TT_SPREAD};
const HAIR_TRT_SPREAD = ${TRT_SPREAD};
const HAIR_MS_PATHS = ${MS_PATHS};

struct HairLobes {
  r: vec3f,
  tt: vec3f,
  trt: vec3f,
  ms: vec3f,
}

fn hairLongitudinalWidth(roughness: f32) -> f32 {
  let b = max(roughness, HAIR_MIN_ROUGHNESS);
  let b2 = b * b;
  let b4 = b2 * b2;
  let b5 = b4 * b;
  let b10 = b5 * b5;
  return 0.726 * b + 0.812 * b2 + 3.7 * b10 * b10;
}

fn hairAzimuthalVariance(b: f32) -> f32 {
  let b2 = b * b;
  let b4 = b2 * b2;
  let b5 = b4 * b;
  let b10 = b5 * b5;
  let s = ${Math.sqrt(Math.PI / 8)} * (0.265 * b + 1.194 * b2 + 5.372 * b10 * b10 * b2);
  return HAIR_PI * HAIR_PI * s * s / 3.0;
}

fn hairBesselI0e(x: f32) -> f32 {
  if (x < 3.75) {
    let t = (x / 3.75) * (x / 3.75);
    return exp(-x) * (1.0 + t * (3.5156229 + t * (3.0899424 + t * (1.2067492 + t * (0.2659732 + t * (0.0360768 + t * 0.0045813))))));
  }
  let t = 3.75 / x;
  return (0.39894228 + t * (0.01328592 + t * (0.00225319 + t * (-0.00157565 + t * (0.00916281 + t * (-0.02057706 + t * (0.02635537 + t * (-0.01647633 + t * 0.00392377)))))))) / sqrt(x);
}

fn hairVonMises(cosFromCentre: f32, kappa: f32) -> f32 {
  return exp(kappa * (cosFromCentre - 1.0)) / (2.0 * HAIR_PI * hairBesselI0e(kappa));
}

fn hairMeanFresnel(f0: f32, c: f32) -> f32 {
  return f0 + (1.0 - f0) * (1.0 + c * (${(-5 * Math.PI) / 4} + c * (${20 / 3} + c * (${(-15 * Math.PI) / 8} + c * (${8 / 3} - c * ${(5 * Math.PI) / 32})))));
}

fn hairErf(x: f32) -> f32 {
  let ax = abs(x);
  let t = 1.0 / (1.0 + 0.3275911 * ax);
  let y = 1.0 - t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429)))) * exp(-ax * ax);
  return select(y, -y, x < 0.0);
}

fn hairLobeMass(width: f32, s: f32, shift: f32) -> f32 {
  let k = 1.0 / (${Math.SQRT2} * width);
  return max(0.5 * (hairErf((s + 1.0 - shift) * k) - hairErf((s - 1.0 - shift) * k)), 1e-6);
}

fn hairLongitudinal(width: f32, sinL: f32, sinV: f32, shift: f32) -> f32 {
  let x = sinL + sinV - shift;
  return exp(-0.5 * x * x / (width * width)) / (${Math.sqrt(2 * Math.PI)} * width * sqrt(hairLobeMass(width, sinL, shift) * hairLobeMass(width, sinV, shift)));
}

fn hairFresnel(f0: f32, c: f32) -> f32 {
  let k = 1.0 - clamp(c, 0.0, 1.0);
  return f0 + (1.0 - f0) * k * k * k * k * k;
}

fn hairLobes(T: vec3f, L: vec3f, V: vec3f, m: HairMaterial, lightTransmittance: f32) -> HairLobes {
  let sinL = clamp(dot(T, L), -1.0, 1.0);
  let sinV = clamp(dot(T, V), -1.0, 1.0);
  let thetaD = 0.5 * (asin(sinV) - asin(sinL));
  let cosD = cos(thetaD);
  let sinD = sin(thetaD);
  let Lp = L - sinL * T;
  let Vp = V - sinV * T;
  let cosPhi = clamp(dot(Lp, Vp) / sqrt(max(dot(Lp, Lp) * dot(Vp, Vp), 1e-8)), -1.0, 1.0);
  let cosHalfPhi = sqrt(clamp(0.5 + 0.5 * cosPhi, 0.0, 1.0));

  let eta = m.ior;
  let f0 = ((eta - 1.0) / (eta + 1.0)) * ((eta - 1.0) / (eta + 1.0));
  let a = cosD / sqrt(eta * eta - sinD * sinD);
  let cosT = sqrt(1.0 - (sinD / eta) * (sinD / eta));
  let width = hairLongitudinalWidth(m.roughness);
  let alpha = m.cuticleTilt;
  let sigma = m.absorption;

  let r = hairLongitudinal(width, sinL, sinV, -2.0 * alpha) * 0.25 * cosHalfPhi * hairFresnel(f0, sqrt(clamp(0.5 + 0.5 * dot(L, V), 0.0, 1.0)));
  let f = hairMeanFresnel(f0, cosD);
  let h = cosHalfPhi * (1.0 + a * (0.6 - 0.8 * cosPhi));
  let pathTT = 2.0 * sqrt(clamp(1.0 - h * h * a * a, 0.0, 1.0)) / cosT;
  let tt = hairLongitudinal(0.5 * width, sinL, sinV, alpha) * hairVonMises(-cosPhi, 1.0 / (HAIR_TT_SPREAD + hairAzimuthalVariance(m.radialRoughness))) * (1.0 - f) * (1.0 - f);
  let trt = hairLongitudinal(2.0 * width, sinL, sinV, 4.0 * alpha) * hairVonMises(cosPhi, 1.0 / (HAIR_TRT_SPREAD + hairAzimuthalVariance(m.radialRoughness))) * (1.0 - f) * (1.0 - f) * f;

  let wrap = clamp(0.5 + 0.5 * dot(Vp, L) / sqrt(max(dot(Vp, Vp), 1e-8)), 0.0, 1.0);
  let diffuse = (wrap + (sqrt(1.0 - sinL * sinL) - wrap) * 0.33) / HAIR_PI;
  let logT = log(max(lightTransmittance, 1e-6));
  let af = (1.0 - f0) * (1.0 - f0) * exp(-2.0 * sigma);
  let t = exp(-sigma * (asin(a) + a * sqrt(1.0 - a * a)) / (a * cosT));
  let colour = f + (1.0 - f) * (1.0 - f) * t / (1.0 - f * t);
  return HairLobes(
    r * m.specularTint,
    tt * exp(-sigma * pathTT),
    trt * exp(-sigma * 3.2 / cosT),
    HAIR_MS_PATHS * colour * colour * diffuse * exp((1.0 - af) * logT),
  );
}

fn hairColourFactor(b: f32) -> f32 {
  return 5.969 + b * (-0.215 + b * (2.532 + b * (-10.73 + b * (5.574 + b * 0.245))));
}

fn hairShade(T: vec3f, L: vec3f, V: vec3f, m: HairMaterial, lightTransmittance: f32) -> vec3f {
  let l = hairLobes(T, L, V, m, lightTransmittance);
  return lightTransmittance * (l.r + l.tt + l.trt) + l.ms;
}
`;
