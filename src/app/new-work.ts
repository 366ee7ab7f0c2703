// Settings the page gives every engine it makes: work drawn now uses the newer behaviour, while a
// replayed log or a loaded project without them keeps the old one (their absence means off).
import type { EngineOptions } from '../core/engine.ts';
import { DEFAULT_FILL, emptyHairstyle, type Hairstyle, NEW_HEAD } from '../core/hair/hairstyle.ts';

// Fill starts off in the page for now: on a software renderer (and in the browser tests) tens of
// thousands of fill strands make every frame take seconds. F or the Fill button turns it on.
// The comb moves the tips more than the roots (falloff 0.5), and cuts cut strands (issue 11).
export const NEW_WORK: Pick<EngineOptions, 'followHead' | 'fill' | 'comb' | 'strandCuts'> = {
  followHead: true,
  fill: false,
  comb: { falloff: 0.5 },
  strandCuts: true,
};

/** The hairstyle new work starts from: nothing yet on the mannequin head. */
export const newWorkStyle = (): Hairstyle => emptyHairstyle(NEW_HEAD);

/** The same with fill on (the README picture's session). */
export const filledWorkStyle = (): Hairstyle => ({ ...emptyHairstyle(NEW_HEAD), fill: DEFAULT_FILL });
