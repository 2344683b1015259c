/**
 * The history the panel lists, across regrowths: a regrowth (a scalp edit,
 * new parameters) makes a new session with a fresh history, so the steps an
 * undo can reach are those of the sessions before it (each up to where it was
 * regrown), each regrowth between them as a step, then the current session's,
 * and, for redo, those of the sessions an undo left.
 */
import type { PreparedHead } from '../core/hair-model.ts';
import type { HistoryStep } from '../style/history.ts';
import { operationLabel } from '../style/operation-label.ts';
import type { SessionStep, StyleSession } from '../style/style-session.ts';
import type { HistoryState } from './editor-protocol.ts';

/**
 * A session, the head it was prepared on, how many steps it had done when a
 * regrowth made it (`base`: an undo there goes to the session before) or when
 * it was left (`at`: for a session left by a regrowth, its done steps then; for
 * one an undo left, the done steps of the session before it at which a redo
 * comes back to it), and the regrowth that made it (`label`; '' for none).
 */
export interface Regrown { session: StyleSession; prepared: PreparedHead; base: number; at: number; label: string }

const stepLabel = (s: SessionStep) => ('label' in s ? s.label : operationLabel(s));
const redoLabel = (s: HistoryStep) => ('label' in s ? s.label : operationLabel(s.operation));

/**
 * `earlier`: the sessions an undo goes back through, oldest first; `here`: the
 * current one (`at` unused); `later`: those a redo comes forward to, the next last.
 */
export function historyState(earlier: readonly Regrown[], here: Regrown, later: readonly Regrown[]): HistoryState {
  const done: string[] = [];
  [...earlier, here].forEach((r, i) => {
    // The first session's steps are all its own (the regrowth that made it is beyond reach); a later one's replay those before.
    if (i > 0) done.push(r.label);
    const steps = r.session.done, end = r === here ? steps.length : r.at;
    for (let k = i > 0 ? r.base : 0; k < end; k++) done.push(stepLabel(steps[k]));
  });
  const undone: string[] = [];
  for (let j = later.length, s = here.session; ; j--) {
    const next = j > 0 ? later[j - 1] : undefined;
    const redo = s.history.redoSteps();
    // A redo goes into the next regrowth once the session is back where it was left, before any steps it kept beyond.
    for (const step of redo.slice(0, next ? Math.max(0, next.at - s.done.length) : redo.length)) undone.push(redoLabel(step));
    if (!next) break;
    undone.push(next.label);
    s = next.session;
  }
  const first = (earlier[0] ?? here).session;
  return { done, undone, fixed: first.done.length - first.history.undoCount };
}
