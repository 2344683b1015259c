/**
 * The hair as the view draws it: the strands as shaded lines (with their flags,
 * wisp tints and levels of detail) and the key hairs, in the head frame (cm),
 * and what the picker needs of them: the key hairs' nodes and which wisps are hidden.
 * With the style's colour, each strand is drawn in its own (src/core/hair-colour.ts).
 * While live physics moves the hair, a share of the strands in motion is drawn
 * instead of the style's strands, which stay as they are (the picker keeps to them).
 */
import { BufferAttribute, BufferGeometry, type Color, type Group, LineBasicMaterial, LineSegments } from 'three';
import { createHairLines, createHairMaterial, lineColour, moveHairGeometry, patchHairGeometry, patchStrandColours, sameLayout, setStrandColours, setStrandFlags, setWispTints } from '../../render/hair-lines.ts';
import { STRAND_HIDDEN, STRAND_SELECTED } from '../../core/strand-flags.ts';
import { paintDab, paintedPigments, pointColours, strandPointColours, variedPigments, type HairColour, type StrandPigments } from '../../core/hair-colour.ts';
import type { RenderSettings } from '../../render/render-settings.ts';
import type { HairMessage, HairPatchMessage } from '../../editor/editor-protocol.ts';

export class HairDrawables {
  private readonly material = createHairMaterial();
  private readonly keyMaterial = new LineBasicMaterial({ color: 0x7fd4ff, depthTest: false, transparent: true, opacity: 0.85 });
  private lines: LineSegments | null = null;
  private keys: LineSegments | null = null;
  private offsets: Uint32Array = new Uint32Array(1);
  private wispOffsets: Uint32Array = new Uint32Array(1);
  /** Key hair w (one per wisp): nodes keyOffsets[w] .. keyOffsets[w + 1] - 1 of keyPoints (xyz, head frame). */
  keyPoints: Float32Array = new Float32Array(0);
  keyOffsets: Uint32Array = new Uint32Array(1);
  /** Per wisp: 1 where its strands are hidden (another region isolated), so its key hair is not picked. */
  hiddenWisps: Uint8Array = new Uint8Array(0);
  /** The strand flags shown (src/core/strand-flags.ts). */
  flags: Uint8Array | null = null;
  /** Some strands are selected or hidden: shown in quick shading, which draws the flags. */
  flagged = false;
  keyHairsVisible = false;
  /** The hair in motion: every stride-th strand, with their offsets in its own points. */
  private motion: { lines: LineSegments; stride: number; offsets: Uint32Array } | null = null;
  /** The style's colour as drawn: each point's linear RGB, and the painted pigment it came from, for the strands rooted at `roots`. */
  private colour: { colour: HairColour; roots: Float32Array; painted: StrandPigments; points: Float32Array } | null = null;

  constructor(private readonly parent: Group) {}

  get loaded(): boolean { return this.lines !== null; }
  /** The hair in motion is drawn, not the style's strands. */
  get moving(): boolean { return this.motion !== null; }

  /**
   * The hair in motion (live physics): strands 0, stride, 2 stride… of the
   * hair's layout, their points one after another; null: the style's strands
   * again. Points that do not fit the layout (sent for hair since replaced) are ignored.
   */
  setMotion(points: Float32Array | null, stride: number): void {
    if (this.motion && (!points || this.motion.stride !== stride)) this.dropMotion();
    if (!points || !this.lines) return;
    const m = this.motion;
    if (m) {
      if (points.length === m.offsets[m.offsets.length - 1] * 3) moveHairGeometry(m.lines.geometry, points, m.offsets);
      return;
    }
    const offsets = everyNth(this.offsets, stride);
    if (points.length !== offsets[offsets.length - 1] * 3) return;
    const lines = createHairLines(points, offsets, this.material);
    this.motion = { lines, stride, offsets };
    this.motionFlags();
    setWispTints(lines.geometry, offsets, this.wispOffsets.map((s) => Math.ceil(s / stride)));
    if (this.colour) setStrandColours(lines.geometry, this.material, everyNthPoints(this.colour.points, this.offsets, stride, 3));
    this.parent.add(lines);
  }

  /** Strand i's points in motion (a copy), or null where it is not moving or not among the strands drawn. */
  motionStrand(i: number): Float32Array | null {
    const m = this.motion;
    if (!m || i % m.stride !== 0) return null;
    const k = i / m.stride, p = m.lines.geometry.getAttribute('position').array as Float32Array;
    return p.slice(m.offsets[k] * 3, m.offsets[k + 1] * 3);
  }

