// Ogawa, the container under Alembic files: a 16-byte header ("Ogawa", a byte that is 0xff once
// the file is complete, format version 1, the position of the root group), then data blocks
// (u64 size, bytes) and groups (u64 child count, one u64 per child: a group's position, or a
// data block's position with the top bit set; 0 and 2^63 are the empty group and empty data).
// Children are written before their parent, so every position is known when a group is written.
// Little-endian throughout.

/** A child entry of a group: a position, with the top bit set for data. */
export type OgawaChild = { readonly pos: number; readonly data: boolean };

export const EMPTY_DATA: OgawaChild = { pos: 0, data: true };
export const EMPTY_GROUP: OgawaChild = { pos: 0, data: false };

export class OgawaWriter {
  private buf: Uint8Array;
  private view: DataView;
  private n = 16;

  constructor(capacity = 1 << 16) {
    this.buf = new Uint8Array(Math.max(64, capacity));
    this.view = new DataView(this.buf.buffer);
  }

  private room(extra: number): void {
    if (this.n + extra <= this.buf.length) return;
    const grown = new Uint8Array(Math.max(this.buf.length * 2, this.n + extra));
    grown.set(this.buf.subarray(0, this.n));
    this.buf = grown;
    this.view = new DataView(grown.buffer);
  }

  private u64(x: number): void {
    this.view.setUint32(this.n, x % 0x100000000, true);
    this.view.setUint32(this.n + 4, Math.floor(x / 0x100000000), true);
    this.n += 8;
  }

  /** A data block made of the parts, one after the other; empty data takes no bytes. */
  data(...parts: readonly Uint8Array[]): OgawaChild {
    let size = 0;
    for (const p of parts) size += p.length;
    if (size === 0) return EMPTY_DATA;
    this.room(8 + size);
    const pos = this.n;
    this.u64(size);
    for (const p of parts) {
      this.buf.set(p, this.n);
      this.n += p.length;
    }
    return { pos, data: true };
  }

  /** A group of children; a group without children is the empty group. */
  group(children: readonly OgawaChild[]): OgawaChild {
    if (children.length === 0) return EMPTY_GROUP;
    this.room(8 + children.length * 8);
    const pos = this.n;
    this.u64(children.length);
    for (const c of children) {
      this.view.setUint32(this.n, c.pos % 0x100000000, true);
      this.view.setUint32(this.n + 4, Math.floor(c.pos / 0x100000000) + (c.data ? 0x80000000 : 0), true);
      this.n += 8;
    }
    return { pos, data: false };
  }

  /** The finished file, with `root` as its root group. */
  finish(root: OgawaChild): Uint8Array {
    if (root.data) throw new Error('the root of an Ogawa file must be a group');
    this.buf.set([0x4f, 0x67, 0x61, 0x77, 0x61, 0xff, 0, 1], 0); // "Ogawa", complete, version 0.1
    const n = this.n;
    this.n = 8;
    this.u64(root.pos);
    this.n = n;
    return this.buf.subarray(0, n);
  }
}
