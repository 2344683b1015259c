/**
 * What the app knows between the editor's replies: the parameters and tools the
 * user set, the hair and history the editor last sent, the requests in flight
 * and the document as last saved. One object, made by `startApp`; the worker
 * holds the real model, so this is the page's view of it.
 */
import { DEFAULT_PARAMS, type ModelParams } from '../core/params.ts';
import { defaultToolParams, TOOL_NAMES } from '../tools/tool-params.ts';
import { INTERACTIVE } from '../render/render-settings.ts';
import type { HairMessage, HistoryState, ScalpMessage } from '../editor/editor-protocol.ts';
import type { EditorTools } from './tool-panel.ts';
import type { HairColour } from './param-panel.ts';

export interface AppState {
  /** The parameters hair is grown with; the panel edits these. */
  params: ModelParams;
  colour: HairColour;
  tools: EditorTools;
  headName: string;
  /** The hair last sent by the editor (null while the first hair grows). */
  hair: HairMessage | null;
  history: HistoryState;
  scalp: ScalpMessage | null;
  /** The last operation and its time, for the status bar; the last error, shown until the next operation. */
  lastOp: string;
  lastError: string;
  /** Requests posted to the editor and answered: the app is busy while they differ. */
  sent: number;
  done: number;
  /** The style document as last saved to (or opened from) a file, or as grown fresh: replacing it loses nothing. */
  cleanDocument: string;
  /** Whether the hair was shown before the scalp tool hid it. */
  hairBeforeScalp: boolean;
  /** Live physics, for the status bar ('' while off). */
  physics: string;
}

export function createAppState(): AppState {
  return {
    params: { ...DEFAULT_PARAMS },
    colour: { base: [...INTERACTIVE.hairBase], tip: [...INTERACTIVE.hairTip] },
    tools: {
      tool: 'comb',
      params: Object.fromEntries(TOOL_NAMES.map((t) => [t, defaultToolParams(t)])) as EditorTools['params'],
      symmetry: false, regions: [], spots: [], invert: false, selectRadius: 2, isolate: null,
      braidParts: [['back left', 'top left'], ['nape', 'crown'], ['back right', 'top right']],
      scalp: { mode: 'add', region: 'auto', radius: 1.5 },
    },
    headName: 'mannequin',
    hair: null,
    history: { done: [], undone: [], fixed: 0 },
    scalp: null,
    lastOp: '',
    lastError: '',
    sent: 0,
    done: 0,
    cleanDocument: '',
    hairBeforeScalp: true,
    physics: '',
  };
}

export const isBusy = (s: AppState): boolean => s.sent !== s.done;

/** The work differs from what was last saved to a file (what a replacement would lose). */
export const hasUnsavedStyle = (s: AppState): boolean => !!s.hair?.document && s.hair.document !== s.cleanDocument;

/** The status bar's line. */
export function statusLine(s: AppState, frameMs: number, autosave: string): string {
  if (!s.hair) return `${s.headName} · growing hair…`;
  const strands = s.hair.offsets.length - 1, nodes = s.hair.points.length / 3, keys = s.hair.keyOffsets.length - 1;
  return `${s.headName} · ${strands.toLocaleString('en')} strands · ${keys.toLocaleString('en')} key hairs · ${nodes.toLocaleString('en')} nodes · frame ${frameMs.toFixed(0)} ms${s.physics ? ` · ${s.physics}` : ''}${s.lastOp ? ` · ${s.lastOp}` : ''}${isBusy(s) ? ' · working…' : ''}${autosave ? ` · ${autosave}` : ''}`;
}
