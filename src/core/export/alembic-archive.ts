// Alembic on Ogawa (the layout Alembic 1.8's AbcCoreOgawa reads, file version 0): an archive of
// objects, each with a compound of properties and child objects, every property with one
// sample at the default time sampling (a single frame at t = 0). We write, never read.
//
//   root group:    [file version i32, library version i32, top object, archive metadata,
//                   time samplings, metadata table]
//   object group:  [property compound, child objects..., child headers + 32 bytes of hashes]
//   compound:      [property groups..., property headers]
//   array prop:    [digest + bytes, dimensions (empty for 1-D arrays)] per sample
//   scalar prop:   [digest + bytes] per sample
import { Digest128, digest128 } from './digest.ts';
import { type ByteParts, EMPTY_DATA, type OgawaChild, OgawaWriter, partsOf } from './ogawa.ts';
import type { SeekableSink } from './sink.ts';

/** Alembic's plain-old-data codes. */
export const POD = { bool: 0, uint8: 1, int8: 2, int16: 4, int32: 6, float32: 10, float64: 11 } as const;
export type PodCode = (typeof POD)[keyof typeof POD];

export type MetaData = Readonly<Record<string, string>>;

export interface ValueProperty {
  readonly kind: 'array' | 'scalar';
  readonly name: string;
  readonly pod: PodCode;
  /** Values per element (3 for a point). */
  readonly extent: number;
  readonly meta?: MetaData;
  /** The sample's bytes, little-endian, element after element (whole, or in parts). */
  readonly bytes: Uint8Array | ByteParts;
}

export interface CompoundProperty {
  readonly kind: 'compound';
  readonly name: string;
  readonly meta?: MetaData;
  readonly props: readonly Property[];
}

export type Property = ValueProperty | CompoundProperty;

export interface AbcObject {
  readonly name: string;
  readonly meta?: MetaData;
  readonly props: readonly Property[];
  readonly children: readonly AbcObject[];
}

const FILE_VERSION = 0;
const LIBRARY_VERSION = 10803; // the Alembic release whose layout this follows (1.8.3)

/** Alembic's metadata text: key=value pairs, keys in byte order, joined by ';'. */
export function serializeMeta(meta: MetaData | undefined): string {
  if (!meta) return '';
  return Object.keys(meta)
    .sort()
    .map((k) => {
      const v = meta[k]!;
      if (/[;=]/.test(k + v)) throw new Error(`Alembic metadata cannot hold ';' or '=' (${k}=${v})`);
      return `${k}=${v}`;
    })
    .join(';');
}

const enc = new TextEncoder();

function u32(x: number): Uint8Array {
  const b = new Uint8Array(4);
  new DataView(b.buffer).setUint32(0, x >>> 0, true);
  return b;
}

/** Growable little-endian byte list for headers (small). */
class Bytes {
  readonly a: number[] = [];
  uint(x: number, size: 1 | 2 | 4): this {
    for (let i = 0; i < size; i++) this.a.push((x >>> (8 * i)) & 0xff);
    return this;
  }
  str(s: string): this {
    for (const b of enc.encode(s)) this.a.push(b);
    return this;
  }
  raw(b: Uint8Array): this {
    for (const x of b) this.a.push(x);
    return this;
  }
  get bytes(): Uint8Array {
    return Uint8Array.from(this.a);
  }
}

/** The shared table of short metadata strings; headers name them by index (0: none, 255: inline). */
class MetaTable {
  private readonly index = new Map<string, number>();
  ref(text: string): number {
    if (text === '') return 0;
    if (text.length >= 256) return 255;
    const i = this.index.get(text);
    if (i !== undefined) return i + 1;
    if (this.index.size >= 254) return 255;
    this.index.set(text, this.index.size);
    return this.index.size;
  }
  bytes(): Uint8Array {
    const b = new Bytes();
    for (const s of this.index.keys()) b.uint(enc.encode(s).length, 1).str(s);
    return b.bytes;
  }
}

function concatDigest(parts: readonly Uint8Array[]): Uint8Array {
  const b = new Bytes();
  for (const p of parts) b.raw(p);
  return digest128(b.bytes);
}

class ArchiveWriter {
  readonly out: OgawaWriter;
  readonly meta = new MetaTable();
  // Samples with the same bytes are stored once and referenced again, as Alembic does.
  private readonly written = new Map<string, OgawaChild>();

  constructor(capacity: number, sink?: SeekableSink, spillBytes?: number) {
    this.out = new OgawaWriter(capacity, sink, spillBytes);
  }

  private sample(bytes: Uint8Array | ByteParts, digest: Uint8Array): OgawaChild {
    if (bytes.length === 0) return EMPTY_DATA;
    const key = `${bytes.length}:${Array.from(digest).join(',')}`;
    let d = this.written.get(key);
    if (!d) {
      d = this.out.data(digest, bytes);
      this.written.set(key, d);
    }
    return d;
  }

