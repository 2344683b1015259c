/**
 * The rendered shading: the final renderer's interactive image of the view, with
 * the view's overlays (cursor, key hairs, scalp, tool) drawn on top. The
 * renderer keeps its own copy of the hair; during a stroke it is given the
 * strands that moved (the stroke's patches) only when it draws (sync), and
 * subdivides and uploads only those.
 */
import { DirectionalLight, type Group, type Object3D, type PerspectiveCamera, type Scene, type WebGLRenderer } from 'three';
import { HairRenderer } from '../../render/hair-renderer.ts';
import type { RenderSettings } from '../../render/render-settings.ts';
import type { HeadMesh } from '../../core/head-mesh.ts';
import type { HairMessage, HairPatchMessage } from '../../editor/editor-protocol.ts';

export class RenderedShading {
  private readonly renderer: HairRenderer;
  /** Patches the renderer has not been given yet, oldest first, and their points (floats). */
  private pending: HairPatchMessage[] = [];
  private pendingFloats = 0;
  /** Patched more than the whole hair holds (a long stroke in quick shading): the renderer is given this whole hair instead. */
  private whole: HairMessage | null = null;

  constructor(private readonly gl: WebGLRenderer) {
    this.renderer = new HairRenderer(gl);
  }

  setHead(head: HeadMesh): void { this.renderer.setHead(head); }

  /** New hair, given to the renderer now (it copies it: the view's buffers change under it). */
  setHair(points: Float32Array, offsets: Uint32Array): void {
    this.dropPending();
    this.renderer.setHair(points, offsets);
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
