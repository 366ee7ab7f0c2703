// Session logs on any mesh: the log holds the mesh the work started on and every mesh opened
// during the session (with the units and up axis it was read as), and replays on them to the
// same bytes. The real heads (../shared/fixtures/heads) are used where present.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../../src/cli/main.ts';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { readMesh } from '../../../src/core/import/meshes.ts';
import { type EmbeddedMesh, loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { buildSurface } from '../../../src/core/surface/built-surface.ts';
import { parseSessionLog, SessionLogError, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import { engineProject, replaySession } from '../../../src/core/open/replay.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { createDefaultHead } from '../../../src/core/surface/first-head.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { HEADS } from '../../support/paths.ts';
import { penClock } from '../../support/pen-events.ts';
import { testEngine } from '../../support/engine.ts';

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-session-mesh-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const { ptr, tick } = penClock();

/** Three hard pen strokes from points on top of the surface, dragged down the screen (implants). */
function implantThree(e: Engine): void {
  const P = e.surface.mesh.positions;
  let top = -Infinity,
    cx = 0,
    cz = 0;
  for (let i = 0; i < P.length; i += 3) {
    if (P[i + 1]! > top) top = P[i + 1]!;
    cx += P[i]!;
    cz += P[i + 2]!;
  }
  cx /= P.length / 3;
  cz /= P.length / 3;
  for (const [fw, sd] of [
    [3, 0],
    [2, -3],
    [2, 3],
  ] as const) {
    const hit = e.surface.raycast([cx + sd, top + 20, cz + fw], [0, -1, 0]);
    if (!hit) throw new Error('no surface under the stroke');
    const p = project(e.camera, hit.point as Vec3);
    e.handle(ptr('down', p.x, p.y, 0.9));
    for (let k = 1; k <= 40; k++) e.handle(ptr('move', p.x + sd * k * 0.6, p.y + k * 4, 0.9));
    e.handle(ptr('up', p.x + sd * 24, p.y + 160, 0.9));
  }
}

function sameReplay(e: Engine): Engine {
  const text = stringifySessionLog(e.sessionLog());
  const r = replaySession(parseSessionLog(text));
  expect(saveProject(engineProject(r))).toBe(saveProject(engineProject(e)));
  expect(stringifySessionLog(r.sessionLog())).toBe(text); // the replay records the same log
  return r;
}

// a mesh that is not the default head: the parametric head, coarser and cut higher at the neck
const otherHead: EmbeddedMesh = {
  mesh: createDefaultHead({ cell: 0.6, neckBottom: -10 }),
  name: 'long-head.obj',
  sourceUnits: 'mm',
  sourceUpAxis: '+Z',
};

describe('session logs on a loaded mesh', () => {
  it('a mesh opened during the session is recorded with its units and axis, and replays to the same bytes', () => {
    const e = testEngine({ ...defaultSurface('first'), camera: defaultCamera(960, 720) });
    implantThree(e);
    e.loadMesh(otherHead, buildSurface(otherHead.mesh, false), tick());
    expect(e.committed.clusters).toEqual([]);
    expect(e.committed.surface).toMatchObject({ kind: 'mesh', name: 'long-head.obj' });
    implantThree(e);
    expect(e.committed.clusters.length).toBeGreaterThan(0);
    const log = e.sessionLog();
    const ev = log.events.find((x) => x.type === 'surface');
    expect(ev?.type === 'surface' && ev.mesh.source).toEqual({ units: 'mm', upAxis: '+Z' });
    const r = sameReplay(e);
    expect(r.embedded?.name).toBe('long-head.obj');
  });

  it('undo after a mesh load never brings back hair of the previous surface; New is recorded', () => {
    const e = testEngine({ ...defaultSurface('first'), camera: defaultCamera(960, 720) });
    implantThree(e);
    e.loadMesh(otherHead, buildSurface(otherHead.mesh, false), tick());
    e.handle({ type: 'command', name: 'undo', t: tick() });
    expect(e.committed.clusters).toEqual([]);
    implantThree(e);
    e.handle({ type: 'command', name: 'new', t: tick() });
    expect(e.committed.clusters).toEqual([]);
    expect(e.committed.surface.kind).toBe('mesh');
    sameReplay(e);
  });

  it('Home, Front and New frame a mesh loaded off the origin (issue 29, item 3); older logs keep their Home', () => {
    // the head lifted 70 cm, as a full-body model in cm holds it
    const P = otherHead.mesh.positions.slice();
    for (let i = 1; i < P.length; i += 3) P[i]! += 70;
    const lifted: EmbeddedMesh = { ...otherHead, mesh: { ...otherHead.mesh, positions: P } };
    const home = { type: 'key', key: 'Home', ctrl: false, shift: false, alt: false } as const;
    const sees = (e: Engine): boolean => {
      // the mesh's middle is in front of the camera and inside the picture
      const c: Vec3 = [0, 70 + 5, 0];
      const q = project(e.camera, c);
      return q.depth > 0 && q.x > 0 && q.x < e.camera.width && q.y > 0 && q.y < e.camera.height;
    };
    for (const homing of [2, 1] as const) {
      const e = testEngine({ ...defaultSurface('first'), camera: defaultCamera(960, 720), homing });
      e.loadMesh(lifted, buildSurface(lifted.mesh, false), tick());
      expect(sees(e)).toBe(true);
      const framed = e.camera;
      e.handle({ type: 'wheel', x: 400, y: 300, deltaY: 400, t: tick() });
      e.handle({ ...home, t: tick() });
      if (homing === 2) expect(e.camera).toEqual(framed);
      else expect(sees(e)).toBe(false); // the view the session started with: the old head's place
      e.handle({ type: 'command', name: 'new', t: tick() });
      e.handle({ ...home, t: tick() });
      expect(sees(e)).toBe(homing === 2);
      sameReplay(e);
    }
  });

  it('a log that starts on a mesh (an opened project) holds that mesh', () => {
    const style = { surface: { kind: 'mesh' as const, name: 'long-head.obj', hash: '' }, clusters: [], nextId: 1 };
    const scene = buildSurface(otherHead.mesh, false);
    const e0 = testEngine({ ...scene, camera: defaultCamera(800, 600), embedded: otherHead });
    e0.loadMesh(otherHead, scene, 1);
    const surface = e0.committed.surface;
    const e = testEngine({
      ...scene,
      camera: defaultCamera(800, 600),
      style: { ...style, surface },
      embedded: otherHead,
    });
    implantThree(e);
    const log = e.sessionLog();
    expect(log.surface?.name).toBe('long-head.obj');
    sameReplay(e);
    // without the mesh, the log says what is missing
    const bare = JSON.parse(stringifySessionLog(log));
    delete bare.surface;
    expect(() => parseSessionLog(bare)).toThrow(SessionLogError);
    expect(() => parseSessionLog(bare)).toThrow(/recorded on the mesh "long-head.obj", which it does not hold/);
    // a damaged mesh is refused by replay with the reason
    const damaged = JSON.parse(stringifySessionLog(log));
    damaged.surface.positions = damaged.surface.positions.replace(/^..../, 'AAAA');
    expect(() => replaySession(parseSessionLog(damaged))).toThrow(/hashes to/);
  });
});

for (const [file, units] of [
  ['ict-facekit-head.obj', 'cm'],
  ['makehuman-head.obj', 'dm'],
] as const) {
  const path = join(HEADS, file);
  describe.skipIf(!existsSync(path))(`session log on ${file}`, () => {
    it('replays to the same hairstyle, bytes and all; replay -o writes a project that info and export read', async () => {
      const m = await readMesh(readFileSync(path), file, { units });
      const embedded: EmbeddedMesh = { mesh: m.mesh, name: file, sourceUnits: m.units, sourceUpAxis: m.upAxis };
      const e = testEngine({ ...defaultSurface('first'), camera: defaultCamera(960, 720) });
      e.loadMesh(embedded, buildSurface(m.mesh, false), tick());
      implantThree(e);
      expect(e.committed.clusters.length).toBeGreaterThan(0);
      sameReplay(e);

      const log = join(dir, `${file}.session.json`);
      writeFileSync(log, stringifySessionLog(e.sessionLog()));
      const out = join(dir, `${file}.hairsketch.json`);
      expect(await main(['replay', log, '-o', out])).toBe(0);
      const p = loadProject(readFileSync(out, 'utf8'));
      expect(p.ok && p.project.mesh?.name).toBe(file);
      expect(readFileSync(out, 'utf8')).toBe(saveProject(engineProject(e)));
      expect(await main(['info', log, '--json'])).toBe(0);
      expect(await main(['export', log, '--guides', '-o', join(dir, `${file}.usda`)])).toBe(0);
    });
  });
}
if (!existsSync(HEADS)) console.warn(`session-mesh: real-head checks skipped, no ${HEADS}`);
