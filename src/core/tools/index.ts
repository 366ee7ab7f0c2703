// The tool registry: tool name -> Tool. The stroke grammar (sketch/grammar.ts) decides which
// name a stroke asks for; a name with no tool here is skipped by the engine with a message.
import type { Tool, ToolName } from './tool.ts';
import { implant } from './implant.ts';
import { lengthen } from './lengthen.ts';
import { cutTool } from './cut.ts';
import { densityTool } from './density.ts';
import { twistTool } from './twist.ts';
import { frizzTool } from './frizz.ts';
import { combTool } from './comb.ts';
import { hairpinTool } from './hairpin.ts';
import { colourTool } from './colour.ts';

export { ToolMessage } from './tool.ts';

export type ToolRegistry = Readonly<Partial<Record<ToolName, Tool>>>;

export const tools: ToolRegistry = {
  implant,
  lengthen,
  cut: cutTool,
  density: densityTool,
  twist: twistTool,
  frizz: frizzTool,
  comb: combTool,
  hairpin: hairpinTool,
  colour: colourTool,
};
