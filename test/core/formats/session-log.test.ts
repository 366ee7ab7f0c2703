import { afterAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { parseSessionLog, SessionLogError, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import { main } from '../../../src/cli/main.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { penClock } from '../../support/pen-events.ts';
import { testEngine } from '../../support/engine.ts';

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-replay-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const { ptr } = penClock();

/** A scalp point of the default head seen from the camera: straight down onto the crown, a bit forward. */
function scalpPixel(e: Engine, forward: number, side: number): [number, number] {
  const hit = e.surface.raycast([side, 60, forward], [0, -1, 0])!;
  const p = project(e.camera, hit.point as Vec3);
  return [p.x, p.y];
}

describe('hairsketch replay', () => {
  it('writes the same hairstyle the engine built', async () => {
    const scene = defaultSurface('first');
    const e = testEngine({ ...scene, camera: defaultCamera(960, 720) });
    for (const [fw, sd] of [
      [6, 0],
      [5, -4],
      [5, 4],
    ] as const) {
      const [x, y] = scalpPixel(e, fw, sd);
      e.handle(ptr('down', x, y, 0.9));
      for (let k = 1; k <= 40; k++) e.handle(ptr('move', x + sd * k * 0.6, y + k * 4, 0.9));
      e.handle(ptr('up', x + sd * 24, y + 160, 0.9));
    }
    expect(e.committed.clusters.length).toBe(3);
    const file = join(dir, 'session.json');
    writeFileSync(file, stringifySessionLog(e.sessionLog()));
    const out = join(dir, 'out.json');
    expect(await main(['replay', file, '-o', out])).toBe(0);
    expect(JSON.parse(readFileSync(out, 'utf8'))).toEqual(JSON.parse(JSON.stringify(e.committed)));
  });

  it('malformed logs give a clear message and exit 1', async () => {
    const cases: [string, RegExp][] = [
      ['{ not json', /not JSON/],
      ['[]', /must be a JSON object|not a session log/],
      ['{"format":"something-else"}', /not a session log/],
      ['{"format":"hairsketch-session","version":99}', /newer/],
      [
        JSON.stringify({ format: 'hairsketch-session', version: 1, viewport: { width: 10, height: 10 } }),
        /malformed: camera/,
      ],
    ];
    const good = JSON.parse(
      stringifySessionLog(testEngine({ ...defaultSurface('first'), camera: defaultCamera() }).sessionLog()),
    );
    cases.push([JSON.stringify({ ...good, events: [{ type: 'pointer', phase: 'down', x: 'left' }] }), /events\[0\]/]);
    cases.push([JSON.stringify({ ...good, events: [{ type: 'teleport', t: 0 }] }), /events\[0\]/]);
    for (const [text, msg] of cases) {
      expect(() => parseSessionLog(text)).toThrow(SessionLogError);
      expect(() => parseSessionLog(text)).toThrow(msg);
      const file = join(dir, 'bad.json');
      writeFileSync(file, text);
      const errs: string[] = [];
      const orig = process.stderr.write.bind(process.stderr);
      process.stderr.write = ((s: string) => {
        errs.push(String(s));
        return true;
      }) as typeof process.stderr.write;
      try {
        expect(await main(['replay', file, '-o', join(dir, 'never.json')])).toBe(1);
      } finally {
        process.stderr.write = orig;
      }
      expect(errs.join('')).toMatch(msg);
    }
    expect(await main(['replay'])).toBe(2);
  });
});
