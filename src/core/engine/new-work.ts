// The settings new work is made with: the newest behaviours, every tool there is, and the
// features artists asked for (curves that follow the head, fill, the 3D comb with the tips moving
// more, strand cuts). A replayed log or a loaded project without them keeps the old behaviour.
import { DEFAULT_COLOUR } from '../hair/cluster.ts';
import { NEWEST, type SessionSettings } from '../profile/profile.ts';
import { TOOLS } from '../tools/index.ts';

export function newWorkSettings(
  start: Partial<Pick<SessionSettings, 'level' | 'eraser' | 'activeColour' | 'mirrorPlane'>> = {},
): SessionSettings {
  return {
    level: 3,
    eraser: false,
    activeColour: DEFAULT_COLOUR as [number, number, number],
    ...start,
    ...NEWEST,
    tools: TOOLS.length,
    followHead: true,
    fill: true,
    comb: { falloff: 0.5 },
    strandCuts: true,
  };
}