  private dropMotion(): void {
    if (!this.motion) return;
    this.parent.remove(this.motion.lines);
    this.motion.lines.geometry.dispose();
    this.motion = null;
  }

  private motionFlags(): void {
    const m = this.motion, flags = this.flags;
    if (m && flags) setStrandFlags(m.lines.geometry, m.offsets, Uint8Array.from({ length: m.offsets.length - 1 }, (_, k) => flags[k * m.stride]));
  }

  /** The whole hair; the buffers are kept where the strand layout is the same. */
  set(msg: HairMessage): void {
    this.dropMotion();
    const lines = this.lines;
    if (lines && sameLayout(this.offsets, msg.offsets)) {
      moveHairGeometry(lines.geometry, msg.points, msg.offsets);
    } else {
      if (lines) { this.parent.remove(lines); lines.geometry.dispose(); }
      this.lines = createHairLines(msg.points, msg.offsets, this.material);
      this.parent.add(this.lines);
      this.offsets = msg.offsets;
    }
    this.wispOffsets = msg.wispOffsets;
    setWispTints(this.lines!.geometry, msg.offsets, msg.wispOffsets);
    this.setFlags(msg.flags);
    this.setKeyHairs(msg.keyPoints, msg.keyOffsets);
    this.setStyleColour(msg.colour, msg.points, msg.offsets);
  }

  /**
   * Draws each strand in `colour` (the style's; undefined: the one colour of
   * setColour). Painted pigment is kept while the colour and the roots stay the
   * same, so a colour that only adds dabs paints just those.
   */
  setStyleColour(colour: HairColour | undefined, points: Float32Array, offsets: Uint32Array): void {
    if (!this.lines) return;
    if (!colour) {
      this.colour = null;
      setStrandColours(this.lines.geometry, this.material, null);
      return;
    }
    const roots = new Float32Array((offsets.length - 1) * 3);
    for (let s = 0; s + 1 < offsets.length; s++) roots.set(points.subarray(offsets[s] * 3, offsets[s] * 3 + 3), s * 3);
    const was = this.colour, dabs = colour.paint ?? [], had = was?.colour.paint ?? [];
    // The pigment painted so far holds where the colour only adds dabs (the variation comes after the paint).
    const kept = was && samePigment(was.colour, colour) && sameArray(was.roots, roots) && dabs.length >= had.length && JSON.stringify(dabs.slice(0, had.length)) === JSON.stringify(had) ? was : null;
    if (kept && dabs.length === had.length && kept.colour.variation === colour.variation && kept.colour.seed === colour.seed) {
      if (!this.lines.geometry.getAttribute('strandColour')) setStrandColours(this.lines.geometry, this.material, kept.points);
      return;
    }
    if (kept && kept.colour.variation === colour.variation && kept.colour.seed === colour.seed) {
      // Only dabs were added (a stroke being painted): only the strands they touch are coloured again.
      const changed = [...new Set(dabs.slice(had.length).flatMap((dab) => paintDab(kept.painted, points, offsets, dab)))];
      const varied = variedPigments(kept.painted, colour.variation, colour.seed);
      for (const s of changed) strandPointColours(varied, offsets, s, kept.points);
      kept.colour = structuredClone(colour);
      patchStrandColours(this.lines.geometry, offsets, kept.points, changed);
      return;
    }
    const painted = kept ? kept.painted : paintedPigments(colour, points, offsets);
    const colours = pointColours(variedPigments(painted, colour.variation, colour.seed), offsets);
    this.colour = { colour: structuredClone(colour), roots, painted, points: colours };
    setStrandColours(this.lines.geometry, this.material, colours);
  }

  /** Some strands moved during a stroke (see patchHairGeometry); `hair` is the message they are patched into too. */
  patch(hair: HairMessage, msg: HairPatchMessage): void {
    if (!this.lines) return;
    patchHairGeometry(this.lines.geometry, this.offsets, hair.points, msg.strands, msg.points);
    this.patchKeyHairs(msg.wisps, msg.keyPoints);
  }

  /** The key hairs of some wisps moved: their points are written over, in place, and only those are uploaded. */
  private patchKeyHairs(wisps: Uint32Array, points: Float32Array): void {
    const kp = this.keyPoints, ko = this.keyOffsets;
    const position = this.keys?.geometry.getAttribute('position') as BufferAttribute | undefined;
    let at = 0;
    for (let k = 0; k < wisps.length; k += 2) {
      const a = ko[wisps[k]] * 3, b = ko[wisps[k] + wisps[k + 1]] * 3;
      kp.set(points.subarray(at, at + b - a), a);
      position?.addUpdateRange(a, b - a);
      at += b - a;
    }
    if (position) position.needsUpdate = true;
  }

