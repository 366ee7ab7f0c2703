// hairsketch replay session.json -o out.json: runs a recorded session log through the same engine
// as the page, in Node, on the surface the log holds, and writes the resulting project or hairstyle.
import { readFileSync } from 'node:fs';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import { parseSessionLog, SessionLogError } from '../core/formats/session-log.ts';
import { PROJECT_EXTENSION, saveProject } from '../core/formats/project.ts';
import { engineProject, replaySession } from '../core/open/replay.ts';
import { oneLine, sameFile, writeFileAtomic } from './output.ts';

const USAGE =
  'usage: hairsketch replay <session.json> -o <out.hairsketch.json> (a project; any other name: the bare hairstyle)\n';

/**
 * The hairstyle as written by replay: the Hairstyle value itself (surface, clusters in order with
 * every field, nextId). The one place to change when the project file format takes over.
 */
export function hairstyleJson(style: Hairstyle): string {
  return JSON.stringify(style, null, 1) + '\n';
}

export async function replayCommand(args: string[]): Promise<number> {
  let input: string | undefined;
  let output: string | undefined;
  for (let i = 0; i < args.length; i++) {
    const a = args[i]!;
    if (a === '-o' || a === '--output') output = args[++i];
    else if (a === '-h' || a === '--help') {
      process.stdout.write(USAGE);
      return 0;
    } else if (a.startsWith('-')) {
      process.stderr.write(`hairsketch replay: unknown option '${a}'\n${USAGE}`);
      return 2;
    } else if (!input) input = a;
    else {
      process.stderr.write(`hairsketch replay: unexpected argument '${a}'\n${USAGE}`);
      return 2;
    }
  }
  if (!input || !output) {
    process.stderr.write(USAGE);
    return 2;
  }
  if (sameFile(output, input)) {
    process.stderr.write('hairsketch replay: the output file is the session log itself: choose another name with -o\n');
    return 2;
  }
  let text: string;
  try {
    text = readFileSync(input, 'utf8');
  } catch (e) {
    process.stderr.write(`${oneLine(`hairsketch replay: cannot read ${input}: ${(e as Error).message}`)}\n`);
    return 1;
  }
  try {
    const log = parseSessionLog(text);
    const engine = replaySession(log);
    // a project (surface embedded) for .hairsketch.json; the bare hairstyle value otherwise, as before
    const project = output.toLowerCase().endsWith(PROJECT_EXTENSION);
    writeFileAtomic(output, project ? saveProject(engineProject(engine)) : hairstyleJson(engine.committed));
    process.stdout.write(
      `${input}: ${log.events.length} events -> ${engine.committed.clusters.length} clusters, written to ${output}\n`,
    );
    return 0;
  } catch (e) {
    const msg = e instanceof SessionLogError ? e.message : `replay failed: ${(e as Error).message}`;
    process.stderr.write(`${oneLine(`hairsketch replay: ${input}: ${msg}`)}\n`);
    return 1;
  }
}
