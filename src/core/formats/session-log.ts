// The session log: everything a person fed the engine, in order, as versioned JSON. Replaying a
// log through a fresh engine (in the browser or with `hairsketch replay`) rebuilds the same
// hairstyle exactly; it is how tests and bug reports reproduce a sketch.
import { z } from '../math/schema.ts';
import { makeCluster } from '../hair/cluster.ts';
import { clusterSchema, MAX_CLUSTER_ID, overBudget, oversizedClusters } from '../hair/cluster-schema.ts';
import type { Hairstyle } from '../hair/hairstyle.ts';
import type { Camera } from '../view/camera.ts';
import { HISTORY_FILE_LIMITS } from './history-file.ts';
import { parseJsonText } from './json-text.ts';
import { fillSchema, issuesText, meshSurfaceSchema, PROJECT_LIMITS } from './project.ts';
import { SettingsSchema } from '../profile/profile.ts';

export const SESSION_FORMAT = 'hairsketch-session';
export const SESSION_VERSION = 1;

const num = z.number().refine(Number.isFinite, 'must be a finite number');
const vec3 = z.tuple([num, num, num]);
const unit = z.number().min(0).max(1);
const time = num;

export const PointerEventSchema = z.object({
  type: z.literal('pointer'),
  phase: z.enum(['down', 'move', 'up', 'cancel']),
  x: num,
  y: num,
  /** null: the device reported no usable pressure (JSON has no NaN). */
  pressure: z.number().nullable(),
  pointerType: z.enum(['pen', 'mouse', 'touch']),
  eraser: z.boolean(),
  barrel: z.boolean(),
  buttons: z.number().int().min(0),
  shift: z.boolean().optional(),
  alt: z.boolean().optional(),
  t: time,
});

export const KeyEventSchema = z.object({
  type: z.literal('key'),
  key: z.string().min(1).max(32),
  ctrl: z.boolean(),
  shift: z.boolean(),
  alt: z.boolean(),
  t: time,
});

export const WheelEventSchema = z.object({ type: z.literal('wheel'), x: num, y: num, deltaY: num, t: time });

export const ResizeEventSchema = z.object({
  type: z.literal('resize'),
  width: z.number().int().min(1).max(16384),
  height: z.number().int().min(1).max(16384),
  t: time,
});

/** Buttons on the page: undo, redo, new hairstyle, level and eraser choice, a chosen colour, fill and mirror toggles, the fill's fade, the comb's falloff. */
export const CommandEventSchema = z.object({
  type: z.literal('command'),
  name: z.enum(['undo', 'redo', 'new', 'level', 'eraser', 'colour', 'fill', 'fill fade', 'mirror', 'comb']),
  level: z.union([z.literal(1), z.literal(2), z.literal(3)]).optional(),
  on: z.boolean().optional(),
  colour: z.tuple([unit, unit, unit]).optional(),
  /** For 'mirror': the plane to mirror across from now on. */
  axis: z.enum(['x', 'y', 'z']).optional(),
  at: num.optional(),
  /** For 'comb': the 3D comb with this falloff from now on (0: all points alike; 1: roots held). */
  falloff: unit.optional(),
  /** For 'fill fade': fill fades out over this many cm beyond the outermost clusters (0: no fade). */
  fade: z.number().min(0).max(50).optional(),
  t: time,
});

/**
 * A mesh opened during the session (also each change of its units or up axis, which reads the
 * file again): the mesh itself as project files embed it, converted to cm and +Y up, with the
 * units and axis it was read as. The hairstyle starts anew on it.
 */
export const SurfaceEventSchema = z.object({ type: z.literal('surface'), mesh: meshSurfaceSchema, t: time });

export const SessionEventSchema = z.discriminatedUnion('type', [
  PointerEventSchema,
  KeyEventSchema,
  WheelEventSchema,
  ResizeEventSchema,
  CommandEventSchema,
  SurfaceEventSchema,
]);

export type PointerInput = z.infer<typeof PointerEventSchema>;
export type KeyInput = z.infer<typeof KeyEventSchema>;
export type WheelInput = z.infer<typeof WheelEventSchema>;
export type CommandInput = z.infer<typeof CommandEventSchema>;
export type SurfaceInput = z.infer<typeof SurfaceEventSchema>;
export type SessionEvent = z.infer<typeof SessionEventSchema>;

const CameraSchema = z.object({
  eye: vec3,
  target: vec3,
  up: vec3,
  fovY: z.number().gt(1).lt(179),
  near: z.number().positive(),
  far: z.number().positive(),
  width: z.number().int().min(1),
  height: z.number().int().min(1),
});

const SurfaceRefSchema = z.union([
  z.object({
    kind: z.literal('default-head'),
    version: z.literal(2).optional(),
    params: z.record(z.string(), num).optional(),
  }),
  z.object({ kind: z.literal('mesh'), name: z.string(), hash: z.string() }),
]);

// The same cluster rules and limits as a project file: a log's starting hairstyle must be one
// that autosave can store and a project can load.
const HairstyleSchema = z.object({
  surface: SurfaceRefSchema,
  clusters: z.array(clusterSchema).max(PROJECT_LIMITS.maxClusters),
  nextId: z
    .number()
    .int()
    .min(1)
    .max(MAX_CLUSTER_ID + 1),
  fill: fillSchema.optional(),
});

