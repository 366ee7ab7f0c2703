// npm run bench [group...]: runs every bench/*.bench.ts, or only the groups named exactly (`io` is
// io.bench.ts, never foundation.bench.ts); each exports `run(): Promise<Record<string, number>>`,
// figures in ms, medians over repeated runs. Prints them, and ends with one JSON line of all figures.
import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = import.meta.dirname;
const only = process.argv.slice(2);
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.bench.ts'))
  .filter((f) => only.length === 0 || only.some((o) => f === `${o}.bench.ts`))
  .sort();
const unknown = only.filter((o) => !files.includes(`${o}.bench.ts`));
if (unknown.length) {
  const groups = readdirSync(dir)
    .filter((f) => f.endsWith('.bench.ts'))
    .map((f) => f.slice(0, -'.bench.ts'.length));
  console.error(`no bench group ${unknown.join(', ')}; the groups are ${groups.sort().join(', ')}`);
  process.exit(2);
}
const all: Record<string, number> = {};
for (const f of files) {
  const mod = (await import(pathToFileURL(resolve(dir, f)).href)) as { run: () => Promise<Record<string, number>> };
  const figures = await mod.run();
  for (const [k, v] of Object.entries(figures)) {
    console.log(`${f.padEnd(24)} ${k.padEnd(24)} ${v.toFixed(k.endsWith('_us') ? 2 : 3)}`);
    all[k] = Number(v.toFixed(4));
  }
}
console.log(JSON.stringify(all));
