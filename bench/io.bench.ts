// Project save and load, and the USD and Alembic exports, for a 100,000-strand project (196 full clusters of
// 15 control points on the default head). load_ms counts parse + schema check + every strand
// generated and ready to draw, on the 2-worker strand pool the app uses (load_serial_ms: on
// this thread alone).
import { sampleHairstyle } from '../src/core/hair/sample-style.ts';
import { createNodeStrandPool } from '../src/core/strands/parallel.ts';
import { hairStrands } from '../src/core/scene/hair-scene.ts';
import { loadProject, saveProject, type Project } from '../src/core/formats/project.ts';
import { exportUsd } from '../src/core/export/usd.ts';
import { exportAbc } from '../src/core/export/alembic.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { defaultCamera } from '../src/core/view/camera.ts';
import { medianMs } from './util.ts';

export async function run(): Promise<Record<string, number>> {
  const { surface, field, mesh } = defaultSurface('first');
  const style = sampleHairstyle(surface, field, 196, { points: 15 });
  const project: Project = { style, camera: defaultCamera(), activeColour: [0.3, 0.2, 0.1] };
  const text = saveProject(project);
  const strands = hairStrands(style, field);
  let n = 0;
  for (const s of strands.clusters.values()) n += s.strandCount;
  if (n < 100_000) throw new Error(`the bench project has ${n} strands, expected 100,000 or more`);

  const save_ms = await medianMs(() => saveProject(project), 15, 3);
  const pool = createNodeStrandPool(field.grid, 2);
  const load_ms = await medianMs(
    async () => {
      const r = loadProject(text);
      if (!r.ok) throw new Error(r.error);
      return pool.generate(r.project.style.clusters);
    },
    7,
    2,
  );
  pool.close();
  const load_serial_ms = await medianMs(
    () => {
      const r = loadProject(text);
      if (!r.ok) throw new Error(r.error);
      return hairStrands(r.project.style, field);
    },
    7,
    2,
  );
  const parse_ms = await medianMs(() => loadProject(text), 15, 3);
  const export_usd_ms = await medianMs(() => exportUsd({ style, mesh, mode: 'strands', strands }), 9, 2);
  const export_abc_ms = await medianMs(() => exportAbc({ style, mesh, mode: 'strands', strands }), 9, 2);
  return { save_ms, load_ms, load_serial_ms, load_parse_only_ms: parse_ms, export_usd_ms, export_abc_ms };
}
