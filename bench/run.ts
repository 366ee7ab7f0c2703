// npm run bench: runs every bench/*.bench.ts (each exports `run(): Promise<Record<string, number>>`,
// figures in ms, medians over repeated runs), prints them, and ends with one JSON line of all figures.
import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = import.meta.dirname;
const only = process.argv.slice(2);
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.bench.ts'))
  .filter((f) => only.length === 0 || only.some((o) => f.includes(o)))
  .sort();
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
