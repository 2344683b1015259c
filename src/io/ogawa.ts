/**
 * Ogawa, the container under Alembic (.abc): a tree of groups and data blocks
 * in one little-endian byte string. Layout, from the Alembic source
 * (lib/Alembic/Ogawa): a 16-byte header ("Ogawa", a byte 0xff once the writer
 * finished, u16 version 1 big-endian, u64 offset of the root group); a group
 * is u64 child count + u64 child offsets, the top bit marking a data child;
 * a data block is u64 size + bytes. Offset 0 stands for an empty group or
 * (with the top bit) an empty data block. Offsets and sizes are in bytes.
 */
import { StrandFileError } from './strand-data.ts';

/** A data block: its parts are stored back to back, so callers need not concatenate. */
export class OgawaData {
  readonly parts: Uint8Array[];
  constructor(...parts: Uint8Array[]) {
    this.parts = parts;
  }
  get size(): number {
    return this.parts.reduce((n, p) => n + p.byteLength, 0);
  }
}

/** A group's children: groups and data to write, or data blocks the writer has already written. */
export class OgawaGroup {
  constructor(readonly children: (OgawaGroup | OgawaData | OgawaChild)[] = []) {}
}

const HEADER_SIZE = 16;
const DATA_BIT = 0x80000000; // the top bit of a child offset's high word

/**
 * Where an OgawaWriter puts its bytes: `position` grows from write to write,
 * except the header, rewritten at 0 once the file is finished. `bytes` may be a
 * view of the caller's arrays: take it (copy it, or write it out) before returning.
 * For a file, Node's `fs.writeSync(fd, bytes, 0, bytes.length, position)`.
 */
export interface OgawaSink {
  write(bytes: Uint8Array, position: number): void;
}

/**
 * An Ogawa file written in order, as Alembic's Ogawa::OArchive does: data
 * blocks as they come (a sample a frame, say), then the groups that point at
 * them, then the finished header. Until finish() the header's frozen byte is
 * 0, so a reader refuses a file whose writer stopped halfway. A sink must
 * write all it is given or throw.
 */
export class OgawaWriter {
  private pos = HEADER_SIZE;
  private finished = false;

  constructor(private readonly sink: OgawaSink) {
    sink.write(header(false, { isData: false, pos: 0 }), 0);
  }

  /** Writes a data block now; returns what a group stores for it. */
  data(block: OgawaData): OgawaChild {
    if (this.finished) throw new Error('ogawa: the file is already finished');
    const size = block.size;
    if (size === 0) return { isData: true, pos: 0 };
    const at = this.pos;
    this.put(head(size));
    for (const p of block.parts) this.put(p);
    return { isData: true, pos: at };
  }

  /** Writes `root`'s groups and new data, children before parents as Alembic writes them, then the header that points at it. */
  finish(root: OgawaGroup): void {
    if (this.finished) throw new Error('ogawa: the file is already finished');
    const emit = (node: OgawaGroup | OgawaData | OgawaChild): OgawaChild => {
      if (node instanceof OgawaData) return this.data(node);
      if (!(node instanceof OgawaGroup)) return node;
      if (node.children.length === 0) return { isData: false, pos: 0 };
      const refs = node.children.map(emit);
      const at = this.pos;
      this.put(head(refs.length, refs));
      return { isData: false, pos: at };
    };
    const rootAt = emit(root);
    this.finished = true;
    this.sink.write(header(true, rootAt), 0);
  }

  private put(bytes: Uint8Array): void {
    this.sink.write(bytes, this.pos);
    this.pos += bytes.byteLength;
  }
}

/** Writes `root` as a finished Ogawa file in memory. */
export function writeOgawa(root: OgawaGroup): Uint8Array {
  const sink = new OgawaMemorySink();
  new OgawaWriter(sink).finish(root);
  return sink.bytes();
}

/** A sink that keeps what an OgawaWriter writes (by reference: the arrays must not change before bytes()) and joins it. */
export class OgawaMemorySink implements OgawaSink {
  private readonly pieces: Uint8Array[] = [];
  private length = HEADER_SIZE;
  private top: Uint8Array = new Uint8Array(HEADER_SIZE);

  write(bytes: Uint8Array, position: number): void {
    if (position === 0 && bytes.byteLength === HEADER_SIZE) this.top = bytes; // the header: first unfinished, at last finished
    else if (position === this.length) {
      this.pieces.push(bytes);
      this.length += bytes.byteLength;
    } else throw new Error(`ogawa: a write at byte ${position}, expected ${this.length} or the header`);
  }

  /** The file as written so far. */
  bytes(): Uint8Array {
    const out = new Uint8Array(this.length);
    out.set(this.top);
    let at = HEADER_SIZE;
    for (const p of this.pieces) {
      out.set(p, at);
      at += p.byteLength;
    }
    return out;
  }
}

