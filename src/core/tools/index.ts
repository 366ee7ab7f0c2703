// The list of tools: the only place a tool is registered. Its order is the grammar's (the first
// trigger that matches a stroke wins; a tool may say `before` another to go in front of it), and
// it only grows at its end: a session log records how many tools there were when it was drawn
// (the profile's toolCount), so it replays with exactly those. The tool-name type, the stroke
// grammar, the help overlay and the README's grammar table are all derived from it.
import { checkGrammar, grammarOf } from '../sketch/grammar.ts';
import { colourTool } from './colour.ts';
import { clumpTool } from './clump.ts';
import { combTool } from './comb.ts';
import { copyTool } from './copy.ts';
import { cutTool } from './cut.ts';
import { densityTool } from './density.ts';
import { frizzTool } from './frizz.ts';
import { hairpinTool } from './hairpin.ts';
import { implantTool } from './implant.ts';
import { lengthenTool } from './lengthen.ts';
import { twistTool } from './twist.ts';
import type { Tool } from './tool.ts';

export const TOOLS = [
  colourTool,
  hairpinTool,
  copyTool, // before cutting: an eraser drag that follows an eraser tap is a copy
  cutTool,
  densityTool,
  twistTool,
  frizzTool,
  clumpTool,
  lengthenTool,
  combTool,
  implantTool,
];

export type ToolName = (typeof TOOLS)[number]['name'];

/** The tools a session can choose: the first `count` of the list (its profile's toolCount). */
export function toolsOf(count: number): readonly Tool<ToolName>[] {
  if (!(count >= 1 && count <= TOOLS.length))
    throw new Error(`the work names ${count} tools; this hairsketch has ${TOOLS.length}: it was made by a newer one`);
  return count === TOOLS.length ? TOOLS : TOOLS.slice(0, count);
}

/** The stroke grammar of the built-in tools. */
export const GRAMMAR = grammarOf(TOOLS);

// A trigger that takes another tool's first tap is a mistake in the list: refuse it at start-up.
const clashes = checkGrammar(GRAMMAR);
if (clashes.length) throw new Error(`the tool list's grammar: ${clashes.join('; ')}`);
