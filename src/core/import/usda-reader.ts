// A small, strict reader for USD's text format (.usda): the layer's metadata, prims with their
// type, name, metadata, attributes and children, and nothing else. No composition (references,
// payloads, sublayers and variants are named in `unread`, never followed), no expressions, no
// evaluation: values are numbers, strings, tokens, tuples, arrays, dictionaries, paths and
// assets. Sizes and nesting are bounded; anything else stops the read with one line that says
// where (line number) and what.

export const USDA_LIMITS = {
  maxChars: 200 * 1024 * 1024,
  /** Prims nested inside one another. */
  maxPrimDepth: 64,
  /** Values nested inside one another (tuples in arrays in dictionaries). */
  maxValueDepth: 8,
  maxPrims: 100_000,
  /** Numbers in all arrays together. */
  maxNumbers: 40_000_000,
  /** One string (hairsketch's cluster record of a large hairstyle is tens of megabytes). */
  maxStringChars: 128 * 1024 * 1024,
} as const;

export class UsdaError extends Error {}

/** A numeric array (or tuple) kept flat: `tuple` numbers per element (1 for scalars). */
export interface UsdaNumbers {
  readonly kind: 'numbers';
  readonly data: number[];
  readonly tuple: number;
}
export type UsdaValue =
  | number
  | boolean
  | string
  | null
  | UsdaNumbers
  | { readonly kind: 'path' | 'asset'; readonly text: string }
  | { readonly kind: 'list'; readonly items: UsdaValue[] }
  | { readonly kind: 'dict'; readonly entries: Record<string, UsdaValue> };

export interface UsdaAttribute {
  /** The value type as written (`point3f[]`, `token`, ...). */
  readonly type: string;
  /** The default value; with only time samples, the earliest sample; null for none. */
  readonly value: UsdaValue;
  /** The attribute's metadata (interpolation, elementSize, ...). */
  readonly meta: Readonly<Record<string, UsdaValue>>;
}

export interface UsdaPrim {
  readonly specifier: 'def' | 'over' | 'class';
  /** Schema type (`Mesh`, `BasisCurves`, `Xform`...); '' when untyped. */
  readonly type: string;
  readonly name: string;
  readonly path: string;
  readonly meta: Readonly<Record<string, UsdaValue>>;
  readonly attributes: ReadonlyMap<string, UsdaAttribute>;
  readonly children: readonly UsdaPrim[];
}

export interface UsdaLayer {
  readonly meta: Readonly<Record<string, UsdaValue>>;
  readonly prims: readonly UsdaPrim[];
  /** What the file holds that this reader does not follow or use, for the person to hear about. */
  readonly unread: readonly string[];
}

const COMPOSITION = new Set(['references', 'payload', 'inherits', 'specializes', 'variantSets', 'variants']);
const LIST_OPS = new Set(['prepend', 'append', 'add', 'delete', 'reorder']);

class Reader {
  i = 0;
  line = 1;
  numbers = 0;
  prims = 0;
  readonly unread: string[] = [];
  constructor(readonly s: string) {}

  fail(what: string): never {
    throw new UsdaError(`line ${this.line}: ${what}`);
  }

  /** What stands at the cursor, for messages (a short, printable excerpt). */
  here(): string {
    if (this.i >= this.s.length) return 'the end of the file';
    const m = /^\S{1,24}/.exec(this.s.slice(this.i, this.i + 24));
    return JSON.stringify(m ? m[0] : this.s[this.i]);
  }

  skip(): void {
    const s = this.s;
    while (this.i < s.length) {
      const c = s.charCodeAt(this.i);
      if (c === 10) {
        this.line++;
        this.i++;
      } else if (c === 32 || c === 9 || c === 13) this.i++;
      else if (c === 35) {
        // a comment runs to the end of its line
        while (this.i < s.length && s.charCodeAt(this.i) !== 10) this.i++;
      } else break;
    }
  }

  peek(): string {
    this.skip();
    return this.s[this.i] ?? '';
  }

  eat(ch: string): boolean {
    if (this.peek() === ch) {
      this.i++;
      return true;
    }
    return false;
  }

  expect(ch: string, what: string): void {
    if (!this.eat(ch)) this.fail(`expected ${JSON.stringify(ch)} ${what}, found ${this.here()}`);
  }

  /** An identifier, possibly namespaced (primvars:displayColor) or with a suffix (.timeSamples). */
  ident(): string | null {
    this.skip();
    const m = /^[A-Za-z_][A-Za-z0-9_:.]*/.exec(this.s.slice(this.i, this.i + 512));
    if (!m) return null;
    this.i += m[0].length;
    return m[0];
  }

