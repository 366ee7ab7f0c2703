// A small, strict Alembic (Ogawa) reader for the tests: walks the whole file as Alembic 1.8's
// reader does (root group, objects, compounds, property headers, samples) and throws on any
// position or size out of bounds, so a test can both check the layout and read values back.
export interface ReadValue {
  readonly kind: 'array' | 'scalar';
  readonly pod: number;
  readonly extent: number;
  readonly samples: number;
  readonly meta: string;
  readonly bytes: Uint8Array;
  readonly digest: Uint8Array;
}
export interface ReadCompound {
  readonly kind: 'compound';
  readonly meta: string;
  readonly props: Map<string, ReadProperty>;
}
export type ReadProperty = ReadValue | ReadCompound;
export interface ReadObject {
  readonly name: string;
  readonly meta: string;
  readonly props: Map<string, ReadProperty>;
  readonly children: ReadObject[];
}
export interface ReadArchive {
  readonly fileVersion: number;
  readonly libraryVersion: number;
  readonly meta: string;
  readonly timeSamplings: Uint8Array;
  readonly top: ReadObject;
}

export function readAbc(b: Uint8Array): ReadArchive {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const text = new TextDecoder('utf-8', { fatal: true });
  const u64 = (o: number): number => {
    if (o < 0 || o + 8 > b.length) throw new Error(`u64 at ${o} is past the end (${b.length})`);
    return v.getUint32(o, true) + v.getUint32(o + 4, true) * 0x100000000;
  };
  if (text.decode(b.subarray(0, 5)) !== 'Ogawa') throw new Error('no Ogawa magic');
  if (b[5] !== 0xff) throw new Error('the file is not marked complete');
  if (b[6] !== 0 || b[7] !== 1) throw new Error('not Ogawa version 1');
  type Entry = { pos: number; data: boolean };
  const entry = (o: number): Entry => {
    const hi = v.getUint32(o + 4, true);
    return { pos: v.getUint32(o, true) + (hi & 0x7fffffff) * 0x100000000, data: (hi & 0x80000000) !== 0 };
  };
  const group = (e: Entry): Entry[] => {
    if (e.data) throw new Error(`expected a group at ${e.pos}, found data`);
    if (e.pos === 0) return [];
    const n = u64(e.pos);
    if (e.pos + 8 + n * 8 > b.length) throw new Error(`group at ${e.pos} runs past the end`);
    return Array.from({ length: n }, (_, i) => entry(e.pos + 8 + i * 8));
  };
  const data = (e: Entry): Uint8Array => {
    if (!e.data) throw new Error(`expected data at ${e.pos}, found a group`);
    if (e.pos === 0) return new Uint8Array(0);
    const n = u64(e.pos);
    if (e.pos + 8 + n > b.length) throw new Error(`data at ${e.pos} runs past the end`);
    return b.subarray(e.pos + 8, e.pos + 8 + n);
  };
  const root = group({ pos: u64(8), data: false });
  if (root.length < 6) throw new Error(`root group has ${root.length} children, expected 6`);
  const i32 = (d: Uint8Array) => new DataView(d.buffer, d.byteOffset, d.byteLength).getInt32(0, true);
  const table: string[] = [];
  const t = data(root[5]!);
  for (let o = 0; o < t.length; ) {
    const n = t[o]!;
    table.push(text.decode(t.subarray(o + 1, o + 1 + n)));
    o += 1 + n;
  }
  const metaAt = (index: number): string => {
    if (index === 0) return '';
    const m = table[index - 1];
    if (m === undefined) throw new Error(`metadata index ${index} is not in the table`);
    return m;
  };

  function compound(g: Entry): Map<string, ReadProperty> {
    const kids = group(g);
    const out = new Map<string, ReadProperty>();
    if (kids.length === 0) return out;
    const h = data(kids[kids.length - 1]!);
    const hv = new DataView(h.buffer, h.byteOffset, h.byteLength);
    let o = 0,
      i = 0;
    while (o < h.length) {
      const info = hv.getUint32(o, true);
      o += 4;
      const size = [1, 2, 4][(info >> 2) & 3]!;
      const int = (): number => {
        const x = size === 1 ? h[o]! : size === 2 ? hv.getUint16(o, true) : hv.getUint32(o, true);
        o += size;
        return x;
      };
      const type = info & 3;
      let samples = 0;
      if (type !== 0) {
        samples = int();
        if (info & 0x200) {
          int(); // first changed sample
          int(); // last changed sample
        }
        if (info & 0x100) int();
      }
      const nameLen = int();
      const name = text.decode(h.subarray(o, o + nameLen));
      o += nameLen;
      const mi = (info >> 20) & 0xff;
      let meta: string;
      if (mi === 0xff) {
        const n = int();
        meta = text.decode(h.subarray(o, o + n));
        o += n;
      } else meta = metaAt(mi);
      const pg = kids[i++];
      if (!pg || i > kids.length - 1) throw new Error(`property ${name} has no group`);
      if (out.has(name)) throw new Error(`two properties named ${name}`);
      if (type === 0) out.set(name, { kind: 'compound', meta, props: compound(pg) });
      else {
        const s = group(pg);
        const want = type === 2 ? 2 * samples : samples;
        if (s.length !== want) throw new Error(`${name}: ${s.length} sample entries for ${samples} samples`);
        const d = data(s[0]!);
        if (d.length !== 0 && d.length < 16) throw new Error(`${name}: sample shorter than its digest`);
        out.set(name, {
          kind: type === 1 ? 'scalar' : 'array',
          pod: (info >> 4) & 0xf,
          extent: (info >> 12) & 0xff,
          samples,
          meta,
          digest: d.subarray(0, 16),
          bytes: d.subarray(16),
        });
      }
    }
    if (i !== kids.length - 1) throw new Error(`${kids.length - 1} property groups, ${i} headers`);
    return out;
  }

  function object(g: Entry, name: string, meta: string): ReadObject {
    const kids = group(g);
    if (kids.length < 2) throw new Error(`object ${name} has ${kids.length} children, expected 2 or more`);
    const h = data(kids[kids.length - 1]!);
    if (h.length < 32) throw new Error(`object ${name}: headers without hashes`);
    const hv = new DataView(h.buffer, h.byteOffset, h.byteLength);
    const children: ReadObject[] = [];
    let o = 0,
      k = 1;
    while (o < h.length - 32) {
      const n = hv.getUint32(o, true);
      const cname = text.decode(h.subarray(o + 4, o + 4 + n));
      o += 4 + n;
      const mi = h[o++]!;
      let cmeta: string;
      if (mi === 0xff) {
        const m = hv.getUint32(o, true);
        cmeta = text.decode(h.subarray(o + 4, o + 4 + m));
        o += 4 + m;
      } else cmeta = metaAt(mi);
      if (k >= kids.length - 1) throw new Error(`object ${name}: more headers than child groups`);
      children.push(object(kids[k++]!, cname, cmeta));
    }
    if (k !== kids.length - 1) throw new Error(`object ${name}: ${kids.length - 2} child groups, ${k - 1} headers`);
    return { name, meta, props: compound(kids[0]!), children };
  }

  return {
    fileVersion: i32(data(root[0]!)),
    libraryVersion: i32(data(root[1]!)),
    meta: text.decode(data(root[3]!)),
    timeSamplings: data(root[4]!),
    top: object(root[2]!, 'ABC', ''),
  };
}

/** A value property at a path of property names, or throws. */
export function prop(props: Map<string, ReadProperty>, ...path: string[]): ReadValue {
  let p: ReadProperty | undefined;
  let cur = props;
  for (const name of path) {
    p = cur.get(name);
    if (!p) throw new Error(`no property ${path.join('/')}`);
    if (p.kind === 'compound') cur = p.props;
  }
  if (!p || p.kind === 'compound') throw new Error(`${path.join('/')} is not a value`);
  return p;
}

/** A typed copy of a property's values. */
export function values<T extends Float32Array | Float64Array | Int32Array | Int16Array | Uint8Array>(
  p: ReadValue,
  Type: { new (b: ArrayBuffer): T },
): T {
  return new Type(Uint8Array.from(p.bytes).buffer); // a copy: a Buffer's slice would be a view of its pool
}