export const SessionLogSchema = z.object({
  format: z.literal(SESSION_FORMAT),
  version: z.literal(SESSION_VERSION),
  viewport: z.object({ width: z.number().int().min(1), height: z.number().int().min(1) }),
  /** The camera when recording started. */
  camera: CameraSchema,
  /** The session's settings when recording started (profile/profile.ts): how it began and what it was made with. */
  settings: SettingsSchema,
  /** The hairstyle when recording started (a loaded project); absent: a bald head. */
  style: HairstyleSchema.optional(),
  /** The mesh that hairstyle grows on, embedded; absent: the default head. */
  surface: meshSurfaceSchema.optional(),
  /** Undo and redo steps the engine started with (a resumed autosave), nearest the present last. */
  history: z.object({ past: z.array(HairstyleSchema), future: z.array(HairstyleSchema) }).optional(),
  events: z.array(SessionEventSchema),
});

// The log without its events, which parseSessionLog checks one at a time.
const LogHeadSchema = SessionLogSchema.extend({ events: z.array(z.unknown()) });

export type SessionLog = Omit<z.infer<typeof SessionLogSchema>, 'camera' | 'style' | 'history'> & {
  camera: Camera;
  style?: Hairstyle;
  history?: { past: readonly Hairstyle[]; future: readonly Hairstyle[] };
};

export class SessionLogError extends Error {
  override name = 'SessionLogError';
}

/** Reads a session log (JSON text or a parsed value); throws SessionLogError saying what is wrong. */
export function parseSessionLog(input: unknown): SessionLog {
  let value = input;
  if (typeof input === 'string') {
    const json = parseJsonText(input);
    if (!json.ok) throw new SessionLogError(`session log is not JSON: ${json.error}`);
    value = json.value;
  }
  if (typeof value !== 'object' || value === null) throw new SessionLogError('session log must be a JSON object');
  const v = value as Record<string, unknown>;
  if (v.format !== SESSION_FORMAT) throw new SessionLogError(`not a session log: "format" must be "${SESSION_FORMAT}"`);
  if (typeof v.version === 'number' && v.version > SESSION_VERSION)
    throw new SessionLogError(
      `session log version ${v.version} is newer than this hairsketch understands (${SESSION_VERSION})`,
    );
  const malformed = (why: string): SessionLogError => new SessionLogError(`session log is malformed: ${why}`);
  // Huge arrays are refused before the schema walks them, and events are checked one at a
  // time, stopping at the first bad one: a million bad values must not make a million issues.
  const styles: [unknown, string][] = [[v.style, 'style']];
  const h = v.history as Record<string, unknown> | undefined;
  for (const side of ['past', 'future'] as const) {
    const list = h && typeof h === 'object' ? h[side] : undefined;
    if (Array.isArray(list)) {
      if (list.length > HISTORY_FILE_LIMITS.steps)
        throw malformed(`history.${side}: ${list.length} steps; the limit is ${HISTORY_FILE_LIMITS.steps}`);
      for (let i = 0; i < list.length; i++) styles.push([list[i], `history.${side}[${i}]`]);
    }
  }
  for (const [st, where] of styles) {
    const big = oversizedClusters((st as { clusters?: unknown } | null)?.clusters, `${where}.clusters`);
    if (big) throw malformed(big);
  }
  const r = LogHeadSchema.safeParse(value);
  if (!r.success) throw malformed(issuesText(value, r.error.issues));
  const events: SessionEvent[] = [];
  for (let i = 0; i < r.data.events.length; i++) {
    const e = SessionEventSchema.safeParse(r.data.events[i]);
    if (!e.success)
      throw malformed(
        issuesText(
          value,
          e.error.issues.map((is) => ({ ...is, path: ['events', i, ...is.path] })),
        ),
      );
    events.push(e.data);
  }
  for (const [st, where] of styles) {
    const over = st ? overBudget((st as Hairstyle).clusters) : null;
    if (over) throw malformed(`${where}.${over}`);
  }
  const log = { ...r.data, events };
  const rebuild = (raw: z.infer<typeof HairstyleSchema>, what: string): Hairstyle => {
    let st: Hairstyle;
    try {
      st = { ...raw, clusters: raw.clusters.map((c) => makeCluster(c)) };
    } catch (e) {
      throw new SessionLogError(`session log's ${what} is invalid: ${(e as Error).message}`);
    }
    const ids = new Set<number>();
    for (const c of st.clusters) {
      if (ids.has(c.id) || c.id >= st.nextId)
        throw new SessionLogError(`session log's ${what} reuses cluster id ${c.id}`);
      ids.add(c.id);
    }
    return st;
  };
  const style = log.style ? rebuild(log.style, 'starting hairstyle') : undefined;
  const start = style?.surface ?? { kind: 'default-head' };
  if (start.kind === 'mesh' && start.hash !== log.surface?.hash)
    throw new SessionLogError(
      log.surface
        ? `session log's starting mesh "${log.surface.name}" is not the one its hairstyle grows on ("${start.name}")`
        : `session log was recorded on the mesh "${start.name}", which it does not hold (logs from before meshes were recorded cannot be replayed)`,
    );
  if (start.kind !== 'mesh' && log.surface)
    throw new SessionLogError(
      `session log holds the mesh "${log.surface.name}", but its hairstyle grows on the default head`,
    );
  const history = log.history
    ? {
        past: log.history.past.map((h, i) => rebuild(h, `undo step ${i}`)),
        future: log.history.future.map((h, i) => rebuild(h, `redo step ${i}`)),
      }
    : undefined;
  return { ...log, camera: log.camera, style, history } as SessionLog;
}

/** JSON text of a log: pressure NaN becomes null; stable field order. */
export function stringifySessionLog(log: SessionLog): string {
  return JSON.stringify(log);
}