  needIdent(what: string): string {
    const id = this.ident();
    if (id === null) this.fail(`expected ${what}, found ${this.here()}`);
    return id;
  }

  string(): string | null {
    this.skip();
    const s = this.s;
    const q = s[this.i];
    if (q !== '"' && q !== "'") return null;
    const triple = s.startsWith(q.repeat(3), this.i);
    const close = triple ? q.repeat(3) : q;
    const start = this.i;
    this.i += close.length;
    const parts: string[] = [];
    let length = 0;
    for (;;) {
      // the run of plain characters up to the next quote, escape or line end, taken whole
      let j = this.i;
      while (j < s.length) {
        const c = s.charCodeAt(j);
        if (c === 92 /* \ */ || c === 10 || s[j] === q) break;
        j++;
      }
      if (j > this.i) {
        parts.push(s.slice(this.i, j));
        length += j - this.i;
        this.i = j;
      }
      if (length > USDA_LIMITS.maxStringChars)
        this.fail(`a string is longer than ${USDA_LIMITS.maxStringChars} characters`);
      if (this.i >= s.length) {
        this.i = start;
        this.fail('a string is not closed');
      }
      const c = s[this.i]!;
      if (s.startsWith(close, this.i)) {
        this.i += close.length;
        break;
      }
      if (c === '\n') {
        if (!triple) this.fail('a string runs past the end of its line');
        this.line++;
        parts.push(c);
        length++;
        this.i++;
      } else if (c === '\\') {
        const e = s[this.i + 1] ?? '';
        parts.push(e === 'n' ? '\n' : e === 't' ? '\t' : e);
        length++;
        this.i += 2;
      } else {
        parts.push(c); // a lone quote inside a triple-quoted string
        length++;
        this.i++;
      }
    }
    return parts.join('');
  }

