// Settings the page gives every engine it makes: work drawn now uses the newer behaviour, while a
// replayed log or a loaded project without them keeps the old one (their absence means off).
import type { EngineOptions } from '../core/engine.ts';

export const NEW_WORK: Pick<EngineOptions, 'followHead' | 'fill'> = { followHead: true, fill: true };
