/** What the render page (src/app/render-page.ts) is asked to draw, by `coif render`, the benchmark and the tests. */
import type { HairColour } from '../core/hair-colour.ts';
import type { RenderSettings } from './render-settings.ts';

/** The render engines: WebGPU compute splatting, the WebGL2 rasteriser, or WebGPU where the browser gives an adapter. */
export type RenderEngine = 'webgpu' | 'webgl' | 'auto';

export interface RenderRequest {
  preset?: 'final' | 'interactive';
  lights?: string;
  settings?: Partial<RenderSettings>;
  /**
   * The groom's colour (a style document's `colour`; absent: the style's own,
   * if any): each strand is drawn in its pigment, painted and varied, unless
   * `settings` give a colour of their own (colour-settings.ts's COLOUR_FIELDS).
   */
  colour?: HairColour;
  /** Strands wanted (default: the default density). */
  hairs?: number;
  style?: { name: string; text: string };
  /** The imported strands the style starts from (its `hair`), in the head frame: points and offsets as little-endian base64. */
  imported?: { points: string; offsets: string };
  /** Wait for each pass, so that pass times are their own. */
  timePasses?: boolean;
  /** Render the head alone. */
  bald?: boolean;
  /** Redraw the light maps even if the scene and lights are unchanged (a first frame). */
  freshMaps?: boolean;
  /** Which engine draws (default webgl, as before engines could be chosen); one that fails hands over to the other with a notice. */
  engine?: RenderEngine;
  /** Strands to draw as they are (head frame, cm, as `imported`), instead of grown hair: test scenes. */
  strands?: { points: string; offsets: string };
  /** A head other than the mannequin, drawn with `strands` (head frame, cm): its positions, normals and indices (u32) as little-endian base64. */
  head?: { positions: string; normals: string; indices: string };
  /** Leave the head out (a test scene of hair alone). */
  noHead?: boolean;
}
