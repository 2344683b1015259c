/**
 * The rendered shading: the final renderer's interactive image of the view, with
 * the view's overlays (cursor, key hairs, scalp, tool) drawn on top. The
 * renderer keeps its own copy of the hair; during a stroke it is given the
 * strands that moved (the stroke's patches) only when it draws (sync), and
 * subdivides and uploads only those. The hair is drawn in the style's colour,
 * each strand its own pigment (painted and varied), as the quick lines are;
 * a patched strand keeps its pigment (a stroke leaves the roots where they are).
 */
import { DirectionalLight, type Group, type Object3D, type PerspectiveCamera, type Scene, type WebGLRenderer } from 'three';
import { HairRenderer } from '../../render/hair-renderer.ts';
import type { RenderSettings } from '../../render/render-settings.ts';
import type { HeadMesh } from '../../core/head-mesh.ts';
import { strandPigments, type HairColour } from '../../core/hair-colour.ts';
import type { HairMessage, HairPatchMessage } from '../../editor/editor-protocol.ts';

export class RenderedShading {
  private readonly renderer: HairRenderer;
  /** Patches the renderer has not been given yet, oldest first, and their points (floats). */
  private pending: HairPatchMessage[] = [];
  private pendingFloats = 0;
  /** Patched more than the whole hair holds (a long stroke in quick shading): the renderer is given this whole hair instead. */
  private whole: HairMessage | null = null;
  /** A colour to give the renderer at its next sync, on this hair (painting: only the last of a stroke's previews is computed). */
  private recolour: { colour: HairColour | undefined; hair: HairMessage } | null = null;

  constructor(private readonly gl: WebGLRenderer) {
    this.renderer = new HairRenderer(gl);
  }

  setHead(head: HeadMesh): void { this.renderer.setHead(head); }

  /** New hair in the style's `colour` (undefined: the settings' one colour), given to the renderer now (it copies it: the view's buffers change under it). */
  setHair(points: Float32Array, offsets: Uint32Array, colour?: HairColour): void {
    this.dropPending();
    this.recolour = null;
    this.renderer.setHair(points, offsets, colour ? strandPigments(colour, points, offsets) : null);
  }

  /** The style's colour changed (a preview while it is edited) on `hair`, the view's: the renderer gets it at its next sync. */
  setColour(colour: HairColour | undefined, hair: HairMessage): void {
    this.recolour = { colour, hair };
  }

  /** Some strands of `hair` moved (a stroke's patch, already written into `hair`): the renderer gets them at its next sync. */
  patch(hair: HairMessage, msg: HairPatchMessage): void {
    if (this.whole) return;
    this.pending.push(msg);
    this.pendingFloats += msg.points.length;
    // Kept patches never hold more than the hair itself.
    if (this.pendingFloats > hair.points.length) { this.dropPending(); this.whole = hair; }
  }

  /** Gives the renderer the hair as it is now, and returns it (for a final render on the view's canvas). */
  sync(): HairRenderer {
    // The layout is the renderer's: it takes the strands that differ.
    if (this.whole) this.renderer.setHair(this.whole.points, this.whole.offsets);
    for (const p of this.pending) this.renderer.patchHair(p.strands, p.points);
    this.dropPending();
    if (this.recolour) {
      // The view's hair, patches and all: the renderer takes the strands whose points or pigment differ.
      const { colour, hair } = this.recolour;
      this.renderer.setHair(hair.points, hair.offsets, colour ? strandPigments(colour, hair.points, hair.offsets) : null);
      this.recolour = null;
    }
    return this.renderer;
  }

  private dropPending(): void {
    this.pending = [];
    this.pendingFloats = 0;
    this.whole = null;
  }

  /** Draws the interactive image of `settings`, then `overlays` (and the lights) of the scene over it. */
  present(settings: RenderSettings, scene: Scene, model: Group, camera: PerspectiveCamera, overlays: (Object3D | null)[]): void {
    this.sync().present(settings);
    const autoClear = this.gl.autoClear;
    this.gl.autoClear = false;
    const shown = [...scene.children, ...model.children].filter((c) => c.visible && c !== model);
    for (const c of shown) c.visible = overlays.includes(c) || c instanceof DirectionalLight;
    const background = scene.background;
    scene.background = null;
    this.gl.render(scene, camera);
    scene.background = background;
    for (const c of shown) c.visible = true;
    this.gl.autoClear = autoClear;
  }
}
