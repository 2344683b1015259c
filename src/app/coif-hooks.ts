/**
 * `window.coif`: hooks for tests and scripting into the same editor the UI
 * drives. The type is the contract the browser tests are written against.
 */
import { Vector3 } from 'three';
import type { ModelParams } from '../core/params.ts';
import { STRAND_LOCKED, STRAND_SELECTED } from '../core/strand-flags.ts';
import type { HairMessage, HistoryState } from '../editor/editor-protocol.ts';
import type { KeeperState } from './work-keeper.ts';
import type { AppTool } from './toolbar-tools.ts';
import type { Viewport } from './viewport.ts';
import type { createInputDevices } from './input-devices.ts';

export interface CoifState {
  frames: number;
  hairFrames: number;
  /** Requests outstanding, or no hair yet. */
  busy: boolean;
  strands: number;
  nodes: number;
  head: string;
  error: string;
  params: ModelParams;
  history: HistoryState;
  tool: AppTool;
  symmetry: boolean;
  shading: 'quick' | 'rendered';
  /** The active tool's reach, cm. */
  radius: number;
  fullFrameMs: number;
  /** The work differs from what was last saved to (or opened from) a file. */
  unsaved: boolean;
  autosave: KeeperState;
}

/** Per strand: tip position (x, y, z) and polyline length, flattened; and strands selected and locked. */
export interface StrandStats { tips: number[]; lengths: number[]; selected: number; locked: number }

/** What the view answers about the hair it shows. */
export interface HairHooks {
  strandStats(): StrandStats;
  /** Per strand, the flags shown (src/core/strand-flags.ts). */
  viewportFlags(): number[];
  /** Points of strand i, as [x, y, z] triples (the style's). */
  strand(i: number): number[][];
  /** Points of strand i as the view shows it now (in motion with live physics), head frame; [] where it is not drawn. */
  shownStrand(i: number): number[][];
  /** The hair node nearest a head-frame point (the outermost hair there, for aiming a test's pointer). */
  nearestNode(x: number, y: number, z: number): number[];
  /** Where a head-frame point appears on the page (client pixels). */
  project(x: number, y: number, z: number): [number, number];
}

export type CoifHooks = HairHooks & ReturnType<typeof createInputDevices>['hooks'] & {
  state(): CoifState;
  setHairVisible(visible: boolean): void;
  loadHead(name: string, bytes: ArrayBuffer): void;
  loadStyle(name: string, text: string): void;
  setCamera(x: number, y: number, z: number): void;
  setParams(p: Partial<ModelParams>): void;
  /** The style document as saved (JSON text). */
  document(): string | null;
  /** Live physics: on, the hair in motion shown, the last moving answer's steps and times (ms), and how many moving answers came. */
  physics(): { on: boolean; moving: boolean; steps: number; stepMs: number; followMs: number; frames: number };
};

declare global {
  interface Window { coif: CoifHooks }
}

export function hairHooks(hair: () => HairMessage | null, viewport: Viewport): HairHooks {
  return {
    strandStats() {
      const h = hair();
      if (!h) return { tips: [], lengths: [], selected: 0, locked: 0 };
      const { points: p, offsets: o } = h, tips: number[] = [], lengths: number[] = [];
      for (let i = 0; i + 1 < o.length; i++) {
        let len = 0;
        for (let k = o[i] + 1; k < o[i + 1]; k++) len += Math.hypot(p[k * 3] - p[k * 3 - 3], p[k * 3 + 1] - p[k * 3 - 2], p[k * 3 + 2] - p[k * 3 - 1]);
        const t = (o[i + 1] - 1) * 3;
        tips.push(p[t], p[t + 1], p[t + 2]);
        lengths.push(len);
      }
      let selected = 0, locked = 0;
      for (const f of viewport.strandFlags ?? []) { if (f & STRAND_SELECTED) selected++; if (f & STRAND_LOCKED) locked++; }
      return { tips, lengths, selected, locked };
    },
    viewportFlags: () => Array.from(viewport.strandFlags ?? []),
    strand(i) {
      const h = hair();
      if (!h) return [];
      const out: number[][] = [];
      for (let k = h.offsets[i]; k < h.offsets[i + 1]; k++) out.push([h.points[k * 3], h.points[k * 3 + 1], h.points[k * 3 + 2]]);
      return out;
    },
    shownStrand(i) {
      const p = viewport.motionStrand(i);
      if (!p) return viewport.moving ? [] : this.strand(i);
      const out: number[][] = [];
      for (let k = 0; k < p.length; k += 3) out.push([p[k], p[k + 1], p[k + 2]]);
      return out;
    },
    nearestNode(x, y, z) {
      const h = hair();
      if (!h) return [];
      const p = h.points;
      let best = Infinity, at = 0;
      for (let i = 0; i < p.length; i += 3) {
        const d = (p[i] - x) ** 2 + (p[i + 1] - y) ** 2 + (p[i + 2] - z) ** 2;
        if (d < best) { best = d; at = i; }
      }
      return [p[at], p[at + 1], p[at + 2]];
    },
    project(x, y, z) {
      // The camera as it is now: moved since the last frame (setCamera, a view key), its matrices are not yet.
      viewport.camera.updateMatrixWorld();
      const p = viewport.headToWorld(new Vector3(x, y, z)).project(viewport.camera), r = viewport.renderer.domElement.getBoundingClientRect();
      return [r.left + ((p.x + 1) / 2) * r.width, r.top + ((1 - p.y) / 2) * r.height];
    },
  };
}
