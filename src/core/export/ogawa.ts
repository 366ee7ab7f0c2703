// Ogawa, the container under Alembic files: a 16-byte header ("Ogawa", a byte that is 0xff once
// the file is complete, format version 1, the position of the root group), then data blocks
// (u64 size, bytes) and groups (u64 child count, one u64 per child: a group's position, or a
// data block's position with the top bit set; 0 and 2^63 are the empty group and empty data).
// Children are written before their parent, so every position is known when a group is written.
// Little-endian throughout.
import { ByteWriter } from './byte-writer.ts';
import type { SeekableSink } from './sink.ts';

/** A child entry of a group: a position, with the top bit set for data. */
export type OgawaChild = { readonly pos: number; readonly data: boolean };

export const EMPTY_DATA: OgawaChild = { pos: 0, data: true };
export const EMPTY_GROUP: OgawaChild = { pos: 0, data: false };

/** A data block's bytes in parts (a property written cluster by cluster), read each time it is walked. */
export interface ByteParts {
  readonly length: number;
  parts(): Iterable<Uint8Array>;
}

export const partsOf = (b: Uint8Array | ByteParts): Iterable<Uint8Array> => (b instanceof Uint8Array ? [b] : b.parts());

/**
 * Writes an Ogawa file into memory (finish) or, given a sink, streams it (end), the header last
 * through the sink's writeAt: only then is the root group's position known.
 */
export class OgawaWriter {
  private readonly w: ByteWriter;
  private readonly sink: SeekableSink | undefined;
  private readonly word = new Uint8Array(8);
  private readonly wordView = new DataView(this.word.buffer);

  constructor(capacity = 1 << 16, sink?: SeekableSink, spillBytes?: number) {
    this.sink = sink;
    this.w = new ByteWriter(Math.max(64, capacity), sink, spillBytes);
    this.w.raw(new Uint8Array(16)); // the header, written at the end
  }

  private u64(x: number, dataBit = false): void {
    this.wordView.setUint32(0, x % 0x100000000, true);
    this.wordView.setUint32(4, Math.floor(x / 0x100000000) + (dataBit ? 0x80000000 : 0), true);
    this.w.raw(this.word);
  }

  /** A data block made of the parts, one after the other; empty data takes no bytes. */
  data(...parts: readonly (Uint8Array | ByteParts)[]): OgawaChild {
    let size = 0;
    for (const p of parts) size += p.length;
    if (size === 0) return EMPTY_DATA;
    const pos = this.w.position;
    this.u64(size);
    for (const p of parts)
      for (const chunk of partsOf(p)) {
        this.w.raw(chunk);
        this.w.spill();
      }
    return { pos, data: true };
  }

  /** A group of children; a group without children is the empty group. */
  group(children: readonly OgawaChild[]): OgawaChild {
    if (children.length === 0) return EMPTY_GROUP;
    const pos = this.w.position;
    this.u64(children.length);
    for (const c of children) this.u64(c.pos, c.data);
    this.w.spill();
    return { pos, data: false };
  }

  private header(root: OgawaChild): Uint8Array {
    if (root.data) throw new Error('the root of an Ogawa file must be a group');
    const h = new Uint8Array(16);
    h.set([0x4f, 0x67, 0x61, 0x77, 0x61, 0xff, 0, 1], 0); // "Ogawa", complete, version 0.1
    const v = new DataView(h.buffer);
    v.setUint32(8, root.pos % 0x100000000, true);
    v.setUint32(12, Math.floor(root.pos / 0x100000000), true);
    return h;
  }

  /** The finished file, with `root` as its root group (a writer without a sink). */
  finish(root: OgawaChild): Uint8Array {
    if (this.sink) throw new Error('a streaming Ogawa writer ends with end()');
    const bytes = this.w.bytes();
    bytes.set(this.header(root), 0);
    return bytes;
  }

  /** Hands the rest to the sink and writes the header over the first 16 bytes; returns the file's size. */
  end(root: OgawaChild): number {
    if (!this.sink) throw new Error('an Ogawa writer without a sink ends with finish()');
    const header = this.header(root);
    this.w.flush();
    this.sink.writeAt(0, header);
    return this.w.position;
  }
}
