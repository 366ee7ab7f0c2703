// Opening work: replaying a session log, and a log's own surface: the mesh it embeds, or the default head (with its parameters),
// so a log replays in Node exactly as it was recorded in the page, on whatever mesh it used.
import { Engine } from '../engine/engine.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { createDefaultHead, type HeadParams } from '../surface/first-head.ts';
import { defaultSurface } from '../surface/default-heads.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { Surface } from '../surface/surface.ts';
import { withViewport } from '../view/camera.ts';
import type { Tool } from '../tools/tool.ts';
import { type EmbeddedMesh, type Project, readMesh } from '../formats/project.ts';
import { buildSurface, type BuiltSurface } from '../surface/built-surface.ts';
import { type SessionLog, SessionLogError } from '../formats/session-log.ts';
import { headOf, profileOf } from '../profile/profile.ts';

export type LogScene = BuiltSurface & { readonly embedded?: EmbeddedMesh };

/** The scene a log starts on (builds the BVH and distance field of an embedded mesh). */
export function logScene(log: SessionLog): LogScene {
  if (log.surface) {
    const m = readMesh(log.surface);
    if (typeof m === 'string') throw new SessionLogError(`session log's mesh "${log.surface.name}": ${m}`);
    return { ...buildSurface(m.mesh, profileOf(log.settings).exactMeshMath), embedded: m };
  }
  const s = log.style?.surface;
  if (s?.kind === 'default-head' && s.params && Object.keys(s.params).length)
    return buildSurface(createDefaultHead(s.params as HeadParams), false);
  return defaultSurface(headOf(s));
}

/** Replays a session log through a fresh engine on this surface, under the log's own profile. */
export function replay(
  log: SessionLog,
  scene: { surface: Surface; field: DistanceField; embedded?: EmbeddedMesh },
  tools?: readonly Tool[],
): Engine {
  const engine = new Engine({
    surface: scene.surface,
    field: scene.field,
    mesh: scene.surface.mesh,
    camera: withViewport(log.camera, log.viewport.width, log.viewport.height),
    settings: log.settings,
    style: log.style,
    embedded: scene.embedded,
    history: log.history,
    customTools: tools,
  });
  for (const ev of log.events) engine.handle(ev);
  return engine;
}

/** Replays a log on its own surface. */
export function replaySession(log: SessionLog, tools?: readonly Tool[]): Engine {
  return replay(log, logScene(log), tools);
}

/** What the engine holds now as a project (its surface embedded when it is a mesh). */
export function engineProject(e: Engine): Project {
  const style: Hairstyle = e.committed;
  const base = { style, camera: e.camera, activeColour: e.activeColour };
  return style.surface.kind === 'mesh' && e.embedded ? { ...base, mesh: e.embedded } : base;
}
