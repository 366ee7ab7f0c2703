// hairsketch info project.json: what a project holds (clusters, strands, points, surface); a
// session log is replayed first.
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import { type GuidesImport, importUsdGuides } from '../core/import/usd-guides.ts';
import { USDA_LIMITS } from '../core/import/usda-reader.ts';
import { loadProject, PROJECT_LIMITS, type Project } from '../core/formats/project.ts';
import { describeSurface, hairCounts, surfaceMesh } from '../core/open/project-scene.ts';
import { escapeControl, oneLine } from './output.ts';
import { parseSessionLog, SessionLogError } from '../core/formats/session-log.ts';
import { engineProject, replaySession } from '../core/open/replay.ts';

export class CliError extends Error {
  constructor(
    message: string,
    readonly code = 1,
  ) {
    super(message);
  }
}

const isUsd = (path: string): boolean => /\.usda?$/i.test(path);

/** A file's text after checking it is a file within the size limit for what it is. */
export function readCheckedText(path: string): string {
  let size: number;
  try {
    const st = statSync(path);
    if (!st.isFile()) throw new CliError(`${path}: not a file`);
    size = st.size;
  } catch (e) {
    if (e instanceof CliError) throw e;
    throw new CliError(`${path}: cannot read it (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
  const limit = isUsd(path) ? USDA_LIMITS.maxChars : PROJECT_LIMITS.maxFileChars;
  if (size > limit)
    throw new CliError(
      `${path}: the file is ${(size / 1048576).toFixed(1)} MB; the limit for ${isUsd(path) ? 'USD text' : 'a project'} is ${limit / 1048576} MB`,
    );
  return readFileSync(path, 'utf8');
}

/**
 * Reads and checks a project file, or throws a CliError that says what is wrong with it. A
 * session log is replayed and a .usda guides file opened as clusters first.
 */
export function readProjectFile(path: string): Project {
  const text = readCheckedText(path);
  if (isUsd(path)) return guidesImport(path, text).project;
  if (/^\s*\{\s*"format"\s*:\s*"hairsketch-session"/.test(text.slice(0, 256))) return replayedProject(path, text);
  const r = loadProject(text);
  if (!r.ok) throw new CliError(`${path}: ${r.error}`);
  return r.project;
}

/** A .usda guides file as a project: its curves opened as clusters on its mesh. */
export function guidesImport(path: string, text: string): GuidesImport {
  try {
    return importUsdGuides(text, basename(path));
  } catch (e) {
    throw new CliError(`${path}: ${(e as Error).message}`);
  }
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
        : 'usage: hairsketch info project.hairsketch.json|session.json|guides.usda [--json]\n',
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
