/** The physically based hair shading's TypeScript mirror: physical properties, Blender's numbers, the uniform's layout, the settings. */
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/core/vec3.ts';
import {
  absorptionFromColor, absorptionFromMelanin, colorFromAbsorption, HAIR_BSDF_WGSL, HAIR_SHADING_BYTES, HAIR_SHADING_LAYOUT, hairLobes,
  hairShade, hairShadingFromSettings, melaninConcentrations, packHairShading, strandMaterial, type HairMaterial, type HairShading,
} from '../../src/render/hair-bsdf.ts';
import { FINAL, INTERACTIVE, RenderSettingsError, resolveRenderSettings, rgbFromHex, type Rgb } from '../../src/render/render-settings.ts';

const DEG = Math.PI / 180;
const T: Vec3 = [0, 1, 0]; // root at -y, tip at +y
const fibre = (absorption: Rgb, roughness = 0.3, tiltDeg = 2): HairMaterial =>
  ({ absorption, roughness, radialRoughness: 0.3, cuticleTilt: tiltDeg * DEG, ior: 1.55, specularTint: [1, 1, 1] });
const sigmaOf = (melanin: number, redness = 0): Rgb => {
  const c = melaninConcentrations(melanin, redness);
  return absorptionFromMelanin(c.eumelanin, c.pheomelanin);
};
const BLOND = sigmaOf(0.15, 0.2), DARK = sigmaOf(0.9);
const luma = (c: Rgb) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
const single = (l: ReturnType<typeof hairLobes>) => [0, 1, 2].map((k) => l.r[k] + l.tt[k] + l.trt[k]);
const inPlane = (deg: number): Vec3 => [0, Math.sin(deg * DEG), Math.cos(deg * DEG)];

/** A small deterministic generator for test directions. */
function directions(n: number, seed = 1): Vec3[] {
  let s = seed;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const out: Vec3[] = [];
  for (let i = 0; i < n; i++) {
    const z = 2 * rnd() - 1, p = 2 * Math.PI * rnd(), r = Math.sqrt(1 - z * z);
    out.push([r * Math.cos(p), z, r * Math.sin(p)]);
  }
  return out;
}

/** The single scattering integrated over V's sphere (d omega = d sin(theta) d phi), green channel. */
function scattered(L: Vec3, m: HairMaterial, n = 240): number {
  let sum = 0;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    const s = -1 + ((i + 0.5) * 2) / n, phi = -Math.PI + ((j + 0.5) * 2 * Math.PI) / n, c = Math.sqrt(1 - s * s);
    sum += single(hairLobes(T, L, [c * Math.cos(phi), s, c * Math.sin(phi)], m, 1))[1];
  }
  return (sum * (2 / n) * (2 * Math.PI)) / n;
}

describe('absorption (Chiang 2016, Blender Cycles)', () => {
  it('melanin 0.8 gives Cycles\' eumelanin and pheomelanin absorption', () => {
    // Blender's Principled Hair: q = -ln(1 - 0.8) = ln 5, split by redness.
    const { eumelanin, pheomelanin } = melaninConcentrations(0.8, 0.25);
    expect(eumelanin).toBeCloseTo(Math.log(5) * 0.75, 12);
    expect(pheomelanin).toBeCloseTo(Math.log(5) * 0.25, 12);
    const black = sigmaOf(0.8, 0), red = sigmaOf(0.8, 1);
    [0.506, 0.841, 1.653].forEach((c, k) => expect(black[k]).toBeCloseTo(Math.log(5) * c, 10));
    [0.343, 0.733, 1.924].forEach((c, k) => expect(red[k]).toBeCloseTo(Math.log(5) * c, 10));
    expect(black.map((x) => +x.toFixed(4))).toEqual([0.8144, 1.3535, 2.6604]);
    // Melanin 1 is clamped as Blender clamps it, not infinite.
    expect(sigmaOf(1)[2]).toBeCloseTo(-Math.log(1e-4) * 1.653, 8);
  });

  it('a colour becomes the absorption whose mass of fibres has that colour, at the radial roughness given', () => {
    const brown: Rgb = [0.2, 0.1, 0.05];
    for (const b of [0.1, 0.3, 0.8]) {
      colorFromAbsorption(absorptionFromColor(brown, b), b).forEach((c, k) => expect(c).toBeCloseTo(brown[k], 10));
    }
    // Chiang's eq. 9 at b = 0.3: f = 5.969 - 0.215 b + 2.532 b^2 - 10.73 b^3 + 5.574 b^4 + 0.245 b^5.
    const f = 5.969 - 0.215 * 0.3 + 2.532 * 0.09 - 10.73 * 0.027 + 5.574 * 0.0081 + 0.245 * 0.00243;
    expect(absorptionFromColor([0.5, 0.5, 0.5], 0.3)[0]).toBeCloseTo((Math.log(0.5) / f) ** 2, 12);
    expect(absorptionFromColor([1, 1, 1], 0.3)).toEqual([0, 0, 0]);
    expect(absorptionFromColor([0, 0, 0], 0.3).every(Number.isFinite)).toBe(true);
  });
});

