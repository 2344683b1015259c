/**
 * The editor's engine, DOM-free: the current head and the style session on it,
 * the scalp being drafted, the selection shown and the live stroke. It answers
 * the app's requests (editor-protocol.ts) one at a time, in order: every
 * request either completes or leaves all of it as it was (a bad file, a head
 * that fails to load, a failing stroke), and every change is answered with the
 * new hair, the history and, once the change is whole, the style document.
 */
import { createMannequin } from '../core/mannequin.ts';
import { measureLandmarks } from '../core/head-frame.ts';
import { prepareHead, type PreparedHead } from '../core/hair-model.ts';
import { DEFAULT_PARAMS, resolveParams } from '../core/params.ts';
import { HeadFileError, parseHeadFile } from '../io/head-file.ts';
import { exportGroom } from '../io/groom-export.ts';
import { StyleSession, type ImportedHair, type LiveStroke } from '../style/style-session.ts';
import { selectionStroke } from '../tools/selection-stroke.ts';
import type { PoseMessage, ToWorker } from './editor-protocol.ts';
import { LivePhysics } from './live-physics.ts';
import { bakeAlembic } from './motion-bake.ts';
import { modifiersShaper } from '../tools/modifier-stack.ts';
import { regrowthLabel, type Regrowth } from '../style/operation-label.ts';
import { RequestQueue } from './request-queue.ts';
import { ScalpDraft } from './scalp-draft.ts';
import { historyState, type Regrown } from './history-state.ts';
import { sendFlags, sendHair, sendHead, sendScalp, sendStrokeHair, type Send, type View } from './hair-messages.ts';
import { prepareFor, readHair, startImported, startSession, type Started } from './session-start.ts';

/** Regrowths an undo can go back through (each keeps a whole groom). */
const MAX_EARLIER = 3;

/** A stroke in progress: time spent applying its samples (ms), and how many. */
interface Stroke { live: LiveStroke; tool: string; ms: number; samples: number }

export class EditorEngine {
  private readonly mannequin = createMannequin();
  private readonly reference = measureLandmarks(this.mannequin.positions);
  /** The head as proposed, before the session's own scalp edit (that is in its document). */
  private prepared: PreparedHead | null = null;
  private headFile: string | undefined;
  /** The strand file the current style starts from, in the head frame; null for grown hair. */
  private hairFile: ImportedHair | null = null;
  private current: StyleSession | null = null;
  private stroke: Stroke | null = null;
  private view: View = { selection: undefined, isolate: null };
  private readonly scalp = new ScalpDraft();
  /**
   * Sessions replaced by a regrowth that starts a fresh history (a scalp edit,
   * new parameters), newest last, with the head each was prepared on: an undo
   * past a session's first step goes back to the one before; `later` holds what
   * such undos left, for redo, until the next edit.
   */
  private readonly earlier: Regrown[] = [];
  private later: Regrown[] = [];
  /** The current session's done steps when a regrowth made it: the regrowth is the step before them; and its name. */
  private base = 0;
  private madeBy = '';
  /**
   * The session was made by a regrowth from dabs, and nothing came after
   * them: a drag's later dabs (`joins`) regrow into it, one step with it. With
   * `draftJoins`: every dab drafted since then goes on that drag.
   */
  private dragOpen = false;
  private draftJoins = true;
  /** What the regrowths of the open drag changed, for its name. */
  private dragChanges: Regrowth[] = [];
  /** Live physics, while the app has it on. */
  private physics: LivePhysics | null = null;
  /** Bakes up to this id are to stop (ids increase). */
  private cancelledBakes = 0;
  private readonly queue = new RequestQueue();
  /** A stroke's samples are answered once the samples queued behind them are applied too. */
  private readonly sampleHair = this.queue.defer(() => this.sendSampleHair(), (err) => this.fail('strokeSample', err));
  /** The hair regrown from the drafted scalp, once the dabs queued behind the first are drafted too. */
  private readonly regrowth = this.queue.defer(() => this.regrowScalp(), (err) => this.scalpFailed(err));

  constructor(private readonly send: Send) {}

  /** The current session (null before the first head). */
  get session(): StyleSession | null { return this.current; }

  /** Handles `msg` after the requests before it; resolves once its effect is whole (a failure is reported as an error message). */
  request(msg: ToWorker): Promise<void> {
    return this.queue.push(() => this.handle(msg), (err) => {
      // A failed sample rolls its whole stroke back.
      if (msg.type === 'strokeSample') this.endStroke(false);
      this.fail(msg.type, err);
    });
  }

