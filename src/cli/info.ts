// hairsketch info project.json: what a project holds (clusters, the strands a strands export
// writes: the clusters' and the fill's, points, the fill setting, the surface); a session log is
// replayed first, a .usda opened first.
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import { type GuidesImport, importUsdGuides } from '../core/import/usd-guides.ts';
import { USDA_LIMITS } from '../core/import/usda-reader.ts';
import { loadProject, PROJECT_LIMITS, type Project } from '../core/formats/project.ts';
import {
  describeSurface,
  openProject,
  strandsCounts,
  surfaceMesh,
  withRootsOnSurface,
} from '../core/open/project-scene.ts';
import type { FillSetting } from '../core/hair/hairstyle.ts';
import { RootsOffSurface } from '../core/hair/roots.ts';
import { hairStrands } from '../core/scene/hair-scene.ts';
import type { BuiltSurface } from '../core/surface/built-surface.ts';
import type { TriMesh } from '../core/surface/mesh.ts';
import { Surface } from '../core/surface/surface.ts';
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

/** A project as read from a file, with what was assumed or changed on the way (a .usda's notes). */
export interface ReadProject {
  readonly project: Project;
  readonly notes: readonly string[];
}

/**
 * Reads and checks a project file, or throws a CliError that says what is wrong with it. A
 * session log is replayed and a .usda guides file opened as clusters first.
 */
export function readProjectFile(path: string): ReadProject {
  const text = readCheckedText(path);
  if (isUsd(path)) return guidesImport(path, text);
  if (/^\s*\{\s*"format"\s*:\s*"hairsketch-session"/.test(text.slice(0, 256)))
    return { project: replayedProject(path, text), notes: [] };
  const r = loadProject(text);
  if (!r.ok) throw new CliError(`${path}: ${r.error}`);
  return { project: r.project, notes: [] };
}

/**
 * A project file opened on its surface, as the page opens one: its roots on the surface (moved
 * there with a note, or refused when far off; see withRootsOnSurface). `scene`: with the
 * distance field the strands need (a second or so to build); otherwise the BVH alone.
 */
export function openProjectFile(
  path: string,
  scene: boolean,
): ReadProject & { readonly mesh: TriMesh; readonly built: BuiltSurface | null } {
  const read = readProjectFile(path);
  try {
    if (scene) {
      const o = openProject(read.project);
      return { project: o.project, notes: [...read.notes, ...o.notes], mesh: o.scene.mesh, built: o.scene };
    }
    const mesh = surfaceMesh(read.project);
    const o = withRootsOnSurface(read.project, new Surface(mesh));
    return { project: o.project, notes: [...read.notes, ...o.notes], mesh, built: null };
  } catch (e) {
    if (e instanceof RootsOffSurface) throw new CliError(`${path}: ${e.message}`);
    throw e;
  }
}

/** Notes about a file, one line each on standard error. */
export function writeNotes(command: string, path: string, notes: readonly string[]): void {
  for (const n of notes) process.stderr.write(`${oneLine(`hairsketch ${command}: ${path}: ${n}`)}\n`);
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
    const { project: p, notes, built } = openProjectFile(files[0]!, true);
    // the strands an export writes: each cluster's and the fill, generated as the export does
    const counts = strandsCounts(p.style, hairStrands(p.style, built!.field, built!.mesh));
    let controlPoints = 0;
    for (const c of p.style.clusters) controlPoints += c.points.length;
    const mesh = built!.mesh;
    const info = {
      clusters: p.style.clusters.length,
      ...counts,
      controlPoints,
      fill: p.style.fill ? { ...p.style.fill } : null,
      surface: escapeControl(describeSurface(p)),
      surfaceVertices: mesh.positions.length / 3,
      surfaceTriangles: mesh.indices.length / 3,
    };
    writeNotes('info', files[0]!, notes);
    if (json) process.stdout.write(JSON.stringify(info) + '\n');
    else
      process.stdout.write(
        `clusters  ${info.clusters}\n` +
          `strands   ${info.strands} (${info.clusterStrands} of the clusters, ${info.fillStrands} fill)\n` +
          `points    ${info.points} (${info.controlPoints} control points)\n` +
          `fill      ${describeFill(p.style.fill)}\n` +
          `surface   ${info.surface}: ${info.surfaceVertices} vertices, ${info.surfaceTriangles} triangles\n`,
      );
    return 0;
  } catch (e) {
    process.stderr.write(`${oneLine(`hairsketch info: ${(e as Error).message}`)}\n`);
    return e instanceof CliError ? e.code : 1;
  }
}

/** The fill setting in words: every key it has (absent: off). */
function describeFill(f: FillSetting | undefined): string {
  if (!f) return 'off (not set)';
  const rest = Object.entries(f)
    .filter(([k]) => k !== 'on')
    .map(([k, v]) => `${k} ${String(v)}`);
  return [f.on ? 'on' : 'off', ...rest].join(', ');
}
