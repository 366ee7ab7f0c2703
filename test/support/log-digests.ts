// What a session log replays to, as digests: the project it leaves (hairstyle, camera, colour),
// its undo history, and every strand the hairstyle grows (clusters and fill), so a change in any
// of them shows. The profile-log test compares them with the digests pinned when each log was made.
import { createHash } from 'node:crypto';
import { parseSessionLog } from '../../src/core/formats/session-log.ts';
import { engineProject, replaySession } from '../../src/core/open/replay.ts';
import { saveProject } from '../../src/core/formats/project.ts';
import { encodeHistory } from '../../src/core/formats/history-file.ts';
import { hairStrands } from '../../src/core/scene/hair-scene.ts';

export interface LogDigests {
  readonly project: string;
  readonly history: string;
  readonly strands: string;
  /** Strands grown (clusters and fill), to read a difference at a glance. */
  readonly strandCount: number;
}

const sha = (h: ReturnType<typeof createHash>): string => h.digest('hex').slice(0, 32);

export function logDigests(text: string): LogDigests {
  const log = parseSessionLog(text);
  const engine = replaySession(log);
  const project = saveProject(engineProject(engine));
  const history = encodeHistory(engine.historySnapshot());
  const strands = hairStrands(engine.committed, engine.field, engine.surface.mesh);
  const h = createHash('sha256');
  let strandCount = 0;
  // clusters by id and fill groups by their group number (minus their nearest cluster's id), in one order
  const all = new Map<number, { strandCount: number; pointsPerStrand: number; positions: Float32Array }>(
    strands.clusters,
  );
  for (const g of strands.fill.values()) all.set(-g.sourceId, g);
  for (const id of [...all.keys()].sort((a, b) => a - b)) {
    const s = all.get(id)!;
    strandCount += s.strandCount;
    h.update(`${id}:${s.strandCount}:${s.pointsPerStrand};`);
    h.update(new Uint8Array(s.positions.buffer, s.positions.byteOffset, s.positions.byteLength));
    const colours = (s as { colours?: Float32Array }).colours;
    if (colours) h.update(new Uint8Array(colours.buffer, colours.byteOffset, colours.byteLength));
  }
  return {
    project: sha(createHash('sha256').update(project)),
    history: sha(createHash('sha256').update(history)),
    strands: sha(h),
    strandCount,
  };
}