  /**
   * The head's pose for live physics, answered at once with the hair in motion
   * (a view: the session is untouched), beside the requests rather than behind
   * them; with physics off, or before there is hair, the answer shows the style.
   */
  pose(msg: PoseMessage): void {
    const s = this.current;
    if (this.physics && s) {
      try {
        const { message, transfer } = this.physics.frame(s, msg);
        this.send(message, transfer);
        return;
      } catch (err) {
        // A failing simulation stops, and the style shows.
        this.physics = null;
        this.fail('physics', err);
      }
    }
    this.send({ type: 'hairMotion', moving: false, stride: msg.stride, points: null, ms: { steps: 0, stepMs: 0, followMs: 0 } });
  }

  /** Stops bake `id`, running or still waiting (beside the requests). */
  cancelBake(id: number): void {
    this.cancelledBakes = Math.max(this.cancelledBakes, id);
  }

  private fail(during: ToWorker['type'], err: unknown): void {
    this.send({ type: 'error', during, message: (err as Error).message ?? String(err) });
  }

  private async handle(msg: ToWorker): Promise<void> {
    // Whatever reads or replaces the session first takes the pending regrowth, so none comes between a dab and its regrowth.
    if (msg.type !== 'scalpPaint' && msg.type !== 'scalpGrowth' && msg.type !== 'select') this.regrowth.flush();
    // Anything but a dab ends the drag; a dab that does not go on it starts another.
    if (msg.type !== 'scalpPaint' && msg.type !== 'select') this.dragOpen = false;
    if (msg.type !== 'select' && !(msg.type === 'scalpPaint' && msg.joins)) this.draftJoins = false;
    const t = performance.now(), ms = () => performance.now() - t;
    switch (msg.type) {
      case 'init': {
        const hair = msg.hair ? await readHair(msg.hair, this.reference) : null;
        const next = startSession(prepareHead(this.mannequin, msg.params.collisionResolution), undefined, msg.params, msg.style, hair);
        sendHead(this.send, next.prepared);
        this.replace(next, undefined, hair, msg.style ? 'restore' : 'grow', t);
        return;
      }
      case 'loadHead': {
        const head = await parseHeadFile(msg.name, msg.bytes, this.reference);
        let next;
        try {
          next = startSession(prepareHead(head, msg.params.collisionResolution), msg.name, msg.params, msg.style, msg.hair ? await readHair(msg.hair, this.reference) : null);
        } catch (err) {
          throw msg.style ? err : new HeadFileError(msg.name, (err as Error).message);
        }
        sendHead(this.send, next.prepared);
        this.replace(next, msg.name, next.session.imported ?? null, msg.style ? 'restore' : 'grow', t);
        return;
      }
      case 'importHair': {
        const p = this.requirePrepared();
        const hair = await readHair(msg.hair, this.reference);
        this.replace(startImported(p, this.headFile, msg.params, hair), this.headFile, hair, 'import', t);
        return;
      }
      case 'new':
        this.replace(startSession(this.requirePrepared(), this.headFile, msg.params), this.headFile, null, 'new', t);
        return;
      case 'open': {
        const next = startSession(this.requirePrepared(), this.headFile, DEFAULT_PARAMS, msg.style, this.hairFile);
        // A style on grown hair leaves the imported file behind.
        this.replace(next, this.headFile, next.session.imported ?? null, 'open', t);
        return;
      }
      case 'params': {
        const checked = resolveParams(msg.params as unknown as Record<string, unknown>);
        this.endStroke(true);
        const s = this.requireSession();
        const ready = prepareFor(this.requirePrepared(), checked);
        this.regrown(StyleSession.replay(ready, { ...s.document(), params: checked }, {}, s.imported), regrowthLabel(['params']), ready);
        this.sendHair('params', ms());
        return;
      }
      case 'strokeBegin':
        this.endStroke(true);
        this.later = [];
        this.stroke = { live: this.requireSession().beginStroke(msg.settings), tool: msg.settings.tool, ms: 0, samples: 0 };
        return;
      case 'strokeSample': {
        const stroke = this.stroke;
        if (!stroke) return;
        stroke.live.add(msg.sample);
        stroke.ms += ms();
        stroke.samples++;
        this.sampleHair.schedule();
        return;
      }
      case 'strokeEnd':
        this.endStroke(msg.commit);
        return;
      case 'apply':
        this.endStroke(true);
        this.later = [];
        this.requireSession().apply(msg.operation);
        this.sendHair(msg.operation.tool, ms());
        return;
      case 'applyToSelection': {
        this.endStroke(true);
        this.later = [];
        const s = this.requireSession();
        s.apply(selectionStroke(s.groom, msg.settings));
        this.sendHair(msg.settings.tool, ms());
        return;
      }
      case 'modifiers': {
        this.endStroke(true);
        if (this.requireSession().setModifiers(msg.modifiers, msg.merge)) { this.later = []; this.sendHair('modifiers', ms()); }
        return;
      }
      case 'colour':
        this.endStroke(true);
        if (this.requireSession().setColour(msg.colour ?? undefined, true)) { this.later = []; this.sendHair('colour', ms()); }
        return;
      case 'undo':
      case 'redo': {
        this.endStroke(true);
        const from = this.requireSession();
        if (this.step(msg.type)) this.stepped(from, msg.type, ms());
        return;
      }
      case 'goto': {
        this.endStroke(true);
        const from = this.requireSession();
        // Every step, a regrowth's included, is one entry of the history.
        let at = this.history().done.length, moved = false;
        while (at > msg.done && this.step('undo')) { at--; moved = true; }
        while (at < msg.done && this.step('redo')) { at++; moved = true; }
        if (moved) this.stepped(from, 'history', ms());
        return;
      }
      case 'scalpPaint': {
        this.endStroke(true);
        const s = this.requireSession();
        if (this.scalp.paint(s, msg.mode, msg.centre, msg.radius, msg.region, msg.keep)) this.scalpDrafted(s);
        return;
      }
      case 'scalpGrowth': {
        this.endStroke(true);
        const s = this.requireSession();
        this.scalp.lean(s, msg.region, msg.dir);
        this.scalpDrafted(s);
        return;
      }
      case 'scalpPart':
      case 'scalpPartsClear': {
        this.endStroke(true);
        const s = this.requireSession();
        this.scalp.part(s, msg.type === 'scalpPart' ? { points: msg.points, reach: msg.reach } : null);
        this.scalpDrafted(s);
        return;
      }
      case 'scalpReset': {
        this.endStroke(true);
        const s = this.requireSession();
        this.regrown(StyleSession.replay(this.requirePrepared(), { ...s.document(), scalp: undefined }, {}, s.imported), regrowthLabel(['reset']));
        this.scalp.clear();
        this.sendScalp(this.requireSession());
        this.sendHair('scalp', ms());
        return;
      }
      case 'export': {
        this.endStroke(true);
        const files = exportGroom(this.requireSession().shownModel(), this.requirePrepared().head, msg.base, msg.options, this.requireSession().colour);
        this.send({ type: 'exported', files, ms: ms() }, files.map((f) => f.bytes.buffer as ArrayBuffer));
        return;
      }
      case 'bake': {
        this.endStroke(true);
        const session = this.requireSession();
        const file = await bakeAlembic(session.groom, msg.base, msg.options, {
          frame: (frame, frames) => this.send({ type: 'bakeProgress', frame, frames }),
          cancelled: () => msg.id <= this.cancelledBakes,
        }, modifiersShaper(session.groom, session.modifiers));
        this.send({ type: 'exported', files: [file], ms: ms() }, [file.bytes.buffer as ArrayBuffer]);
        return;
      }
      case 'select':
        this.view = { selection: msg.selection, isolate: msg.isolate };
        if (this.current) sendFlags(this.send, this.current, this.view);
        return;
      case 'physics':
        this.physics = msg.on ? new LivePhysics() : null;
        return;
    }
  }

