// Writes test/fixtures/strokes/<kind>.json from test/support/stroke-fixtures.ts:
//   npx tsx scripts/stroke-fixtures.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { fixtureStrokes, FIXTURE_PARAMS } from '../test/support/stroke-fixtures.ts';
import type { Gesture } from '../src/core/sketch/gestures/recognize.ts';
const dir = resolve(import.meta.dirname, '..', 'test', 'fixtures', 'strokes');
mkdirSync(dir, { recursive: true });
for (const kind of Object.keys(FIXTURE_PARAMS) as Gesture[]) {
  writeFileSync(resolve(dir, `${kind}.json`), JSON.stringify(fixtureStrokes(kind)) + '\n');
}
console.log(`wrote ${dir}`);