  /** Writes a compound's properties; returns its group, the headers' bytes and its hash. */
  compound(props: readonly Property[]): { group: OgawaChild; hash: Uint8Array } {
    const children: OgawaChild[] = [];
    const headers = new Bytes();
    const hashes: Uint8Array[] = [];
    for (const p of props) {
      const metaText = serializeMeta(p.meta);
      const metaIndex = this.meta.ref(metaText);
      const nameBytes = enc.encode(p.name);
      const longest = Math.max(nameBytes.length, enc.encode(metaText).length, 1);
      const hint = longest < 256 ? 0 : longest < 65536 ? 1 : 2;
      const size = ([1, 2, 4] as const)[hint];
      let info = (hint << 2) | (metaIndex << 20);
      if (p.kind === 'compound') {
        const sub = this.compound(p.props);
        children.push(sub.group);
        hashes.push(concatDigest([nameBytes, enc.encode(metaText), sub.hash]));
        headers.uint(info, 4);
      } else {
        const d = new Digest128();
        for (const part of partsOf(p.bytes)) d.update(part);
        const digest = d.finish();
        if (p.kind === 'array') {
          children.push(this.out.group([this.sample(p.bytes, digest), EMPTY_DATA]));
        } else {
          children.push(this.out.group([this.sample(p.bytes, digest)]));
        }
        hashes.push(concatDigest([nameBytes, enc.encode(metaText), Uint8Array.of(p.pod, p.extent), digest]));
        // type (1 scalar, 2 array), pod, one sample equal to the first (constant), extent;
        // "homogeneous" as Alembic sets it: scalars, and arrays of extent 1.
        info |= p.kind === 'scalar' ? 1 : 2;
        info |= p.pod << 4;
        info |= 0x800;
        if (p.kind === 'scalar' || p.extent === 1) info |= 0x400;
        info |= (p.extent & 0xff) << 12;
        headers.uint(info, 4).uint(1, size); // one sample
      }
      headers.uint(nameBytes.length, size).raw(nameBytes);
      if (metaIndex === 255) headers.uint(enc.encode(metaText).length, size).str(metaText);
    }
    if (props.length) children.push(this.out.data(headers.bytes));
    return { group: this.out.group(children), hash: concatDigest(hashes) };
  }

  /** Writes an object and everything below it; returns its group and its hash. */
  object(obj: AbcObject): { group: OgawaChild; hash: Uint8Array } {
    const props = this.compound(obj.props);
    const kids = obj.children.map((c) => this.object(c));
    const headers = new Bytes();
    for (const c of obj.children) {
      const nameBytes = enc.encode(c.name);
      const metaText = serializeMeta(c.meta);
      const metaIndex = this.meta.ref(metaText);
      headers.uint(nameBytes.length, 4).raw(nameBytes).uint(metaIndex, 1);
      if (metaIndex === 255) headers.uint(enc.encode(metaText).length, 4).str(metaText);
    }
    const childHash = kids.length ? concatDigest(kids.map((k) => k.hash)) : new Uint8Array(16);
    headers.raw(props.hash).raw(childHash);
    const group = this.out.group([props.group, ...kids.map((k) => k.group), this.out.data(headers.bytes)]);
    return { group, hash: concatDigest([props.hash, childHash]) };
  }
}

/** One default time sampling: uniform, 1 unit per sample, starting at 0, with one sample. */
function timeSamplings(): Uint8Array {
  const b = new Uint8Array(24);
  const v = new DataView(b.buffer);
  v.setUint32(0, 1, true); // most samples any property has
  v.setFloat64(4, 1, true); // time per cycle
  v.setUint32(12, 1, true); // stored times
  v.setFloat64(16, 0, true);
  return b;
}

function writeArchive(w: ArchiveWriter, top: AbcObject, archiveMeta: MetaData): OgawaChild {
  const version = w.out.data(u32(FILE_VERSION));
  const library = w.out.data(u32(LIBRARY_VERSION));
  const topGroup = w.object(top).group;
  const meta = w.out.data(enc.encode(serializeMeta(archiveMeta)));
  const times = w.out.data(timeSamplings());
  const table = w.out.data(w.meta.bytes());
  return w.out.group([version, library, topGroup, meta, times, table]);
}

/**
 * The .abc file: `top` holds the archive's objects (its name is unused) and `archiveMeta` the
 * archive's metadata (application, description). `sizeHint` presizes the output in bytes.
 */
export function writeAlembic(top: AbcObject, archiveMeta: MetaData, sizeHint = 1 << 16): Uint8Array {
  const w = new ArchiveWriter(sizeHint);
  return w.out.finish(writeArchive(w, top, archiveMeta));
}

/** The same file handed to `sink` as it is written, its header last; returns the file's size. */
export function streamAlembic(top: AbcObject, archiveMeta: MetaData, sink: SeekableSink, spillBytes?: number): number {
  const w = new ArchiveWriter(0, sink, spillBytes);
  return w.out.end(writeArchive(w, top, archiveMeta));
}