  number(): number | null {
    this.skip();
    const m = /^[-+]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf|nan)/.exec(this.s.slice(this.i, this.i + 64));
    if (!m) return null;
    this.i += m[0].length;
    const t = m[0];
    if (/inf$/.test(t)) return t.startsWith('-') ? -Infinity : Infinity;
    if (t.endsWith('nan')) return NaN;
    return Number(t);
  }

  countNumbers(n: number): void {
    this.numbers += n;
    if (this.numbers > USDA_LIMITS.maxNumbers)
      this.fail(`more than ${USDA_LIMITS.maxNumbers.toLocaleString('en')} numbers (the limit)`);
  }

  value(depth: number): UsdaValue {
    if (depth > USDA_LIMITS.maxValueDepth) this.fail(`values nested more than ${USDA_LIMITS.maxValueDepth} deep`);
    const c = this.peek();
    if (c === '"' || c === "'") return this.string();
    if (c === '<') {
      const end = this.s.indexOf('>', this.i);
      if (end < 0 || end - this.i > 4096) this.fail('a path <...> is not closed');
      const text = this.s.slice(this.i + 1, end);
      this.i = end + 1;
      return { kind: 'path', text };
    }
    if (c === '@') {
      const triple = this.s.startsWith('@@@', this.i);
      const close = triple ? '@@@' : '@';
      const end = this.s.indexOf(close, this.i + close.length);
      if (end < 0 || end - this.i > 4096) this.fail('an asset path @...@ is not closed');
      const text = this.s.slice(this.i + close.length, end);
      this.i = end + close.length;
      return { kind: 'asset', text };
    }
    if (c === '[') return this.array(depth);
    if (c === '(') return this.tuple(depth);
    if (c === '{') return this.dict(depth);
    const n = this.number();
    if (n !== null) return n;
    const id = this.ident();
    if (id === 'None') return null;
    if (id === 'true') return true;
    if (id === 'false') return false;
    if (id !== null) return id; // a bare token
    this.fail(`expected a value, found ${this.here()}`);
  }

  /** (a, b, c): numbers stay flat; anything else becomes a list. */
  tuple(depth: number): UsdaValue {
    this.expect('(', 'to open a tuple');
    const items: UsdaValue[] = [];
    while (!this.eat(')')) {
      if (items.length) this.expect(',', 'between tuple elements');
      if (this.eat(')')) break;
      items.push(this.value(depth + 1));
      if (items.length > 16) this.fail('a tuple of more than 16 elements');
    }
    if (items.every((v) => typeof v === 'number')) {
      this.countNumbers(items.length);
      return { kind: 'numbers', data: items as number[], tuple: items.length };
    }
    return { kind: 'list', items };
  }

  array(depth: number): UsdaValue {
    this.expect('[', 'to open an array');
    const flat: number[] = [];
    let tuple = 0;
    let items: UsdaValue[] | null = null;
    let n = 0;
    while (!this.eat(']')) {
      if (n) this.expect(',', 'between array elements');
      if (this.eat(']')) break;
      const c = this.peek();
      const v: UsdaValue = c === '(' || c === '[' || c === '{' ? this.value(depth + 1) : this.scalar(depth);
      n++;
      const size =
        typeof v === 'number' ? 1 : v !== null && typeof v === 'object' && v.kind === 'numbers' ? v.tuple : 0;
      if (items === null && size > 0 && (tuple === 0 || tuple === size) && !(c === '[')) {
        tuple = size;
        if (typeof v === 'number') {
          flat.push(v);
          this.countNumbers(1);
        } else for (const x of (v as UsdaNumbers).data) flat.push(x);
      } else {
        if (items === null) {
          // mixed after all: what was kept flat becomes items
          items = [];
          for (let k = 0; k < flat.length; k += tuple || 1)
            items.push(tuple === 1 ? flat[k]! : { kind: 'numbers', data: flat.slice(k, k + tuple), tuple });
        }
        items.push(v);
        if (items.length > 1_000_000) this.fail('an array of more than 1,000,000 non-numeric elements');
      }
    }
    if (items) return { kind: 'list', items };
    return { kind: 'numbers', data: flat, tuple: tuple || 1 };
  }

  /** A scalar array element: a number read fast, or any other single value. */
  scalar(depth: number): UsdaValue {
    const n = this.number();
    return n !== null ? n : this.value(depth + 1);
  }

  dict(depth: number): UsdaValue {
    this.expect('{', 'to open a dictionary');
    const entries: Record<string, UsdaValue> = Object.create(null);
    while (!this.eat('}')) {
      // `type name = value`, or (time samples) `number: value`
      const t = this.number();
      if (t !== null) {
        this.expect(':', 'after a time');
        entries[String(t)] = this.value(depth + 1);
      } else {
        this.needIdent('a dictionary entry type');
        const key = this.string() ?? this.needIdent('a dictionary key');
        this.expect('=', `after ${JSON.stringify(key)}`);
        entries[key] = this.value(depth + 1);
      }
      this.eat(',');
      if (Object.keys(entries).length > 100_000) this.fail('a dictionary of more than 100,000 entries');
    }
    return { kind: 'dict', entries };
  }

  /** ( doc-string | [listOp] name = value ... ) after a layer, prim or attribute. */
  metadata(where: string): Record<string, UsdaValue> {
    const meta: Record<string, UsdaValue> = Object.create(null);
    this.expect('(', 'to open metadata');
    while (!this.eat(')')) {
      const doc = this.string();
      if (doc !== null) {
        meta.doc = doc;
        continue;
      }
      let key = this.needIdent('a metadata name');
      if (LIST_OPS.has(key)) key = this.needIdent(`a metadata name after ${key}`);
      if (key === 'variants' || key === 'variantSets' || COMPOSITION.has(key)) this.unread.push(`${key} on ${where}`);
      this.expect('=', `after ${key}`);
      meta[key] = this.value(0);
      this.eat(';');
    }
    return meta;
  }

  layer(): UsdaLayer {
    if (!/^#usda 1\.\d/.test(this.s)) {
      const head = this.s.slice(0, 8);
      if (head.startsWith('PXR-USDC'))
        throw new UsdaError('this is binary USD (usdc): save it as text (.usda) to open it here');
      if (head.startsWith('PK')) throw new UsdaError('this is a USDZ package: export .usda text to open it here');
      throw new UsdaError('not a USD text file (it does not start with "#usda 1.0")');
    }
    this.i = this.s.indexOf('\n');
    if (this.i < 0) this.i = this.s.length;
    const meta = this.peek() === '(' ? this.metadata('the layer') : {};
    if (meta.subLayers !== undefined) this.unread.push('subLayers of the layer');
    const prims: UsdaPrim[] = [];
    while (this.peek() !== '') prims.push(this.prim('', 0));
    return { meta, prims, unread: this.unread };
  }

  prim(parent: string, depth: number): UsdaPrim {
    if (depth >= USDA_LIMITS.maxPrimDepth) this.fail(`prims nested more than ${USDA_LIMITS.maxPrimDepth} deep`);
    if (++this.prims > USDA_LIMITS.maxPrims) this.fail(`more than ${USDA_LIMITS.maxPrims.toLocaleString('en')} prims`);
    const spec = this.needIdent('def, over or class');
    if (spec !== 'def' && spec !== 'over' && spec !== 'class')
      this.fail(`expected def, over or class, found ${JSON.stringify(spec)}`);
    let type = '';
    let name = this.string();
    if (name === null) {
      type = this.needIdent('a prim type or name');
      name = this.string();
      if (name === null) this.fail(`expected the prim's name in quotes after ${type}, found ${this.here()}`);
    }
    const path = `${parent}/${name}`;
    const meta = this.peek() === '(' ? this.metadata(path) : {};
    this.expect('{', `to open the prim ${path}`);
    const attributes = new Map<string, UsdaAttribute>();
    const children: UsdaPrim[] = [];
    while (!this.eat('}')) {
      const c = this.peek();
      if (c === '') this.fail(`the prim ${path} is not closed`);
      const save = this.i,
        saveLine = this.line;
      const word = this.ident();
      if (word === null) this.fail(`expected a property or a prim in ${path}, found ${this.here()}`);
      if (word === 'def' || word === 'over' || word === 'class') {
        this.i = save;
        this.line = saveLine;
        children.push(this.prim(path, depth + 1));
      } else if (word === 'variantSet') this.fail(`variant sets (in ${path}) are not read`);
      else if (word === 'reorder') {
        this.needIdent('what to reorder');
        this.expect('=', 'after reorder');
        this.value(0);
      } else this.property(word, path, attributes);
    }
    return { specifier: spec, type, name, path, meta, attributes, children };
  }

  property(first: string, path: string, attributes: Map<string, UsdaAttribute>): void {
    let word = first;
    if (LIST_OPS.has(word)) word = this.needIdent('a property after a list operation');
    if (word === 'custom') word = this.needIdent('a property type after custom');
    if (word === 'uniform' || word === 'varying' || word === 'config') word = this.needIdent('a property type');
    if (word === 'rel') {
      this.needIdent('a relationship name');
      if (this.eat('=')) this.value(0);
      if (this.peek() === '(') this.metadata(path);
      return;
    }
    let type = word;
    if (this.s.startsWith('[]', this.i)) {
      this.i += 2;
      type += '[]';
    }
    const name = this.needIdent(`an attribute name after ${type}`);
    let value: UsdaValue = null;
    const dot = name.lastIndexOf('.');
    const base = dot > 0 && /\.(timeSamples|connect|spline)$/.test(name) ? name.slice(0, dot) : name;
    const suffix = base === name ? '' : name.slice(dot + 1);
    if (this.eat('=')) value = this.value(0);
    const meta = this.peek() === '(' ? this.metadata(`${path}.${base}`) : {};
    if (suffix === 'connect') return; // a connection carries no value here
    if (suffix === 'spline') {
      this.unread.push(`the spline of ${path}.${base}`);
      return;
    }
    const old = attributes.get(base);
    if (suffix === 'timeSamples') {
      if (value === null || typeof value !== 'object' || value.kind !== 'dict')
        this.fail(`${path}.${base}.timeSamples is not a dictionary of times`);
      const times = Object.keys(value.entries)
        .map(Number)
        .sort((a, b) => a - b);
      if (old && old.value !== null) return; // a default value wins over samples
      if (times.length) {
        this.unread.push(`time samples of ${path}.${base} after the first`);
        attributes.set(base, { type, value: value.entries[String(times[0])] ?? null, meta: old?.meta ?? meta });
      }
      return;
    }
    attributes.set(base, { type, value, meta: { ...(old?.meta ?? {}), ...meta } });
  }
}

