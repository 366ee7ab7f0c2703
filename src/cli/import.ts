// hairsketch import guides.usda -o x.hairsketch.json: a USD guides file (hairsketch's own
// `USD guides` export or strands file, or hair curves from Blender) opened as clusters on its mesh,
// checked as a project load checks it, written as a project; what was assumed or left out on the
// way is said on standard error, a line each.
import { PROJECT_EXTENSION, saveProject } from '../core/formats/project.ts';
import { CliError, guidesImport, readCheckedText, writeNotes } from './info.ts';
import { oneLine, sameFile, writeFileAtomic } from './output.ts';

const USAGE = 'usage: hairsketch import guides.usda -o out.hairsketch.json';

export async function importCommand(args: string[]): Promise<number> {
  try {
    let input: string | undefined, out: string | undefined;
    for (let i = 0; i < args.length; i++) {
      const a = args[i]!;
      if (a === '-o' || a === '--output') {
        out = args[++i];
        if (out === undefined) throw new CliError(`${a} needs a value`, 2);
      } else if (a.startsWith('-')) throw new CliError(`unknown option ${a}`, 2);
      else if (input) throw new CliError(`one file at a time (got ${input} and ${a})`, 2);
      else input = a;
    }
    if (!input) throw new CliError('no .usda file given', 2);
    if (!/\.usda?$/i.test(input)) throw new CliError(`${input}: import reads USD text files (.usda)`, 2);
    if (!out) throw new CliError('no output file given (-o name.hairsketch.json)', 2);
    if (!out.toLowerCase().endsWith(PROJECT_EXTENSION))
      throw new CliError(`the output is a project: name it ...${PROJECT_EXTENSION}`, 2);
    if (sameFile(out, input)) throw new CliError('the output file is the input itself: choose another name with -o', 2);
    const { project, notes } = guidesImport(input, readCheckedText(input));
    try {
      writeFileAtomic(out, saveProject(project));
    } catch (e) {
      throw new CliError(`cannot write ${out} (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
    }
    const where = project.mesh ? `the mesh from ${input}` : 'the default head';
    process.stderr.write(`${oneLine(`wrote ${out}: ${project.style.clusters.length} clusters on ${where}`)}\n`);
    writeNotes('import', input, notes);
    return 0;
  } catch (e) {
    const code = e instanceof CliError ? e.code : 1;
    process.stderr.write(`${oneLine(`hairsketch import: ${(e as Error).message}`)}\n${code === 2 ? `${USAGE}\n` : ''}`);
    return code;
  }
}
