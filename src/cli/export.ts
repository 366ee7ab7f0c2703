// hairsketch export project.json --format usd|abc|obj --guides|--strands -o file
import { streamAbc } from '../core/export/alembic.ts';
import { type ObjUnits, streamObj } from '../core/export/obj.ts';
import type { SeekableSink } from '../core/export/sink.ts';
import { hairStrands } from '../core/scene/hair-scene.ts';
import { streamUsd } from '../core/export/usd.ts';
import { CliError, openProjectFile, writeNotes } from './info.ts';
import { ClosedPipe, oneLine, sameFile, stdoutSink, streamFileAtomic, throughTemporaryFile } from './output.ts';

const USAGE =
  'usage: hairsketch export project.hairsketch.json --format usd|abc|obj [--strands|--guides] [--units cm|m (OBJ)] -o FILE (- for stdout)';

interface ExportArgs {
  readonly project: string;
  readonly format: 'usd' | 'abc' | 'obj';
  readonly mode: 'strands' | 'guides';
  readonly out: string;
  /** OBJ only: write centimetres (default) or metres. */
  readonly units?: ObjUnits;
}

export function parseExportArgs(args: readonly string[]): ExportArgs {
  let project: string | undefined,
    format: string | undefined,
    out: string | undefined,
    mode: 'strands' | 'guides' | undefined,
    units: string | undefined;
  for (let i = 0; i < args.length; i++) {
    const a = args[i]!;
    const value = (): string => {
      const v = args[++i];
      if (v === undefined) throw new CliError(`${a} needs a value`, 2);
      return v;
    };
    if (a === '--format' || a === '-f') format = value();
    else if (a.startsWith('--format=')) format = a.slice(9);
    else if (a === '-o' || a === '--output') out = value();
    else if (a === '--units') units = value();
    else if (a.startsWith('--units=')) units = a.slice(8);
    else if (a === '--strands' || a === '--guides') {
      const m = a === '--strands' ? 'strands' : 'guides';
      if (mode && mode !== m) throw new CliError('choose one of --strands and --guides', 2);
      mode = m;
    } else if (a.startsWith('-') && a !== '-') throw new CliError(`unknown option ${a}`, 2);
    else if (project) throw new CliError(`one project at a time (got ${project} and ${a})`, 2);
    else project = a;
  }
  if (!project) throw new CliError(`no project file given`, 2);
  if (!out) throw new CliError(`no output file given (-o FILE)`, 2);
  if (/\.(usdc|usdz)$/i.test(out)) throw new CliError('hairsketch writes USD as text: name the file .usda', 2);
  const implied = /\.usda?$/i.test(out) ? 'usd' : /\.obj$/i.test(out) ? 'obj' : /\.abc$/i.test(out) ? 'abc' : undefined;
  if (format !== undefined && format !== 'usd' && format !== 'obj' && format !== 'abc')
    throw new CliError(`unknown format ${JSON.stringify(format)}; expected usd, abc or obj`, 2);
  if (format && implied && format !== implied)
    throw new CliError(`--format ${format} does not match the output file's extension (${implied})`, 2);
  format ??= implied;
  if (!format) throw new CliError(`say --format usd, abc or obj (cannot tell from ${JSON.stringify(out)})`, 2);
  if (units !== undefined && units !== 'cm' && units !== 'm')
    throw new CliError(`unknown units ${JSON.stringify(units)}; expected cm or m`, 2);
  if (units !== undefined && format !== 'obj')
    throw new CliError('--units is for OBJ files (USD and Alembic say their units themselves)', 2);
  if (out !== '-' && sameFile(out, project))
    throw new CliError('the output file is the project itself: choose another name with -o', 2);
  return {
    project,
    format: format as ExportArgs['format'],
    mode: mode ?? 'strands',
    out,
    ...(units ? { units: units as ObjUnits } : {}),
  };
}

export async function exportCommand(args: string[]): Promise<number> {
  try {
    const a = parseExportArgs(args);
    // strands need the distance field (a second or so to build); guides only the mesh
    const { project: p, notes, built, mesh } = openProjectFile(a.project, a.mode === 'strands');
    writeNotes('export', a.project, notes);
    const strands = built ? hairStrands(p.style, built.field, built.mesh) : undefined;
    const input = { style: p.style, mesh, mode: a.mode, strands, units: a.units, activeColour: p.activeColour };
    // The file is written as it is made, curve by curve: memory holds the strands, never the
    // whole file's text (docs/safety.md has the figures).
    let size = 0;
    const write = (sink: SeekableSink): void => {
      size =
        a.format === 'usd'
          ? streamUsd(input, sink)
          : a.format === 'abc'
            ? streamAbc(input, sink)
            : streamObj(input, sink);
    };
    if (a.out === '-') {
      try {
        if (a.format === 'abc') throughTemporaryFile(write, stdoutSink);
        else
          write({
            ...stdoutSink,
            writeAt: () => {
              throw new Error('standard output cannot be rewound');
            },
          });
      } catch (e) {
        if (e instanceof ClosedPipe) return 0; // the reader went away (| head): end quietly
        throw e;
      }
    } else {
      try {
        streamFileAtomic(a.out, write);
      } catch (e) {
        const code = (e as NodeJS.ErrnoException).code;
        if (!code) throw e;
        throw new CliError(`cannot write ${a.out} (${code})`);
      }
      const what =
        a.mode === 'guides'
          ? `${p.style.clusters.length} guide curves`
          : `${[...strands!.clusters.values(), ...strands!.fill.values()].reduce((n, s) => n + s.strandCount, 0)} strands`;
      process.stderr.write(`wrote ${a.out}: ${what}, ${(size / 1048576).toFixed(1)} MB\n`);
    }
    return 0;
  } catch (e) {
    const code = e instanceof CliError ? e.code : 1;
    process.stderr.write(`${oneLine(`hairsketch export: ${(e as Error).message}`)}\n${code === 2 ? `${USAGE}\n` : ''}`);
    return code;
  }
}
