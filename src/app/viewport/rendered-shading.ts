/**
 * The rendered shading: the final renderer's interactive image of the view, with
 * the view's overlays (cursor, key hairs, scalp, tool) drawn on top. The
 * renderer keeps its own copy of the hair; during a stroke it is given the hair
 * only when it draws (sync), as copying and rebuilding per sample would cost the stroke its pace.
 */
import { DirectionalLight, type Group, type Object3D, type PerspectiveCamera, type Scene, type WebGLRenderer } from 'three';
import { HairRenderer } from '../../render/hair-renderer.ts';
import type { RenderSettings } from '../../render/render-settings.ts';
import type { HeadMesh } from '../../core/head-mesh.ts';
import type { HairMessage } from '../../editor/editor-protocol.ts';

export class RenderedShading {
  private readonly renderer: HairRenderer;
  /** The hair the renderer has not been given yet. */
  private pending: HairMessage | null = null;

  constructor(private readonly gl: WebGLRenderer) {
    this.renderer = new HairRenderer(gl);
  }

  setHead(head: HeadMesh): void { this.renderer.setHead(head); }

  /** New hair, given to the renderer now (a copy: the view's buffers change under it). */
  setHair(points: Float32Array, offsets: Uint32Array): void {
    this.pending = null;
    this.renderer.setHair(points.slice(), offsets);
  }

  /** `hair` changed in place (a stroke's patch): the renderer gets it at its next sync. */
  hairChanged(hair: HairMessage): void { this.pending = hair; }

  /** Gives the renderer the hair as it is now, and returns it (for a final render on the view's canvas). */
  sync(): HairRenderer {
    if (this.pending) this.setHair(this.pending.points, this.pending.offsets);
    return this.renderer;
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