/** Reads a .usda text; throws UsdaError with one line (where and what) for anything it does not read. */
export function readUsda(text: string): UsdaLayer {
  if (text.length > USDA_LIMITS.maxChars)
    throw new UsdaError(
      `the file is ${(text.length / 1048576).toFixed(0)} MB; the limit for USD text is ${USDA_LIMITS.maxChars / 1048576} MB`,
    );
  const r = new Reader(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
  return r.layer();
}

/** Numbers of an attribute (flat), or null when it holds none; `tuple` must match when given. */
export function numbersOf(a: UsdaAttribute | undefined, tuple?: number): number[] | null {
  const v = a?.value;
  if (v === null || v === undefined) return null;
  if (typeof v === 'number') return tuple === undefined || tuple === 1 ? [v] : null;
  if (typeof v === 'object' && v.kind === 'numbers') return tuple === undefined || v.tuple === tuple ? v.data : null;
  if (typeof v === 'object' && v.kind === 'list' && v.items.length === 0) return [];
  return null;
}

/** A token or string attribute's text. */
export function textOf(a: UsdaAttribute | undefined): string | undefined {
  return typeof a?.value === 'string' ? a.value : undefined;
}

/** Tokens of a token[] attribute. */
export function tokensOf(a: UsdaAttribute | undefined): string[] {
  const v = a?.value;
  if (v && typeof v === 'object' && v.kind === 'list') return v.items.filter((x): x is string => typeof x === 'string');
  return [];
}