/** "Ogawa", the frozen byte (0xff once the writer finished), version 1, then the root group's offset. */
function header(frozen: boolean, root: OgawaChild): Uint8Array {
  const out = new Uint8Array(HEADER_SIZE);
  out.set([0x4f, 0x67, 0x61, 0x77, 0x61, frozen ? 0xff : 0, 0, 1]);
  setRef(new DataView(out.buffer), 8, root);
  return out;
}

/** A size or a child count, then the child offsets. */
function head(n: number, refs: OgawaChild[] = []): Uint8Array {
  const out = new Uint8Array(8 + refs.length * 8), view = new DataView(out.buffer);
  setRef(view, 0, { isData: false, pos: n });
  refs.forEach((r, i) => setRef(view, 8 + i * 8, r));
  return out;
}

// A u64 (a count, a size or an offset, all below 2^53) with the data bit on top where it marks data.
function setRef(view: DataView, at: number, ref: OgawaChild): void {
  const hi = Math.floor(ref.pos / 2 ** 32);
  view.setUint32(at, ref.pos - hi * 2 ** 32, true);
  view.setUint32(at + 4, ref.isData ? (hi | DATA_BIT) >>> 0 : hi, true);
}

/** A child of a group: a group or a data block at byte `pos` (0: empty). */
export interface OgawaChild {
  isData: boolean;
  pos: number;
}

/**
 * Reads groups and data blocks out of an Ogawa file, checking every offset and
 * count against the file; each failure is a StrandFileError naming the byte.
 * Each group may be opened once: Alembic never shares groups, so a second
 * visit is a cycle or a crafted file, and refusing it keeps every walk linear.
 */
export class OgawaReader {
  private readonly view: DataView;
  private readonly opened = new Set<number>();
  readonly root: OgawaChild;

  constructor(readonly bytes: Uint8Array, readonly file: string) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.byteLength < HEADER_SIZE) this.fail(0, `the file is ${bytes.byteLength} bytes, shorter than the 16-byte Ogawa header`);
    const magic = String.fromCharCode(...bytes.subarray(0, 5));
    if (magic !== 'Ogawa') this.fail(0, `not an Ogawa (Alembic) file: it starts with ${JSON.stringify(magic)}, not "Ogawa"`);
    if (bytes[5] !== 0xff) this.fail(5, 'the file was not finished by its writer (frozen byte is not 0xff)');
    const version = (bytes[6] << 8) | bytes[7];
    if (version !== 1) this.fail(6, `unsupported Ogawa version ${version}`);
    this.root = { isData: false, pos: this.u64(8, 'root group offset') };
  }

  fail(at: number, reason: string): never {
    throw new StrandFileError(this.file, `byte ${at}`, reason);
  }

  /** The children of the group `g`; [] for the empty group. */
  children(g: OgawaChild): OgawaChild[] {
    if (g.isData) this.fail(g.pos, 'expected a group, found a data block');
    if (g.pos === 0) return [];
    this.inside(g.pos, 8, 'group');
    if (this.opened.has(g.pos)) this.fail(g.pos, 'group is reached twice (a cycle or a shared group)');
    this.opened.add(g.pos);
    const count = this.u64(g.pos, 'group child count');
    if (count > (this.bytes.byteLength - g.pos - 8) / 8) this.fail(g.pos, `group claims ${count} children, past the end of the file (${this.bytes.byteLength} bytes)`);
    const out: OgawaChild[] = [];
    for (let i = 0; i < count; i++) {
      const at = g.pos + 8 + i * 8;
      const isData = (this.view.getUint32(at + 4, true) & DATA_BIT) !== 0;
      const pos = this.view.getUint32(at, true) + (this.view.getUint32(at + 4, true) & 0x7fffffff) * 2 ** 32;
      if (pos !== 0 && (pos < HEADER_SIZE || pos + 8 > this.bytes.byteLength)) this.fail(at, `child ${i} points to byte ${pos}, outside the file`);
      out.push({ isData, pos });
    }
    return out;
  }

  /** The bytes of the data block `d` (a view into the file); empty for the empty block. */
  data(d: OgawaChild): Uint8Array {
    if (!d.isData) this.fail(d.pos, 'expected a data block, found a group');
    if (d.pos === 0) return new Uint8Array(0);
    this.inside(d.pos, 8, 'data block');
    const size = this.u64(d.pos, 'data size');
    if (size > this.bytes.byteLength - d.pos - 8) this.fail(d.pos, `data block claims ${size} bytes, past the end of the file (${this.bytes.byteLength} bytes)`);
    return this.bytes.subarray(d.pos + 8, d.pos + 8 + size);
  }

  private inside(at: number, length: number, what: string): void {
    if (at < HEADER_SIZE || at + length > this.bytes.byteLength) this.fail(at, `${what} lies outside the file (${this.bytes.byteLength} bytes)`);
  }

  // A u64 that must fit the file: anything at or above 2^53 is absurd here anyway.
  private u64(at: number, what: string): number {
    const hi = this.view.getUint32(at + 4, true);
    if (hi >= 2 ** 21) this.fail(at, `${what} is absurdly large`);
    return this.view.getUint32(at, true) + hi * 2 ** 32;
  }
}
