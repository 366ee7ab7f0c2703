// ours -> USD guides (or strands) -> Blender 5.0.1 (bpy: its USD import, then its USD export) ->
// ours: every cluster parameter exactly, points within 1e-4 cm, and the hairstyle's settings (fill
// with every key, next id, active colour). Blender renames our primvars (`hairsketch_x`) and keeps
// them at float precision; the record and settings ride as custom properties, which it keeps.
// Skipped only where .venv/bin/python cannot import bpy (CI installs it, so there it must run).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { clusterJson, exactJson } from '../../../src/core/formats/project.ts';
import { clusterFields } from '../../../src/core/hair/cluster-schema.ts';
import { exportUsd } from '../../../src/core/export/usd.ts';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import type { FillSetting, Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { sampleHairstyle } from '../../../src/core/hair/sample-style.ts';
import { importUsdGuides } from '../../../src/core/import/usd-guides.ts';
import { hairStrands } from '../../../src/core/scene/hair-scene.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { ROOT } from '../../support/paths.ts';

const PY = resolve(ROOT, '.venv', 'bin', 'python');
const ROUND_TRIP = resolve(ROOT, 'test', 'support', 'blender_usd_round_trip.py');
const hasBpy = existsSync(PY) && spawnSync(PY, ['-c', 'import bpy'], { stdio: 'ignore' }).status === 0;
if (!hasBpy && process.env.CI === 'true') throw new Error(`CI needs the bpy module in ${PY} (.ci/run installs it)`);
if (!hasBpy)
  console.warn(`blender-round-trip: skipped, ${PY} -c 'import bpy' fails (.venv/bin/pip install bpy==5.0.1)`);

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-blender-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** The file after Blender imported it and exported it again. */
function throughBlender(name: string, bytes: Uint8Array): string {
  const input = join(dir, `${name}.usda`),
    output = join(dir, `${name}-blender.usda`);
  writeFileSync(input, bytes);
  const r = spawnSync(PY, [ROUND_TRIP, input, output], { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`blender_usd_round_trip.py failed (${r.status}): ${r.stderr.slice(-2000)}`);
  return readFileSync(output, 'utf8');
}

describe.skipIf(!hasBpy)('a round trip through Blender 5.0.1', () => {
  const d = defaultSurface('first');
  const base = sampleHairstyle(d.surface, d.field, 8, { points: 7, density: 0.05 });
  // every parameter away from its default and not a float32 value, so each has to come back exactly
  const style: Hairstyle = {
    ...base,
    nextId: base.nextId + 17,
    // today's keys and ones a later hairsketch adds: every key of the setting travels
    fill: { on: true, density: 0.0371, version: 2, reach: 6.25, fade: 1.1 } as FillSetting,
    clusters: base.clusters.map((c, i) =>
      makeCluster({
        ...c,
        twist: c.points.map((_, k) => k * 17.123456789 * (i % 2 ? -1 : 1)),
        pins: i % 3 ? [2, 5] : [],
        radius: 0.5 + i / 7,
        density: 0.01 + i / 301,
        frizz: i / 13,
        clump: i % 2 ? i / 11 : 0,
        colour: [i / 65535, 0.3 + i / 97, 0.987654321],
        seed: 4294967295 - i * 1e8,
        ...(i === 3 ? { strandLengths: [0.123456789, 1, 0.5, 0.25] } : {}),
      }),
    ),
  };
  const activeColour = [0.11, 0.222, 0.3333] as const;

  it('guides: every cluster parameter exactly, points within 1e-4 cm, the fill setting, next id and active colour', () => {
    const text = throughBlender('guides', exportUsd({ style, mesh: d.mesh, mode: 'guides', activeColour }));
    // it is Blender's file: our primvars under its spelling, our properties without userProperties:
    expect(text).toContain('primvars:hairsketch_radius');
    expect(text).not.toContain('primvars:hairsketch:radius');
    expect(text).toMatch(/custom string hairsketch:clusters = /);
    expect(text).toContain('metersPerUnit = 1');

    const back = importUsdGuides(text, 'guides-blender.usda');
    const s = back.project.style;
    expect(s.surface).toEqual({ kind: 'default-head' });
    expect(s.clusters.map((c) => c.id)).toEqual(style.clusters.map((c) => c.id));
    let worst = 0;
    s.clusters.forEach((g, i) => {
      const w = style.clusters[i]!;
      // every field but the points, to the last bit (-0 included)
      expect(exactJson(clusterFields(g, ['points']))).toBe(exactJson(clusterFields(w, ['points'])));
      expect(g.points).toHaveLength(w.points.length);
      g.points.forEach((p, k) => {
        for (let j = 0; j < 3; j++) worst = Math.max(worst, Math.abs(p[j]! - w.points[k]![j]!));
      });
    });
    expect(worst).toBeLessThanOrEqual(1e-4);
    expect(s.fill).toEqual(style.fill);
    expect(s.nextId).toBe(style.nextId);
    expect(back.project.activeColour).toEqual(activeColour);
    expect(back.notes.join('; ')).not.toMatch(/not read|defaults|changed|moved|resampled/);
  });

  it('strands: the clusters back from the record Blender kept with them', () => {
    const strands = hairStrands(style, d.field, d.mesh);
    const text = throughBlender('strands', exportUsd({ style, mesh: d.mesh, mode: 'strands', strands, activeColour }));
    const back = importUsdGuides(text, 'strands-blender.usda');
    expect(back.project.style.clusters.map(clusterJson)).toEqual(style.clusters.map(clusterJson));
    expect(back.project.style.fill).toEqual(style.fill);
    expect(back.project.style.nextId).toBe(style.nextId);
    expect(back.notes.join('; ')).toMatch(/8 clusters from the record hairsketch wrote with these \d+ strands/);
  });
});