describe('hairShade', () => {
  it('is never negative and always finite, also where L or V runs along the strand', () => {
    const dirs = [...directions(300), T, [0, -1, 0] as Vec3];
    for (const sigma of [[0, 0, 0] as Rgb, BLOND, DARK]) for (const rough of [0, 0.3, 1]) {
      const m = fibre(sigma, rough);
      for (let i = 0; i < dirs.length; i++) {
        const L = dirs[i], V = dirs[(i * 7 + 3) % dirs.length];
        for (const t of [0, 0.5, 1]) {
          const l = hairLobes(T, L, V, m, t);
          const bad = [...l.r, ...l.tt, ...l.trt, ...l.ms, ...hairShade(T, L, V, m, t)].filter((v) => !(Number.isFinite(v) && v >= 0));
          if (bad.length) expect({ L, V, rough, t, bad }).toBe('finite and >= 0');
        }
      }
    }
  });

  it('single scattering is reciprocal: L and V swap without changing it', () => {
    const dirs = directions(200, 7);
    const m = fibre(BLOND, 0.25);
    for (let i = 0; i + 1 < dirs.length; i += 2) {
      const a = single(hairLobes(T, dirs[i], dirs[i + 1], m, 1)), b = single(hairLobes(T, dirs[i + 1], dirs[i], m, 1));
      a.forEach((v, k) => expect(b[k]).toBeCloseTo(v, 9));
    }
  });

  it('a clear fibre scatters about the light it intercepts, at most all of it, from smooth to rough; absorbing fibres less', () => {
    for (const rough of [0.1, 0.3, 0.6, 1]) for (const theta of [0, 30, 60]) {
      const e = scattered(inPlane(theta), fibre([0, 0, 0], rough));
      expect(e).toBeLessThanOrEqual(1.02);
      expect(e).toBeGreaterThan(0.85);
    }
    const clear = scattered(inPlane(20), fibre([0, 0, 0]));
    const blond = scattered(inPlane(20), fibre(BLOND)), dark = scattered(inPlane(20), fibre(DARK));
    expect(blond).toBeLessThan(clear);
    expect(dark).toBeLessThan(blond * 0.5);
  });

  it('a back-lit strand transmits (TT) far more when blond than when dark', () => {
    const L: Vec3 = [0, 0, -1], V: Vec3 = [0, 0, 1]; // light behind, eye in front, T across both
    const blond = hairLobes(T, L, V, fibre(BLOND), 1), dark = hairLobes(T, L, V, fibre(DARK), 1);
    expect(luma(blond.tt)).toBeGreaterThan(5 * luma(dark.tt));
    // TT is what lights a back-lit strand: it outshines the other lobes there.
    expect(luma(blond.tt)).toBeGreaterThan(10 * (luma(blond.r) + luma(blond.trt)));
    // Warm: the red gets through more than the blue.
    expect(blond.tt[0]).toBeGreaterThan(blond.tt[2]);
  });

  it('blond hair is brighter than dark hair at the same light, lit from the front, the side or behind, in the open or in shadow', () => {
    for (const L of [[0, 0.3, 0.95], [1, 0, 0], [0, 0.2, -0.98]] as Vec3[]) for (const t of [1, 0.3]) {
      const n = Math.hypot(...L), l: Vec3 = [L[0] / n, L[1] / n, L[2] / n];
      expect(luma(hairShade(T, l, [0, 0, 1], fibre(BLOND), t))).toBeGreaterThan(2 * luma(hairShade(T, l, [0, 0, 1], fibre(DARK), t)));
    }
  });

  it('deep in the hair, blond keeps more of its light than dark (multiple scattering), and a shadowed strand is darker', () => {
    const L: Vec3 = [0, 0, 1], V: Vec3 = [0, 0, 1];
    const kept = (s: Rgb) => luma(hairShade(T, L, V, fibre(s), 0.1)) / luma(hairShade(T, L, V, fibre(s), 1));
    expect(kept(BLOND)).toBeLessThan(1);
    expect(kept(DARK)).toBeLessThan(kept(BLOND));
    expect(kept(BLOND)).toBeGreaterThan(0.1 * 1.5);
  });

  it('multiple scattering has the hue of light that two fibres kept (each Cycles\' R + TT + TRT + TRRT+ over the offsets h), not of an endless mass', () => {
    // Cycles' Ap at theta 0: dielectric Fresnel at cos gamma_o, one pass through the fibre exp(-2 sigma cos gamma_t).
    const fresnel = (cosI: number, eta: number) => {
      const cosT = Math.sqrt(1 - (1 - cosI * cosI) / (eta * eta));
      const rs = (cosI - eta * cosT) / (cosI + eta * cosT), rp = (eta * cosI - cosT) / (eta * cosI + cosT);
      return 0.5 * (rs * rs + rp * rp);
    };
    const kept = (sigma: number, n = 2000) => {
      let sum = 0;
      for (let i = 0; i < n; i++) {
        const h = (i + 0.5) / n, f = fresnel(Math.sqrt(1 - h * h), 1.55), t = Math.exp(-2 * sigma * Math.sqrt(1 - (h / 1.55) ** 2));
        sum += f + ((1 - f) ** 2 * t) / (1 - f * t);
      }
      return sum / n;
    };
    // bench:realism's colours, at the eye facing the light across the strand.
    for (const hex of ['#2b1a10', '#b8925a', '#d9bd85']) {
      const sigma = absorptionFromColor(rgbFromHex(hex)!, 0.3);
      const ms = hairLobes(T, [0, 0, 1], [0, 0, 1], fibre(sigma), 1).ms;
      const want = sigma.map((s) => kept(s) ** 2);
      for (const k of [1, 2]) expect(ms[k] / ms[0]).toBeCloseTo(want[k] / want[0], 1);
    }
  });

  it('the cuticle tilt moves the R highlight toward the root: its peak is at sin(theta_L) + sin(theta_V) = -2 alpha', () => {
    const peak = (tiltDeg: number) => {
      let best = -1, at = 0;
      for (let d = -30; d <= 30; d += 0.01) {
        const r = hairLobes(T, [0, 0, 1], inPlane(d), fibre(BLOND, 0.15, tiltDeg), 1).r[1];
        if (r > best) [best, at] = [r, d];
      }
      return at;
    };
    expect(peak(0)).toBeCloseTo(0, 1);
    for (const tilt of [2, 5]) {
      expect(peak(tilt)).toBeLessThan(0); // toward -T, the root
      expect(peak(tilt)).toBeCloseTo(Math.asin(-2 * tilt * DEG) / DEG, 1);
    }
  });
});

