/**
 * The editor's requests, one at a time and in order (a head still loading holds
 * the strokes behind it), and the work they put off: a request is answered once
 * its effect is whole, that is once the deferred work pending when it ended has
 * run (a stroke sample once its hair is sent, a scalp dab once the hair has
 * regrown from it, which the dabs queued meanwhile join).
 */
export class RequestQueue {
  private tail: Promise<void> = Promise.resolve();
  private answered: Promise<void> = Promise.resolve();
  private readonly deferred = new Set<DeferredWork>();

  /**
   * Runs `task` after every request pushed before it; `failed` gets what it
   * throws. Resolves once the task and the deferred work pending after it are
   * settled, never before the requests pushed earlier are.
   */
  push(task: () => void | Promise<void>, failed: (err: unknown) => void): Promise<void> {
    this.tail = this.tail.then(task).catch(failed);
    const settled = this.tail.then(() => Promise.all([...this.deferred].map((d) => d.settled)));
    const answer = Promise.all([this.answered, settled]).then(() => undefined);
    this.answered = answer;
    return answer;
  }

  /**
   * Work that runs once the requests already waiting are handled, so that they
   * join it; it then runs in its turn in the queue. `failed` gets what `run` throws.
   */
  defer(run: () => void, failed: (err: unknown) => void): DeferredWork {
    const work = new DeferredWork(run, failed, (f) => { this.tail = this.tail.then(f); });
    this.deferred.add(work);
    return work;
  }
}

/** See RequestQueue.defer. `settled` resolves once the work has run or been dropped; at once when none is pending. */
export class DeferredWork {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private settle: (() => void) | null = null;
  private done: Promise<void> = Promise.resolve();

  constructor(private readonly run: () => void, private readonly failed: (err: unknown) => void, private readonly enqueue: (f: () => void) => void) {}

  get settled(): Promise<void> { return this.done; }

  /** Asks for the work to run soon; nothing more while it is already pending. */
  schedule(): void {
    if (this.timer) return;
    this.done = new Promise<void>((resolve) => { this.settle = resolve; });
    this.timer = setTimeout(() => this.enqueue(() => this.flush()), 0);
  }

  /** Runs the pending work now (then not again when its turn comes). */
  flush(): void {
    if (!this.timer) return;
    this.stop();
    try {
      this.run();
    } catch (err) {
      this.failed(err);
    } finally {
      this.settle?.();
      this.settle = null;
    }
  }

  /** Forgets the pending work: what it was for has been replaced. */
  drop(): void {
    if (!this.timer) return;
    this.stop();
    this.settle?.();
    this.settle = null;
  }

  private stop(): void {
    clearTimeout(this.timer!);
    this.timer = null;
  }
}
