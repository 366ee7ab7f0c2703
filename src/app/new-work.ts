// Settings the page gives every engine it makes: work drawn now uses the newer behaviour, while a
// replayed log or a loaded project without them keeps the old one (their absence means off).
import type { EngineOptions } from '../core/engine/engine.ts';
import { DEFAULT_FILL, emptyHairstyle, type Hairstyle, NEW_HEAD } from '../core/hair/hairstyle.ts';

// New hairstyles have fill between the clusters (issue 10); F or the Fill button turns it off.
// Old projects and logs without the setting keep no fill. The comb moves the tips more than the
// roots (falloff 0.5), and cuts cut strands (issue 11).
export const NEW_WORK: Pick<EngineOptions, 'followHead' | 'fill' | 'comb' | 'strandCuts'> = {
  followHead: true,
  fill: true,
  comb: { falloff: 0.5 },
  strandCuts: true,
};

/** The hairstyle new work starts from: nothing yet on the mannequin head, fill on. */
export const newWorkStyle = (): Hairstyle => ({ ...emptyHairstyle(NEW_HEAD), fill: DEFAULT_FILL });