  setFlags(flags: Uint8Array): void {
    this.flags = flags;
    this.hiddenWisps = hiddenWisps(flags, this.wispOffsets);
    this.flagged = flags.some((f) => (f & (STRAND_SELECTED | STRAND_HIDDEN)) !== 0);
    if (this.lines) setStrandFlags(this.lines.geometry, this.offsets, flags);
    this.motionFlags();
  }

  /** Shows the strands, all of them or (`stride` > 1) every stride-th (see LOD_STRIDES), or hides them. */
  show(visible: boolean, stride = 1): void {
    if (!this.lines) return;
    if (this.motion) this.motion.lines.visible = visible;
    this.lines.visible = visible && !this.motion;
    const counts = this.lines.geometry.userData.lodCount as Record<number, number>;
    this.lines.geometry.setDrawRange(0, stride > 1 ? counts[stride] : Infinity);
  }

  setKeyHairsVisible(v: boolean): void {
    this.keyHairsVisible = v;
    if (this.keys) this.keys.visible = v;
  }

  /** The quick lines' colour where the style has none: the display average of root and tip (linear light). */
  setColour(base: RenderSettings['hairBase'], tip: RenderSettings['hairTip']): void {
    const mid = base.map((b, i) => lineColour((b + tip[i]) / 2)) as [number, number, number];
    (this.material.uniforms.color.value as Color).setRGB(...mid);
  }

  get wispColours(): boolean { return this.material.uniforms.showWisps.value === 1; }
  set wispColours(v: boolean) { this.material.uniforms.showWisps.value = v ? 1 : 0; }

  /** The drawables the rendered shading keeps on top of its image. */
  get overlays(): (LineSegments | null)[] { return [this.keys]; }

  private setKeyHairs(points: Float32Array, offsets: Uint32Array): void {
    this.keyPoints = points;
    this.keyOffsets = offsets;
    if (this.keys) { this.parent.remove(this.keys); this.keys.geometry.dispose(); }
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(points, 3));
    const index = new Uint32Array(2 * (offsets[offsets.length - 1] - (offsets.length - 1)));
    let k = 0;
    for (let s = 0; s + 1 < offsets.length; s++) for (let i = offsets[s]; i + 1 < offsets[s + 1]; i++) { index[k++] = i; index[k++] = i + 1; }
    g.setIndex(new BufferAttribute(index, 1));
    this.keys = new LineSegments(g, this.keyMaterial);
    this.keys.renderOrder = 2;
    this.keys.frustumCulled = false;
    this.keys.visible = this.keyHairsVisible;
    this.parent.add(this.keys);
  }
}

/** The offsets of strands 0, stride, 2 stride… of `offsets`, their points one after another. */
export function everyNth(offsets: Uint32Array, stride: number): Uint32Array {
  const n = Math.ceil((offsets.length - 1) / stride), out = new Uint32Array(n + 1);
  for (let k = 0; k < n; k++) out[k + 1] = out[k] + offsets[k * stride + 1] - offsets[k * stride];
  return out;
}

/** The values (`width` a point) of strands 0, stride, 2 stride… of `offsets`, one strand after another. */
function everyNthPoints(values: Float32Array, offsets: Uint32Array, stride: number, width: number): Float32Array {
  const kept = everyNth(offsets, stride), out = new Float32Array(kept[kept.length - 1] * width);
  for (let k = 0; k + 1 < kept.length; k++) out.set(values.subarray(offsets[k * stride] * width, offsets[k * stride + 1] * width), kept[k] * width);
  return out;
}

/** The same pigment before paint and variation. */
const samePigment = (a: HairColour, b: HairColour) =>
  a.melanin === b.melanin && a.redness === b.redness && a.tipMelanin === b.tipMelanin && a.tipRedness === b.tipRedness;
const sameArray = (a: Float32Array, b: Float32Array) => a.length === b.length && a.every((v, i) => v === b[i]);

/** Per wisp (strands wispOffsets[w] .. wispOffsets[w + 1] - 1): 1 where its strands are hidden; a wisp's strands share their flags. */
export function hiddenWisps(flags: Uint8Array, wispOffsets: Uint32Array): Uint8Array {
  const out = new Uint8Array(Math.max(0, wispOffsets.length - 1));
  for (let w = 0; w < out.length; w++) if (wispOffsets[w] < wispOffsets[w + 1] && flags[wispOffsets[w]] & STRAND_HIDDEN) out[w] = 1;
  return out;
}
