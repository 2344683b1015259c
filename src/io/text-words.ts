/**
 * The words and numbers of a text file read where they lie. The text readers
 * (ascii PLY, OBJ, USD) never split a whole file: a split makes a string for
 * every word, tens of bytes for each few bytes of the file, before any count
 * can be checked against a cap.
 */

import { StrandFileError } from './strand-data.ts';

/** Below V8's longest string (2^29 - 24 characters): a text file beyond it cannot be held as one. */
export const MAX_TEXT_BYTES = 500_000_000;

/** The text of `bytes` (at most MAX_TEXT_BYTES of them), or a StrandFileError naming `file`. */
export function decodeText(bytes: Uint8Array, file: string, encoding = 'utf-8'): string {
  if (bytes.length > MAX_TEXT_BYTES) throw new StrandFileError(file, '', `${bytes.length} bytes of text, more than the ${MAX_TEXT_BYTES} this reader takes`);
  return new TextDecoder(encoding).decode(bytes);
}

/** Whitespace as files use it: space, tab, line feed, vertical tab, form feed, carriage return. */
export const isSpace = (c: number): boolean => c === 32 || (c >= 9 && c <= 13);

/** USD's arrays also part their numbers with commas and the parentheses of tuples. */
export const isListSeparator = (c: number): boolean => isSpace(c) || c === 44 || c === 40 || c === 41;

/** The words of `text` from `from` to `end`, one after another; `start` and `stop` bound the current one. */
export class Words {
  start: number;
  stop: number;

  constructor(readonly text: string, from = 0, readonly end = text.length, private readonly separator: (c: number) => boolean = isSpace) {
    this.start = this.stop = from;
  }

  /** Moves to the next word; false where none is left. */
  next(): boolean {
    const t = this.text;
    let i = this.stop;
    while (i < this.end && this.separator(t.charCodeAt(i))) i++;
    this.start = i;
    while (i < this.end && !this.separator(t.charCodeAt(i))) i++;
    this.stop = i;
    return this.start < this.end;
  }

  /** The current word (or its first `stop - start` characters) as a number; NaN where it is none. */
  number(stop = this.stop): number {
    return parseNumber(this.text, this.start, stop);
  }

  /** The current word, cut to `max` characters for a message. */
  word(max = 20): string {
    return this.text.slice(this.start, Math.min(this.stop, this.start + max));
  }
}

/**
 * text[from, to) as Number reads it (NaN where it is no number); whole numbers
 * of up to 15 digits, most of what strand files hold, without a string of their own.
 */
export function parseNumber(text: string, from: number, to: number): number {
  let i = from;
  const negative = text.charCodeAt(i) === 45;
  if (negative) i++;
  if (i < to && to - i <= 15) {
    let v = 0;
    for (; i < to; i++) {
      const d = text.charCodeAt(i) - 48;
      if (d < 0 || d > 9) break;
      v = v * 10 + d;
    }
    if (i === to) return negative ? -v : v;
  }
  return Number(text.slice(from, to));
}

/** A typed array of `length` holding `a`'s first `used` values: room to grow without copying on every push. */
export function grown<T extends Float32Array | Uint32Array>(a: T, used: number, length: number): T {
  const next = new (a.constructor as new (n: number) => T)(length);
  next.set(a.subarray(0, used));
  return next;
}