describe('strandMaterial', () => {
  const shading: HairShading = {
    rootPigment: [0.5, 0.8, 1.6], rootMelanin: 0.6, tipPigment: [0.4, 0.7, 1.7], tipMelanin: 0.3, specularTint: [1, 0.9, 0.8],
    roughness: 0.3, radialRoughness: 0.4, cuticleTilt: 2 * DEG, ior: 1.55, melaninVariation: 0.2, roughnessVariation: 0.3,
  };

  it('varies per strand, the same for the same seed every time', () => {
    expect(strandMaterial(shading, 17, 0.4)).toEqual(strandMaterial({ ...shading }, 17, 0.4));
    const all = Array.from({ length: 1000 }, (_, i) => strandMaterial(shading, i, 0));
    expect(new Set(all.map((m) => m.absorption[0])).size).toBeGreaterThan(990);
    // Melanin scaled by 1 +- 0.2 (Blender's Random Color), roughness by 1 +- 0.3, over most of those ranges.
    const melanin = all.map((m) => 1 - Math.exp(-m.absorption[0] / shading.rootPigment[0]));
    const rough = all.map((m) => m.roughness / shading.roughness);
    expect(Math.min(...melanin) / 0.6).toBeGreaterThanOrEqual(0.8 - 1e-9);
    expect(Math.min(...melanin) / 0.6).toBeLessThan(0.81);
    expect(Math.max(...melanin) / 0.6).toBeLessThanOrEqual(1.2 + 1e-9);
    expect(Math.max(...melanin) / 0.6).toBeGreaterThan(1.19);
    expect(Math.min(...rough)).toBeLessThan(0.71);
    expect(Math.max(...rough)).toBeGreaterThan(1.29);
    all.forEach((m) => expect(m.radialRoughness / 0.4).toBeCloseTo(m.roughness / 0.3, 9));
    // Melanin and roughness draw independently.
    const corr = melanin.reduce((s, v, i) => s + (v - 0.6) * (rough[i] - 1), 0) / 1000;
    expect(Math.abs(corr)).toBeLessThan(0.002);
  });

  it('without variation every strand is the settings, and the colour goes from root to tip', () => {
    const plain = { ...shading, melaninVariation: 0, roughnessVariation: 0 };
    const root = strandMaterial(plain, 3, 0), tip = strandMaterial(plain, 99, 1), mid = strandMaterial(plain, 5, 0.5);
    root.absorption.forEach((s, k) => expect(s).toBeCloseTo(-Math.log(0.4) * shading.rootPigment[k], 12));
    tip.absorption.forEach((s, k) => expect(s).toBeCloseTo(-Math.log(0.7) * shading.tipPigment[k], 12));
    mid.absorption.forEach((s, k) => expect(s).toBeCloseTo(-Math.log(1 - 0.45) * (shading.rootPigment[k] + shading.tipPigment[k]) / 2, 12));
    expect([root.roughness, root.radialRoughness, root.cuticleTilt, root.ior]).toEqual([0.3, 0.4, 2 * DEG, 1.55]);
    expect(root.specularTint).toEqual([1, 0.9, 0.8]);
  });
});

