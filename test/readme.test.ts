// The README is for users and stays true: its grammar table is the tool list's, its links lead
// somewhere, and it stays a page one reads in a few minutes.
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { grammarTable, withTable } from '../scripts/grammar-table.ts';
import { ROOT } from './support/paths.ts';

const readme = readFileSync(resolve(ROOT, 'README.md'), 'utf8');

describe('README.md', () => {
  it('holds the grammar table made from the tool list (npx tsx scripts/grammar-table.ts --write)', () => {
    expect(readme).toContain(grammarTable());
    expect(withTable(readme)).toBe(readme);
  });

  it('links only to files that exist, and is at most 250 lines', () => {
    const links = [...readme.matchAll(/\]\(([^)#]+)\)/g)].map((m) => m[1]!);
    expect(links.length).toBeGreaterThan(0);
    for (const l of links) expect(existsSync(resolve(ROOT, l)), l).toBe(true);
    expect(readme.split('\n').length).toBeLessThanOrEqual(250);
  });
});
