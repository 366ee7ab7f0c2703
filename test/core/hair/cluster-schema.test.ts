import { describe, expect, it } from 'vitest';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import { CLUSTER_FIELDS, isValidCluster, validStyle } from '../../../src/core/hair/cluster-schema.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { parseSessionLog, SESSION_FORMAT, SESSION_VERSION } from '../../../src/core/formats/session-log.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';

const good = makeCluster({
  id: 1,
  points: [
    [0, 10, 0],
    [0, 8, 0],
    [0, 6, 0],
  ],
});
const styleOf = (...clusters: unknown[]): Hairstyle =>
  ({ surface: { kind: 'default-head' }, clusters, nextId: 10 }) as Hairstyle;

// By hand, not saveProject: that writes only the known fields.
const projectText = (style: Hairstyle): string =>
  JSON.stringify({
    format: 'hairsketch',
    version: 1,
    surface: style.surface,
    camera: defaultCamera(800, 600),
    activeColour: [0.1, 0.1, 0.1],
    nextId: style.nextId,
    clusters: style.clusters,
  });
const logText = (style: Hairstyle): string =>
  JSON.stringify({
    format: SESSION_FORMAT,
    version: SESSION_VERSION,
    viewport: { width: 800, height: 600 },
    camera: defaultCamera(800, 600),
    settings: { level: 1, eraser: false, activeColour: [0.1, 0.1, 0.1] },
    style,
    events: [],
  });
const logError = (text: string): string => {
  try {
    parseSessionLog(text);
  } catch (e) {
    return (e as Error).message;
  }
  return 'accepted';
};

describe('one definition of a cluster', () => {
  it('lists exactly the fields makeCluster builds, in the order files write them', () => {
    // clump is optional: makeCluster writes it only above 0, so an unclumped cluster has the fields from before it
    // so are strand lengths (written only when a strand is cut)
    expect(Object.keys(good)).toEqual(CLUSTER_FIELDS.filter((k) => k !== 'clump' && k !== 'strandLengths'));
    expect(Object.keys(makeCluster({ ...good, clump: 0.5, strandLengths: [0.5] }))).toEqual(CLUSTER_FIELDS);
    expect(saveProject({ style: styleOf(good), camera: defaultCamera(), activeColour: [0, 0, 0] })).toContain(
      '{"id":1,"points":[[0,10,0],[0,8,0],[0,6,0]],"twist":[0,0,0],"radius":1,"density":0.5,"frizz":0,' +
        '"colour":[0.16,0.1,0.06],"pins":[],"rootNormal":[0,1,0],"seed":2654435761}',
    );
  });

  it('refuses in a session log exactly what a project refuses, with the same message', () => {
    const bad: [string, unknown][] = [
      ['a point at y = 1500 cm', { ...good, points: [good.points[0], [0, 1500, 0]], twist: [0, 0] }],
      ['a coordinate of 1e300', { ...good, points: [good.points[0], [1e300, 0, 0]], twist: [0, 0] }],
      ['a 100,000-point cluster', { ...good, points: Array(100_000).fill([0, 1, 0]), twist: Array(100_000).fill(0) }],
      ['a density over 1', { ...good, density: 2 }],
      ['an extra field', { ...good, curl: 1 }],
      ['a strand length over 1', { ...good, strandLengths: [0.5, 1.5] }],
      ['lengths for 513 strands', { ...good, strandLengths: Array(513).fill(0.5) }],
    ];
    for (const [what, c] of bad) {
      const style = styleOf(c);
      const project = loadProject(projectText(style));
      expect(project.ok, what).toBe(false);
      const message = project.ok ? '' : project.error;
      const inLog = message.split('; ').map((m) => (m.startsWith('and ') ? m : `style.${m}`));
      expect(logError(logText(style)), what).toBe(`session log is malformed: ${inLog.join('; ')}`);
      expect(validStyle(style), what).toBe(false);
    }
  });

  it('keeps strand lengths through save and load, to the byte', () => {
    const cut = makeCluster({ ...good, strandLengths: Array.from({ length: 512 }, (_, i) => (i % 3 ? 0.25 : 1)) });
    const text = projectText(styleOf(cut));
    const loaded = loadProject(text);
    expect(loaded.ok).toBe(true);
    if (!loaded.ok) return;
    expect(loaded.project.style.clusters[0]!.strandLengths).toEqual(cut.strandLengths);
    expect(projectText(loaded.project.style)).toBe(text);
  });

  it('refuses more clusters than a project may hold, in a session log too', () => {
    const many = Array.from({ length: 10_001 }, (_, i) => ({ ...good, id: i + 1 }));
    expect(logError(logText({ ...styleOf(...many), nextId: 20_000 }))).toMatch(/style\.clusters: .*10000/);
  });

  it('validStyle accepts what a project loads and refuses repeated ids or ids at nextId', () => {
    expect(validStyle(styleOf(good, { ...good, id: 2 }))).toBe(true);
    expect(validStyle(styleOf(good, good))).toBe(false);
    expect(validStyle({ ...styleOf(good), nextId: 1 })).toBe(false);
    expect(isValidCluster({ ...good, points: [[0, Number.NaN, 0], good.points[1]!] })).toBe(false);
  });
});
