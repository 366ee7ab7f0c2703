// hairsketch info project.json: what a project holds (clusters, strands, points, surface); a
// session log is replayed first.
import { readFileSync, statSync } from 'node:fs';
import { loadProject, PROJECT_LIMITS, type Project } from '../core/io/project.ts';
import { describeSurface, hairCounts, surfaceMesh } from '../core/io/project-surface.ts';
import { escapeControl, oneLine } from './output.ts';
import { parseSessionLog, SessionLogError } from '../core/io/session.ts';
import { engineProject, replaySession } from '../core/io/session-scene.ts';

export class CliError extends Error {
  constructor(
    message: string,
    readonly code = 1,
  ) {
    super(message);
  }
}

/** Reads and checks a project file, or throws a CliError that says what is wrong with it. */
export function readProjectFile(path: string): Project {
  let size: number;
  try {
    const st = statSync(path);
    if (!st.isFile()) throw new CliError(`${path}: not a file`);
    size = st.size;
  } catch (e) {
    if (e instanceof CliError) throw e;
    throw new CliError(`${path}: cannot read it (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
  if (size > PROJECT_LIMITS.maxFileChars)
    throw new CliError(
      `${path}: the file is ${(size / 1048576).toFixed(1)} MB; the limit for a project is ${PROJECT_LIMITS.maxFileChars / 1048576} MB`,
    );
  const text = readFileSync(path, 'utf8');
  if (/^\s*\{\s*"format"\s*:\s*"hairsketch-session"/.test(text.slice(0, 256))) return replayedProject(path, text);
  const r = loadProject(text);
  if (!r.ok) throw new CliError(`${path}: ${r.error}`);
  return r.project;
}

/** A session log given where a project is expected: replayed on its own surface first. */
function replayedProject(path: string, text: string): Project {
  try {
    return engineProject(replaySession(parseSessionLog(text)));
  } catch (e) {
    throw new CliError(
      `${path}: ${e instanceof SessionLogError ? e.message : `replay failed: ${(e as Error).message}`}`,
    );
  }
}

export async function infoCommand(args: string[]): Promise<number> {
  const json = args.includes('--json');
  const files = args.filter((a) => a !== '--json');
  const bad = files.find((a) => a.startsWith('-'));
  if (bad || files.length !== 1) {
    process.stderr.write(
      bad
        ? `${oneLine(`hairsketch info: unknown option ${bad}`)}\n`
        : 'usage: hairsketch info project.hairsketch.json|session.json [--json]\n',
    );
    return 2;
  }
  try {
    const p = readProjectFile(files[0]!);
    const mesh = surfaceMesh(p);
    const counts = hairCounts(p.style);
    const info = {
      ...counts,
      surface: escapeControl(describeSurface(p)),
      surfaceVertices: mesh.positions.length / 3,
      surfaceTriangles: mesh.indices.length / 3,
    };
    if (json) process.stdout.write(JSON.stringify(info) + '\n');
    else
      process.stdout.write(
        `clusters  ${info.clusters}\nstrands   ${info.strands}\npoints    ${info.points} (${info.controlPoints} control points)\n` +
          `surface   ${info.surface}: ${info.surfaceVertices} vertices, ${info.surfaceTriangles} triangles\n`,
      );
    return 0;
  } catch (e) {
    process.stderr.write(`${oneLine(`hairsketch info: ${(e as Error).message}`)}\n`);
    return e instanceof CliError ? e.code : 1;
  }
}
