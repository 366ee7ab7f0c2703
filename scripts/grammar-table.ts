// The README's stroke-grammar table, made from the tool list (a test checks the README holds it):
//   npx tsx scripts/grammar-table.ts          prints it
//   npx tsx scripts/grammar-table.ts --write  puts it into README.md between the markers
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { GrammarRow } from '../src/core/sketch/grammar.ts';
import { GRAMMAR } from '../src/core/tools/index.ts';

export const START = '<!-- grammar: made by scripts/grammar-table.ts from the tool list -->';
export const END = '<!-- grammar end -->';

const levels = (r: GrammarRow): string => (r.levels.length === 3 ? 'any' : r.levels.join(', '));
const gestures = (r: GrammarRow): string => (r.gestures === 'any' ? 'any' : r.gestures.join(' or '));

export function grammarTable(grammar: readonly GrammarRow[] = GRAMMAR): string {
  const rows = grammar.map(
    (r) => `| ${r.tool} | ${gestures(r)} | ${r.end === 'any' ? 'either' : r.end} | ${levels(r)} | ${r.says} |`,
  );
  return ['| tool | gesture | pen end | level | what it does |', '|---|---|---|---|---|', ...rows].join('\n');
}

/** The README with its grammar block replaced by the current table. */
export function withTable(readme: string, table = grammarTable()): string {
  const a = readme.indexOf(START),
    b = readme.indexOf(END);
  if (a < 0 || b < a) throw new Error('README.md has no grammar markers');
  return `${readme.slice(0, a + START.length)}\n${table}\n${readme.slice(b)}`;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const path = resolve(import.meta.dirname, '..', 'README.md');
  if (process.argv.includes('--write')) writeFileSync(path, withTable(readFileSync(path, 'utf8')));
  else console.log(grammarTable());
}
