// Every engine the page makes is new work (a fresh page, an opened project, the autosave brought
// back): the newest settings, and fill builds on a worker beside the page's thread.
import { Engine, type EngineOptions } from '../core/engine/engine.ts';
import { newWorkSettings } from '../core/engine/new-work.ts';
import { emptyHairstyle, type Hairstyle, NEW_HEAD } from '../core/hair/hairstyle.ts';
import { NEW_FILL, type SessionSettings } from '../core/profile/profile.ts';
import { FillPool } from '../core/strands/fill-pool.ts';
import { webWorkerLike } from '../core/strands/pool.ts';
import type { FieldGrid } from '../core/surface/distance-field.ts';

/** The hairstyle new work starts from: nothing yet on the mannequin head, fill (version 2) on. */
export const newWorkStyle = (): Hairstyle => ({ ...emptyHairstyle(NEW_HEAD), fill: NEW_FILL });

/** A worker for full fill builds (the page's thread shapes the other half). */
export const pageFillPool = (grid: FieldGrid): FillPool =>
  new FillPool(grid, () =>
    webWorkerLike(new Worker(new URL('../core/strands/web-worker.ts', import.meta.url), { type: 'module' })),
  );

export function newWorkEngine(
  opts: Omit<EngineOptions, 'settings' | 'fillPool'> & {
    readonly start?: Partial<Pick<SessionSettings, 'level' | 'eraser' | 'activeColour' | 'mirrorPlane'>>;
  },
): Engine {
  const { start, ...rest } = opts;
  return new Engine({ ...rest, settings: newWorkSettings(start), fillPool: pageFillPool });
}
