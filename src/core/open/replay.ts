// A session log's own surface: the mesh it embeds, or the default head (with its parameters),
// so a log replays in Node exactly as it was recorded in the page, on whatever mesh it used.
import { type Engine, replay } from '../engine/engine.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import { createDefaultHead, type HeadParams } from '../surface/first-head.ts';
import { defaultSurface, headVersion } from '../surface/default-heads.ts';
import type { Tool } from '../tools/tool.ts';
import { type EmbeddedMesh, type Project, readMesh } from '../formats/project.ts';
import { meshScene, type Scene } from './project-scene.ts';
import { type SessionLog, SessionLogError } from '../formats/session-log.ts';

export type LogScene = Scene & { readonly embedded?: EmbeddedMesh };

/** The scene a log starts on (builds the BVH and distance field of an embedded mesh). */
export function logScene(log: SessionLog): LogScene {
  if (log.surface) {
    const m = readMesh(log.surface);
    if (typeof m === 'string') throw new SessionLogError(`session log's mesh "${log.surface.name}": ${m}`);
    return { ...meshScene(m.mesh, log.settings.meshMath === 2), embedded: m };
  }
  const s = log.style?.surface;
  if (s?.kind === 'default-head' && s.params && Object.keys(s.params).length)
    return meshScene(createDefaultHead(s.params as HeadParams));
  return defaultSurface(headVersion(s));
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
