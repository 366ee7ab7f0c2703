// The list of tools: the only place a tool is registered. The tool-name type, the stroke grammar,
// the help overlay and the README's grammar table are all derived from it.
import { grammarOf } from '../sketch/grammar.ts';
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

export const TOOLS = [
  implantTool,
  lengthenTool,
  cutTool,
  densityTool,
  twistTool,
  frizzTool,
  combTool,
  hairpinTool,
  colourTool,
  copyTool,
  clumpTool,
];

export type ToolName = (typeof TOOLS)[number]['name'];

/** The stroke grammar of the built-in tools. */
export const GRAMMAR = grammarOf(TOOLS);
