/**
 * Messages between the app and its editor worker, which holds the head and the
 * style session (hair, tools, history) so that regrowing strands never stalls the UI.
 */
import type { ModelParams } from '../core/params.ts';
import type { GrowthDirections } from '../core/growth-direction.ts';
import type { Vec3 } from '../core/vec3.ts';
import type { Operation } from '../style/operation.ts';
import type { StrokeSettings } from '../tools/stroke.ts';
import type { ToolSample } from '../tools/tool-sample.ts';
import type { RegionName, SelectionSpec } from '../tools/selection.ts';
import type { ExportedFile, GroomExportOptions } from '../io/groom-export.ts';
import type { Axes } from '../core/axes.ts';
import type { ToolParams } from '../tools/tool-params.ts';
import type { MotionBakeOptions } from './motion-bake.ts';
import type { Modifier } from '../tools/modifiers/modifier-params.ts';
import type { HairColour } from '../core/hair-colour.ts';

/** Hair a dab that leaves the scalp bare must leave: locked hair, and hair outside `selection` where one is given. */
export interface KeepHair { selection?: SelectionSpec }

export type ToWorker =
  /** The mannequin with fresh hair, or with the hair of `style` (a restored autosave). */
  | { type: 'init'; params: ModelParams; style?: StyleText; hair?: HairFileText }
  | { type: 'loadHead'; name: string; bytes: ArrayBuffer; params: ModelParams; style?: StyleText; hair?: HairFileText }
  /** Strands from another tool as the start of a fresh style on this head (see StyleSession.importHair). */
  | { type: 'importHair'; hair: HairFileText; params: ModelParams }
  /** Fresh hair on the current head. */
  | { type: 'new'; params: ModelParams }
  | { type: 'open'; style: StyleText }
  /** The same operations on hair grown with other parameters. */
  | { type: 'params'; params: ModelParams }
  | { type: 'strokeBegin'; settings: StrokeSettings }
  | { type: 'strokeSample'; sample: ToolSample }
  | { type: 'strokeEnd'; commit: boolean }
  | { type: 'apply'; operation: Operation }
  /** Curl or fluff the whole selection at once (see selectionStroke). */
  | { type: 'applyToSelection'; settings: StrokeSettings & { tool: 'curler' | 'fluff' } }
  /** The style's modifier list, replaced as one undoable step; `merge`: joins the last step when it changed the same (a slider dragged). */
  | { type: 'modifiers'; modifiers: Modifier[]; merge?: boolean }
  /** The style's colour (src/core/hair-colour.ts), kept in its document beside the operations; null: none. */
  | { type: 'colour'; colour: HairColour | null }
  | { type: 'undo' }
  | { type: 'redo' }
  /** Undo or redo until `done` operations are applied. */
  | { type: 'goto'; done: number }
  /**
   * A dab of the scalp brush: hair grows there, or not, or in another region; the hair regrows.
   * `joins`: the dab goes on the drag of the dab before it, with nothing between: the drag is one step of the history.
   */
  | { type: 'scalpPaint'; mode: 'add' | 'remove' | 'region'; centre: Vec3; radius: number; region?: number; keep?: KeepHair; joins?: boolean }
  /** A region's hair leans toward `dir` (head frame), and regrows. */
  | { type: 'scalpGrowth'; region: number; dir: Vec3 }
  /** A parting line drawn on the scalp (head frame): hair near it flows away from it, and regrows; or all parts removed. */
  | { type: 'scalpPart'; points: Vec3[]; reach: number }
  | { type: 'scalpPartsClear' }
  /** Back to the hair area and growth Coif proposes for this head. */
  | { type: 'scalpReset' }
  /** The selection to highlight and the region shown alone, if any (strand flags). */
  | { type: 'select'; selection: SelectionSpec | undefined; isolate: RegionName | null }
  /** The groom as interchange files named after `base` (see exportGroom). */
  | { type: 'export'; base: string; options: GroomExportOptions }
  /**
   * The groom's hair moving through a head motion, as animated Alembic named
   * after `base` (see bakeAlembic): answered with bakeProgress after each
   * frame, then exported. `id`: increasing from bake to bake, for cancelBake.
   */
  | { type: 'bake'; id: number; base: string; options: MotionBakeOptions }
  /** Live physics on or off (see LivePhysics): either way the next pose starts from rest. */
  | { type: 'physics'; on: boolean };

/**
 * The head's pose for live physics, once a frame while it is on: not queued
 * behind the requests and not answered `done`, but with one HairMotionMessage.
 */