  /** A new session (`t`: when the request began); its scalp is what the next edit starts from. */
  private replace(next: Started, headFile: string | undefined, hair: ImportedHair | null, cause: string, t: number): void {
    this.endStroke(false);
    // A regrowth still waiting was for the session being replaced.
    this.regrowth.drop();
    this.prepared = next.prepared;
    this.current = next.session;
    this.headFile = headFile;
    this.hairFile = hair;
    this.earlier.length = 0;
    this.later = [];
    this.base = 0;
    this.madeBy = '';
    this.scalp.clear();
    this.sendScalp(next.session);
    this.sendHair(cause, performance.now() - t);
  }

  private scalpDrafted(s: StyleSession): void {
    this.sendScalp(s);
    this.regrowth.schedule();
  }

  private regrowScalp(): void {
    const s = this.requireSession(), t = performance.now();
    const next = s.withScalp(this.scalp.edit(s)), changes = this.scalp.takeChanges();
    if (this.dragOpen && this.draftJoins && s.done.length === this.base && this.later.length === 0) {
      // The drag goes on: its hair as regrown so far is no step of its own.
      this.dragChanges.push(...changes);
      this.current = next;
      this.base = next.done.length;
      this.madeBy = regrowthLabel(this.dragChanges);
    } else {
      this.dragChanges = changes;
      this.regrown(next, regrowthLabel(changes));
    }
    this.dragOpen = true;
    this.draftJoins = true;
    this.sendHair('scalp', performance.now() - t);
  }

