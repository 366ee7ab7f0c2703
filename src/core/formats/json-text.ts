// Reading JSON text that came from outside: a leading byte-order mark is accepted, nesting is
// bounded before anything walks the value (deep arrays overflow recursive walkers), and a key
// repeated in one object is refused (JSON.parse would silently keep the last one).

/** Deepest nesting of arrays and objects a file may have; real files need fewer than 8. */
export const MAX_JSON_DEPTH = 64;

export type JsonResult =
  | { readonly ok: true; readonly value: unknown }
  | { readonly ok: false; readonly error: string };

/** `clusters[3].points[1][0]` from a path of keys and indices. */
export function formatPath(path: readonly PropertyKey[]): string {
  let s = '';
  for (const k of path) s += typeof k === 'number' ? `[${k}]` : s ? `.${String(k)}` : String(k);
  return s || '(top level)';
}

type Frame = { keys: Set<string> | null; key: string | number };

/** The first problem JSON.parse lets through: too deep, or a duplicate key (with its place). */
function scan(text: string): string | null {
  const stack: Frame[] = [];
  let expectKey = false;
  let duplicate: string | null = null;
  const n = text.length;
  for (let i = 0; i < n; i++) {
    const ch = text.charCodeAt(i);
    if (ch === 34 /* " */) {
      let j = i + 1;
      let escaped = false;
      for (; j < n; j++) {
        const c = text.charCodeAt(j);
        if (c === 92 /* \ */) {
          escaped = true;
          j++;
        } else if (c === 34) break;
      }
      const top = stack[stack.length - 1];
      if (expectKey && top?.keys && duplicate === null) {
        const raw = text.slice(i, j + 1);
        let key = raw.slice(1, -1);
        if (escaped)
          try {
            key = JSON.parse(raw) as string;
          } catch {
            return null; // JSON.parse reports it
          }
        if (top.keys.has(key))
          duplicate = `${formatPath(stack.slice(0, -1).map((f) => f.key))}: the key ${JSON.stringify(key).slice(0, 80)} appears twice`;
        top.keys.add(key);
        top.key = key;
        expectKey = false;
      }
      i = j;
    } else if (ch === 123 /* { */ || ch === 91 /* [ */) {
      if (stack.length >= MAX_JSON_DEPTH)
        return `nested deeper than ${MAX_JSON_DEPTH} levels at character ${i}; a hairsketch file never is`;
      stack.push({ keys: ch === 123 ? new Set() : null, key: ch === 123 ? '' : 0 });
      expectKey = ch === 123;
    } else if (ch === 125 /* } */ || ch === 93 /* ] */) {
      stack.pop();
      expectKey = false;
    } else if (ch === 44 /* , */) {
      const top = stack[stack.length - 1];
      if (top?.keys) expectKey = true;
      else if (top) top.key = (top.key as number) + 1;
    }
  }
  return duplicate;
}

/** Parses JSON text; the message says what is wrong and where. Never throws. */
export function parseJsonText(input: string): JsonResult {
  const text = input.charCodeAt(0) === 0xfeff ? input.slice(1) : input;
  const deep = scan(text);
  if (deep?.startsWith('nested')) return { ok: false, error: deep };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    const msg = (e as Error).message;
    const at = /position (\d+)/.exec(msg);
    const atEnd = /end of JSON|Unterminated/i.test(msg) || (at !== null && Number(at[1]) >= text.trimEnd().length);
    const hint = /\b(NaN|-?Infinity)\b/.test(text)
      ? ' (NaN and Infinity are not numbers in JSON)'
      : atEnd
        ? ' (the file looks truncated)'
        : '';
    return { ok: false, error: `not valid JSON: ${msg}${hint}` };
  }
  if (deep) return { ok: false, error: deep };
  return { ok: true, value };
}