/** WGSL's layout rules for the types the uniform uses (WGSL spec, "Alignment and Size"). */
const WGSL_TYPES: Record<string, { align: number; size: number }> = {
  f32: { align: 4, size: 4 }, u32: { align: 4, size: 4 }, vec2f: { align: 8, size: 8 }, vec3f: { align: 16, size: 12 }, vec4f: { align: 16, size: 16 },
};
function wgslLayout(source: string, struct: string): { offsets: Record<string, number>; size: number } {
  const body = new RegExp(`struct ${struct} \\{([^}]*)\\}`).exec(source)?.[1];
  if (!body) throw new Error(`no struct ${struct}`);
  const offsets: Record<string, number> = {};
  let end = 0, align = 1;
  for (const [, name, type] of body.matchAll(/(\w+)\s*:\s*(\w+)/g)) {
    const t = WGSL_TYPES[type];
    const at = Math.ceil(end / t.align) * t.align;
    offsets[name] = at;
    end = at + t.size;
    align = Math.max(align, t.align);
  }
  return { offsets, size: Math.ceil(end / align) * align };
}

describe('packHairShading', () => {
  it('writes each field where WGSL\'s alignment rules put it in the HairShading struct', () => {
    const { offsets, size } = wgslLayout(HAIR_BSDF_WGSL, 'HairShading');
    expect(offsets).toEqual(HAIR_SHADING_LAYOUT);
    expect(size).toBe(HAIR_SHADING_BYTES);
    // Every field a different value, found at its offset; the padding stays zero.
    const u: HairShading = {
      rootPigment: [1, 2, 3], rootMelanin: 4, tipPigment: [5, 6, 7], tipMelanin: 8, specularTint: [9, 10, 11], roughness: 12,
      radialRoughness: 13, cuticleTilt: 14, ior: 15, melaninVariation: 16, roughnessVariation: 17,
    };
    const packed = packHairShading(u);
    expect(packed.byteLength).toBe(size);
    const seen = new Set<number>();
    for (const [key, at] of Object.entries(offsets)) {
      const v = u[key as keyof HairShading];
      (typeof v === 'number' ? [v] : v).forEach((x, k) => { expect(packed[at / 4 + k]).toBe(x); seen.add(at / 4 + k); });
    }
    packed.forEach((x, i) => { if (!seen.has(i)) expect(x).toBe(0); });
  });
});

