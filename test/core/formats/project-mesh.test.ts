// An embedded mesh is checked on load as export will use it, and its scalp weights are hashed.
import { describe, expect, it } from 'vitest';
import { demoProject } from '../../support/demo-project.ts';
import { meshHash } from '../../../src/core/formats/mesh-hash.ts';
import { loadProject, saveProject, type Project } from '../../../src/core/formats/project.ts';
import type { TriMesh } from '../../../src/core/surface/mesh.ts';

const positions = new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10]);
const indices = new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
const scalp = new Float32Array([1, 1, 0, 0.5]);

function withMesh(mesh: TriMesh, hash = meshHash(mesh)): Project {
  const p = demoProject({ clusters: 0, points: 2, density: 0 });
  return {
    ...p,
    style: { ...p.style, surface: { kind: 'mesh', name: 'tetra.obj', hash } },
    mesh: { mesh, name: 'tetra.obj', sourceUnits: 'cm', sourceUpAxis: '+Y' },
  };
}
const load = (text: string) => {
  const r = loadProject(text);
  return r.ok ? r.project : r.error;
};

describe('embedded meshes', () => {
  it('hash as before when they have no scalp weights (the value older files carry)', () => {
    expect(meshHash({ positions, indices })).toBe('9c08f6a7c569da8c');
  });

  it('cover the scalp weights: a changed weight is refused as damage', () => {
    const text = saveProject(withMesh({ positions, indices, scalp }));
    expect(meshHash({ positions, indices, scalp })).not.toBe(meshHash({ positions, indices }));
    const raw = JSON.parse(text);
    const other = Buffer.from(new Float32Array([1, 1, 0, 0.25]).buffer).toString('base64');
    raw.surface.scalp = other;
    expect(load(JSON.stringify(raw))).toMatch(/^surface\.hash: the mesh data hashes to [0-9a-f]{16}, not /);
  });

  it('load a file written before the hash covered scalp weights, and save it with the new hash', () => {
    const old = withMesh({ positions, indices, scalp }, meshHash({ positions, indices }));
    const raw = JSON.parse(saveProject(withMesh({ positions, indices, scalp })));
    raw.surface.hash = old.style.surface.kind === 'mesh' ? old.style.surface.hash : '';
    const p = load(JSON.stringify(raw));
    if (typeof p === 'string') throw new Error(p);
    expect(p.style.surface).toEqual({ kind: 'mesh', name: 'tetra.obj', hash: meshHash({ positions, indices, scalp }) });
    expect(load(saveProject(p))).toEqual(p);
  });

  it('are refused on load when export would refuse them (every triangle degenerate)', () => {
    const flat = new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0]);
    expect(load(saveProject(withMesh({ positions: flat, indices })))).toBe(
      'surface: every triangle of the mesh is degenerate (zero area)',
    );
  });
});
