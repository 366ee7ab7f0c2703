// Default head versions: old projects and logs (no version) keep the first head and their bytes;
// new hairstyles (version 2) grow on the mannequin, and every reader keeps the version.
import { createHash } from 'node:crypto';
import { afterAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { tmpdir } from 'node:os';
import { main } from '../../../src/cli/main.ts';
import { emptyHairstyle, NEW_HEAD } from '../../../src/core/hair/hairstyle.ts';
import { loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { describeSurface, projectScene } from '../../../src/core/open/project-scene.ts';
import { parseSessionLog, stringifySessionLog, type PointerInput } from '../../../src/core/formats/session-log.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { FIXTURES } from '../../support/paths.ts';
import { headOf } from '../../../src/core/profile/profile.ts';
import { testEngine } from '../../support/engine.ts';

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-heads-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const sha = (s: string): string => createHash('sha256').update(s).digest('hex');

describe('default head versions', () => {
  it('replays the recorded ponytail log to the bytes it gave before the mannequin existed', async () => {
    const out = join(dir, 'pony.json');
    expect(await main(['replay', resolve(FIXTURES, 'ponytail.session.json'), '-o', out])).toBe(0);
    const text = readFileSync(out, 'utf8');
    expect(sha(text)).toBe('cbac9cc1cc816d65da401083a70298d442dd01df3d630a49f44d3e1d244928c3');
    expect(JSON.parse(text).surface).toEqual({ kind: 'default-head' });
  });

  it('keeps an old project on the first head, byte for byte', () => {
    const style = emptyHairstyle();
    const text = saveProject({ style, camera: defaultCamera(), activeColour: [0.2, 0.1, 0.05] });
    const loaded = loadProject(text);
    if (!loaded.ok) throw new Error(loaded.error);
    expect(loaded.project.style.surface).toEqual({ kind: 'default-head' });
    expect(saveProject(loaded.project)).toBe(text);
    expect(projectScene(loaded.project)).toBe(defaultSurface('first'));
    expect(describeSurface(loaded.project)).toBe('default head');
  });

  it('keeps version 2 through a project and a session log, and builds the mannequin for it', () => {
    const text = saveProject({ style: emptyHairstyle(NEW_HEAD), camera: defaultCamera(), activeColour: [1, 1, 1] });
    expect(JSON.parse(text).surface).toEqual({ kind: 'default-head', version: 2 });
    const loaded = loadProject(text);
    if (!loaded.ok) throw new Error(loaded.error);
    expect(loaded.project.style.surface).toEqual(NEW_HEAD);
    expect(saveProject(loaded.project)).toBe(text);
    expect(projectScene(loaded.project)).toBe(defaultSurface('mannequin'));
    expect(defaultSurface('mannequin').mesh).not.toBe(defaultSurface('first').mesh);
    expect(describeSurface(loaded.project)).toBe('mannequin head');
    const e = testEngine({ ...defaultSurface('mannequin'), camera: defaultCamera(), style: emptyHairstyle(NEW_HEAD) });
    const log = parseSessionLog(stringifySessionLog(e.sessionLog()));
    expect(log.style?.surface).toEqual(NEW_HEAD);
    expect(headOf(log.style?.surface)).toBe('mannequin');
    expect(headOf(undefined)).toBe('first');
  });

  it('refuses a head version it does not know, with a message', () => {
    const text = saveProject({ style: emptyHairstyle(), camera: defaultCamera(), activeColour: [1, 1, 1] });
    const bad = text.replace('{"kind":"default-head"}', '{"kind":"default-head","version":3}');
    expect(bad).not.toBe(text);
    const r = loadProject(bad);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/version/);
  });

  it('replays a log recorded on the mannequin on the mannequin (hairsketch replay)', async () => {
    let t = 0;
    const ptr = (phase: PointerInput['phase'], x: number, y: number): PointerInput => ({
      type: 'pointer',
      phase,
      x,
      y,
      pressure: 0.9,
      pointerType: 'pen',
      eraser: false,
      barrel: false,
      buttons: phase === 'up' ? 0 : 1,
      t: (t += 7),
    });
    const scene = defaultSurface('mannequin');
    const e = testEngine({ ...scene, camera: defaultCamera(960, 720), style: emptyHairstyle(NEW_HEAD) });
    const hit = scene.surface.raycast([5, 60, 3], [0, -1, 0])!;
    const p = project(e.camera, hit.point);
    e.handle(ptr('down', p.x, p.y));
    for (let k = 1; k <= 40; k++) e.handle(ptr('move', p.x + k * 2, p.y + k * 4));
    e.handle(ptr('up', p.x + 80, p.y + 160));
    expect(e.committed.clusters.length).toBe(1);
    // on the first head the same stroke roots somewhere else
    const root = e.committed.clusters[0]!.points[0]!;
    expect(Math.abs(defaultSurface('first').field.distance(root[0], root[1], root[2]))).toBeGreaterThan(0.01);
    const file = join(dir, 'v2.session.json');
    writeFileSync(file, stringifySessionLog(e.sessionLog()));
    const out = join(dir, 'v2.json');
    expect(await main(['replay', file, '-o', out])).toBe(0);
    expect(JSON.parse(readFileSync(out, 'utf8'))).toEqual(JSON.parse(JSON.stringify(e.committed)));
  });
});