describe('the render settings of the physical shading', () => {
  it('keep old requests: without melanin, hairBase and hairTip are converted and specular tints the highlight', () => {
    const s = resolveRenderSettings({ hairBase: [0.3, 0.2, 0.1], hairTip: [0.6, 0.5, 0.3], specular: [0.7, 0.64, 0.6] });
    expect(s.melanin).toBeUndefined();
    const u = hairShadingFromSettings(s);
    const root = strandMaterial({ ...u, melaninVariation: 0 }, 0, 0).absorption, tip = strandMaterial({ ...u, melaninVariation: 0 }, 0, 1).absorption;
    absorptionFromColor([0.3, 0.2, 0.1], s.radialRoughness).forEach((x, k) => expect(root[k]).toBeCloseTo(x, 5));
    absorptionFromColor([0.6, 0.5, 0.3], s.radialRoughness).forEach((x, k) => expect(tip[k]).toBeCloseTo(x, 5));
    u.specularTint.forEach((x) => expect(x).toBeCloseTo(2, 12));
    // The defaults are the physical highlight and Blender's fibre.
    const d = hairShadingFromSettings(resolveRenderSettings({}));
    expect(d.specularTint).toEqual([1, 1, 1]);
    expect([d.roughness, d.radialRoughness, d.cuticleTilt, d.ior]).toEqual([0.3, 0.3, 2 * DEG, 1.55]);
    expect(resolveRenderSettings({ melanin: 0.8 }).redness).toBe(1); // Blender's Melanin Redness
  });

  it('with melanin, the hair is that melanin and redness, root to tip', () => {
    const s = resolveRenderSettings({ melanin: 0.8, tipMelanin: 0.5, redness: 0.3, melaninVariation: 0 });
    const u = hairShadingFromSettings(s);
    sigmaOf(0.8, 0.3).forEach((x, k) => expect(strandMaterial(u, 1, 0).absorption[k]).toBeCloseTo(x, 10));
    sigmaOf(0.5, 0.3).forEach((x, k) => expect(strandMaterial(u, 1, 1).absorption[k]).toBeCloseTo(x, 10));
  });

  it('a colour asked for over a base with melanin is the colour', () => {
    const base = resolveRenderSettings({ melanin: 0.7, tipMelanin: 0.2 }, INTERACTIVE);
    const s = resolveRenderSettings({ hairBase: [0.5, 0.4, 0.3] }, base);
    expect([s.melanin, s.tipMelanin]).toEqual([undefined, undefined]);
    expect(resolveRenderSettings({ redness: 0.5 }, base).melanin).toBe(0.7);
  });

  it('refuse bad values naming the field', () => {
    const bad: [object, string][] = [
      [{ melanin: 1.2 }, 'melanin'], [{ melanin: 0.5, tipMelanin: -1 }, 'tipMelanin'], [{ tipMelanin: 0.5 }, 'tipMelanin'], [{ redness: '0.5' }, 'redness'],
      [{ roughness: 2 }, 'roughness'], [{ radialRoughness: NaN }, 'radialRoughness'], [{ cuticleTilt: 45 }, 'cuticleTilt'], [{ ior: 1 }, 'ior'],
      [{ melaninVariation: -0.1 }, 'melaninVariation'], [{ roughnessVariation: 1.5 }, 'roughnessVariation'],
    ];
    for (const [input, field] of bad) {
      let error: unknown;
      try { resolveRenderSettings(input as never, FINAL); } catch (e) { error = e; }
      expect(error).toBeInstanceOf(RenderSettingsError);
      expect((error as RenderSettingsError).field).toBe(field);
      expect((error as Error).message).toMatch(new RegExp(`^${field}: `));
    }
  });
});