export interface PoseMessage {
  type: 'pose';
  /** World from head, [x, y, z, w]. */
  q: [number, number, number, number];
  /** The page's performance.now(), ms. */
  time: number;
  /** Every stride-th strand is followed: the view's level of detail while it moves. */
  stride: number;
  /** The dryer blowing (held down, stroking or not): its nozzle in the head frame and its parameters. */
  wind?: { sample: ToolSample; params: ToolParams<'dryer'> };
}

/** Stops bake `id` (it fails as cancelled), beside the requests as a pose is, so also while it waits behind them. */
export interface CancelBakeMessage { type: 'cancelBake'; id: number }

export interface StyleText { name: string; text: string }

/** A strand file (cyHair, .data, Alembic, PLY, USD, OBJ) and how to read its coordinates. */
export interface HairFileText {
  name: string;
  bytes: ArrayBuffer;
  units: 'auto' | 'cm' | 'm' | 'mm';
  axes: Axes;
  /** The head file the strands were made on: they are fitted as it is fitted to the head frame (units then do not apply). */
  madeOn?: { name: string; bytes: ArrayBuffer };
}

export interface HeadMessage {
  type: 'head';
  name: string;
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

/** What the history panel shows: every step undo or redo reaches, in order (operations, scalp edits and other regrowths, modifier and colour changes). */
export interface HistoryState {
  done: string[];
  /** Redoable, the next one first. */
  undone: string[];
  /** Steps at the start that can no longer be undone (beyond the history's limit). */
  fixed: number;
}

export interface HairMessage {
  type: 'hair';
  points: Float32Array;
  offsets: Uint32Array;
  keyPoints: Float32Array;
  keyOffsets: Uint32Array;
  /** Strands of wisp w: wispOffsets[w] .. wispOffsets[w + 1] - 1. */
  wispOffsets: Uint32Array;
  /** Per strand, the flags of src/core/strand-flags.ts. */
  flags: Uint8Array;
  params: ModelParams;
  history: HistoryState;
  /** The style starts from imported hair (a strand file), not grown hair. */
  imported: boolean;
  /** The style's modifiers, in order: `points` are the strands with them applied. */
  modifiers: Modifier[];
  /** The style's colour, where it has one. */
  colour?: HairColour;
  /** The style document, for autosave; absent while a stroke is still going. */
  document?: string;
  /** What made this hair ('grow', 'stroke', 'undo', ...) and how long it took, ms (a stroke: per sample, on average). */
  cause: string;
  ms: number;
}

/**
 * New positions for some strands during a stroke, the strand layout unchanged:
 * strand ranges as (first, count) pairs and their points, one after another;
 * and the same for the key hairs of the wisps they belong to (key hair w is wisp w's).
 */
export interface HairPatchMessage {
  type: 'hairPatch';
  strands: Uint32Array;
  points: Float32Array;
  wisps: Uint32Array;
  keyPoints: Float32Array;
  ms: number;
}

/**
 * The answer to a pose: with `moving`, the hair in motion is shown, and
 * `points` (when the hair moved since the last answer) are strands 0, stride,
 * 2 stride… one after another in the hair's layout; without, the style's own strands are shown.
 */
export interface HairMotionMessage {
  type: 'hairMotion';
  moving: boolean;
  stride: number;
  points: Float32Array | null;
  /** Simulation steps taken, and the time of the steps and of the follow, ms. */
  ms: { steps: number; stepMs: number; followMs: number };
}

/** The hair area (triangles of the head, ascending, with their regions) and growth directions the hair grows from. */
export interface ScalpMessage { type: 'scalp'; triangles: Uint32Array; regions: Uint8Array; growth: GrowthDirections }

/** Only the strand flags changed (a new selection). */
export interface FlagsMessage { type: 'flags'; flags: Uint8Array }

export interface ErrorMessage {
  type: 'error';
  /** What was asked when it failed ('open', 'loadHead', 'stroke', ...). */
  during: ToWorker['type'];
  message: string;
}

/** The files of an export, to download. */
export interface ExportedMessage { type: 'exported'; files: ExportedFile[]; ms: number }

/** Frames of a bake done so far, of `frames`. */
export interface BakeProgressMessage { type: 'bakeProgress'; frame: number; frames: number }

/** One request handled (or failed): the app is busy while requests are outstanding. */
export interface DoneMessage { type: 'done' }

export type FromWorker = HeadMessage | HairMessage | HairPatchMessage | HairMotionMessage | ScalpMessage | FlagsMessage | ExportedMessage | BakeProgressMessage | ErrorMessage | DoneMessage;