  /** `next` replaces the session with a fresh history (`label`: the regrowth's name there); the one it replaces stays within an undo's reach. */
  private regrown(next: StyleSession, label: string, prepared = this.requirePrepared()): void {
    this.earlier.push(this.here());
    if (this.earlier.length > MAX_EARLIER) this.earlier.shift();
    this.later = [];
    this.current = next;
    this.prepared = prepared;
    this.base = next.done.length;
    this.madeBy = label;
  }

  private here(): Regrown {
    const session = this.requireSession();
    return { session, prepared: this.requirePrepared(), base: this.base, at: session.done.length, label: this.madeBy };
  }

  /** What the history panel lists: every step an undo or a redo can reach. */
  private history() {
    return historyState(this.earlier, this.here(), this.later);
  }

  /** One undo or redo, through a regrowth where the session's own steps end there; whether anything changed. */
  private step(how: 'undo' | 'redo'): boolean {
    const s = this.requireSession();
    const regrowth = how === 'undo'
      ? s.done.length <= this.base && this.earlier.length > 0
      : this.later.length > 0 && this.later.at(-1)!.at === s.done.length;
    if (!regrowth) return how === 'undo' ? s.undo() : s.redo();
    this.stepRegrowth(how);
    return true;
  }

  /** After undos or redos from session `from`: the scalp where a regrowth was crossed, and the hair. */
  private stepped(from: StyleSession, cause: string, ms: number): void {
    if (this.current !== from) this.sendScalp(this.requireSession());
    this.sendHair(cause, ms);
  }

  /** Undoes or redoes a regrowth: back to the session before it, or forward to the one after. */
  private stepRegrowth(how: 'undo' | 'redo'): void {
    const [from, to] = how === 'undo' ? [this.earlier, this.later] : [this.later, this.earlier];
    const next = from.pop()!;
    // Left by an undo, a session is redone from the done steps the one before it had when it was made.
    to.push(how === 'undo' ? { ...this.here(), at: next.at } : this.here());
    this.current = next.session;
    this.prepared = next.prepared;
    this.base = next.base;
    this.madeBy = next.label;
    this.scalp.clear();
  }

  /** The session keeps the scalp it had; the overlay goes back to it. */
  private scalpFailed(err: unknown): void {
    this.scalp.clear();
    if (this.current) this.sendScalp(this.current);
    this.fail('scalpPaint', err);
  }

  private sendSampleHair(): void {
    const stroke = this.stroke;
    if (stroke) sendStrokeHair(this.send, this.requireSession(), this.view, this.history(), stroke.ms / stroke.samples, stroke.tool === 'scissors');
  }

  private endStroke(commit: boolean): void {
    this.sampleHair.drop();
    const stroke = this.stroke;
    this.stroke = null;
    if (!stroke) return;
    if (commit) stroke.live.end(); else stroke.live.cancel();
    this.sendHair(commit ? 'stroke' : 'cancel', stroke.ms / Math.max(1, stroke.samples));
  }

  private sendScalp(s: StyleSession): void {
    const { area, growth } = this.scalp.current(s);
    sendScalp(this.send, area, growth);
  }

  private sendHair(cause: string, ms: number, whole = true): void {
    if (!this.current) return;
    // The page shows the new hair as it is: the motion starts again from it.
    this.physics?.restyle();
    sendHair(this.send, this.current, this.view, this.history(), cause, ms, whole);
  }

  private requirePrepared(): PreparedHead {
    if (!this.prepared) throw new Error('no head loaded yet');
    return this.prepared;
  }

  private requireSession(): StyleSession {
    if (!this.current) throw new Error('no hair yet');
    return this.current;
  }
}
