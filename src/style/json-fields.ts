/**
 * Checks of JSON read from outside, field by field: each failure names the
 * field by its JSON path ("operations[2].params.radius") and the reason. Bound
 * to the error class of the reader that uses them (a style document's, a recipe's).
 */

export type Json = unknown;
export type FieldErrorClass = new (path: string, reason: string) => Error;

export const isObject = (v: Json): v is Record<string, Json> => typeof v === 'object' && v !== null && !Array.isArray(v);

/** A value for a message, in 40 characters or so; lists and objects by their size: written out, a deeply nested one would overflow the stack. */
export function describe(v: Json): string {
  if (v === undefined) return 'nothing';
  if (typeof v === 'number' && !Number.isFinite(v)) return String(v);
  if (Array.isArray(v)) return `a list of ${v.length} ${v.length === 1 ? 'entry' : 'entries'}`;
  if (isObject(v)) return 'an object';
  return (typeof v === 'string' ? JSON.stringify(v.slice(0, 40)) : JSON.stringify(v)).slice(0, 40);
}

export const join = (path: string, key: string | number) => (typeof key === 'number' ? `${path}[${key}]` : path ? `${path}.${key}` : key);

/** How deep JSON from outside may nest: JSON.parse holds a deep one whole, at tens of bytes a level. */
export const MAX_NESTING = 32;

/** The checks, throwing `Fail`. */
export function fieldChecks(Fail: FieldErrorClass) {
  function object(v: Json, path: string): Record<string, Json> {
    if (!isObject(v)) throw new Fail(path, `must be an object (got ${describe(v)})`);
    return v;
  }
  function onlyKeys(o: Record<string, Json>, path: string, allowed: readonly string[]): void {
    for (const k of Object.keys(o)) if (!allowed.includes(k)) throw new Fail(join(path, k), `unknown field (expected one of ${allowed.join(', ')})`);
  }
  function finite(v: Json, path: string, min = -Infinity, max = Infinity): number {
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new Fail(path, `must be a number (got ${describe(v)})`);
    if (v < min || v > max) throw new Fail(path, `must be between ${min} and ${max} (got ${v})`);
    return v;
  }
  function integer(v: Json, path: string, min: number, max: number): number {
    const n = finite(v, path, min, max);
    if (!Number.isInteger(n)) throw new Fail(path, `must be a whole number (got ${n})`);
    return n;
  }
  function boolean(v: Json, path: string, fallback: boolean): boolean {
    if (v === undefined) return fallback;
    if (typeof v !== 'boolean') throw new Fail(path, `must be true or false (got ${describe(v)})`);
    return v;
  }
  function string(v: Json, path: string): string {
    if (typeof v !== 'string' || v.length === 0 || v.length > 200) throw new Fail(path, `must be a name of 1 to 200 characters (got ${describe(v)})`);
    return v;
  }
  function array(v: Json, path: string, min: number, max: number): Json[] {
    if (!Array.isArray(v)) throw new Fail(path, `must be a list (got ${describe(v)})`);
    if (v.length < min || v.length > max) throw new Fail(path, `must hold ${min === max ? min : `${min} to ${max}`} entries (got ${v.length})`);
    return v;
  }
  /** Throws where `text` nests lists and objects deeper than MAX_NESTING, found in one pass before it is parsed. */
  function checkNesting(text: string, file: string): void {
    let depth = 0, inString = false;
    for (let i = 0; i < text.length; i++) {
      const c = text.charCodeAt(i);
      if (inString) {
        if (c === 92) i++; // a backslash: the next character is escaped
        else if (c === 34) inString = false;
      } else if (c === 34) inString = true;
      else if (c === 91 || c === 123) {
        if (++depth > MAX_NESTING) throw new Fail('', `${file}: lists and objects nest deeper than ${MAX_NESTING} levels (at character ${i})`);
      } else if (c === 93 || c === 125) depth--;
    }
  }
  /** Parses text from `file` and checks its nesting first. */
  function parseJson(text: string, file: string): Json {
    checkNesting(text, file);
    try {
      return JSON.parse(text);
    } catch (e) {
      throw new Fail('', `${file}: not valid JSON (${(e as Error).message})`);
    }
  }
  return { object, onlyKeys, finite, integer, boolean, string, array, parseJson };
}
