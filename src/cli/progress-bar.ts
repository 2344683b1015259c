/**
 * A progress line for long runs: done of total, the rate and the time left.
 * On a terminal it redraws one line in place; elsewhere (a log, a pipe, a
 * cluster's driver) it prints a line at most every `every` ms.
 */
export class ProgressBar {
  private readonly started = performance.now();
  private lastPrint = -Infinity;
  private drawn = false;

  constructor(
    private readonly total: number,
    private readonly what: string,
    private readonly write: (text: string) => void,
    private readonly tty: boolean,
    private readonly every = 10_000,
  ) {}

  /** Shows `done` of the total (the rate counts only what this run made, not what it found made). */
  update(done: number, madeNow: number, extra = ''): void {
    const now = performance.now();
    if (!this.tty && now - this.lastPrint < this.every && done < this.total) return;
    this.lastPrint = now;
    const line = progressLine(done, this.total, madeNow, now - this.started, this.what) + extra;
    if (this.tty) { this.write(`\r\x1b[2K${line}`); this.drawn = true; } else this.write(`${line}\n`);
  }

  /** Ends the line drawn in place, so that what is printed next starts on its own. */
  finish(): void {
    if (this.drawn) this.write('\n');
    this.drawn = false;
  }
}

/** "[#####-----] 50/100 samples, 12.0/min, 4m 10s left". */
export function progressLine(done: number, total: number, madeNow: number, elapsedMs: number, what: string): string {
  const width = 24, filled = total > 0 ? Math.round(width * done / total) : width;
  const perMinute = elapsedMs > 0 ? madeNow / (elapsedMs / 60_000) : 0;
  const left = total - done;
  const eta = madeNow > 0 && left > 0 ? `, ${duration(left / perMinute * 60_000)} left` : '';
  return `[${'#'.repeat(filled)}${'-'.repeat(width - filled)}] ${done}/${total} ${what}${madeNow > 0 ? `, ${perMinute.toFixed(1)}/min` : ''}${eta}`;
}

function duration(ms: number): string {
  const s = Math.round(ms / 1000);
  if (s < 60) return `${s}s`;
  if (s < 3600) return `${Math.floor(s / 60)}m ${s % 60}s`;
  return `${Math.floor(s / 3600)}h ${Math.floor(s / 60) % 60}m`;
}
