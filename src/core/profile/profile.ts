// What a piece of work was made with. Behaviours changed over releases (how strokes are read, how
// picking measures "near", how the view turns, what mirror carries, how a mesh's field is
// computed, which tools there are); a session log names the version of each it was recorded
// with, and absence means the first. They resolve here, once, into named behaviours: nothing
// else in hairsketch reads a version number, it asks the profile. A new behaviour is one entry
// in VERSIONED, one line in profileOf and the field it adds to Profile. (A new tool is none of
// these: the log records how many tools there were.)
import { z } from '../math/schema.ts';
import { DEFAULT_FILL, type FillSetting, type SurfaceRef } from '../hair/hairstyle.ts';
import type { HeadName } from '../surface/default-heads.ts';

/** Each versioned behaviour and the versions a log may name (absent: 1, the first). */
export const VERSIONED = {
  /** The gesture decision: 1 counted the hooks at a stroke's ends (a curly brace could read as a scribble), 2 leaves them off. */
  recognizer: [1, 2],
  /** 1 measured "no hair within 30 px" from control curves; 2 from the hair's silhouette, and reads an eraser drag begun where an eraser tap ended as its second half (copy); 3 counts fill strands as hair; 4 never opens the colour wheel for the eraser end (a cut may start anywhere), and a stroke begun up to 30 px past a cluster's end (on from its last segment) lengthens it. */
  picking: [1, 2, 3, 4],
  /** 1 turned the view through Math.atan2/cos/sin; 2 with + - * / sqrt only; 3 zooms with exactExp too (the same bits in every engine). */
  trackball: [1, 2, 3],
  /** 1 carried every cluster change across the mirror but clump; 2 clump as well. */
  mirroring: [1, 2],
  /** 1 built a loaded mesh's field with Math.acos and Math.cbrt; 2 with exact arithmetic. */
  meshMath: [1, 2],
  /** The fill new hairstyles start with: 1 the first shaping, 2 version 2's (it parts, follows cuts and pins, fades). */
  newFill: [1, 2],
  /** 1 an implant rooted inside a lock's footprint replaced that lock; 2 always adds a lock. */
  implanting: [1, 2],
  /** 1 Home went back to the view the session started with, even after a mesh was loaded; 2 to the loaded mesh's framing. */
  homing: [1, 2],
} as const;

/**
 * The tools there were before logs recorded how many: the first this many of the tool list
 * (tools/index.ts). The list only grows at its end, so a log that names a count (new work names
 * the list's length) replays with the tools it was drawn with, and a new tool changes no old log.
 */
export const FIRST_TOOL_COUNT = 11;

type Versioned = typeof VERSIONED;
export type VersionName = keyof Versioned;
export type VersionSettings = { readonly [K in VersionName]?: Versioned[K][number] };

/** What new work is made with: the newest of each. */
export const NEWEST: { readonly [K in VersionName]: Versioned[K][number] } = {
  recognizer: 2,
  picking: 4,
  trackball: 3,
  mirroring: 2,
  meshMath: 2,
  newFill: 2,
  implanting: 2,
  homing: 2,
};

/**
 * The fill new work starts with: fill version 2 (strands/fill2.ts) at the default density, its
 * neighbours within 7 cm, fading out over 3 cm beyond the outermost clusters.
 */
export const NEW_FILL: FillSetting = { on: true, density: 0.5, version: 2, reach: 7, fade: 3 };

/** How a hairstyle's fill is shaped: its setting names the version (absent: the first shaping). */
export type FillShaping = 'first' | 'head-space';
export const fillShapingOf = (fill: FillSetting | undefined): FillShaping =>
  fill?.version === 2 ? 'head-space' : 'first';

/**
 * Whether every strand point is kept out of the head, more pushes where the first leave it inside
 * and again after a strand cut: in hair made with fill version 2 (new work since it, whatever its
 * fill's on/off), not in older hairstyles (their bytes).
 */
export const keepsHairOutOf = (fill: FillSetting | undefined): boolean => fill?.version === 2;

/**
 * Whether strand files carry the widths the page covers (src/core/hair/strand-width.ts): hair made
 * with fill version 2; older hairstyles' files keep their bytes (a fifth as wide).
 */
export const pageWidthsOf = (fill: FillSetting | undefined): boolean => fill?.version === 2;

/** A fill's fade (cm), or null where the fill does not fade (the first shaping, or no fill). */
export const fillFadeOf = (fill: FillSetting | undefined): number | null =>
  fill?.version === 2 ? (fill.fade ?? NEW_FILL.fade!) : null;

/**
 * The fill with this fade: a first-shaping fill (or none) becomes version 2's, which alone fades,
 * with its reach as new work has it; on and density stay.
 */
export const fillWithFade = (fill: FillSetting | undefined, fade: number): FillSetting => ({
  on: fill?.on ?? false,
  density: fill?.density ?? NEW_FILL.density,
  version: 2,
  reach: fill?.version === 2 ? (fill.reach ?? NEW_FILL.reach!) : NEW_FILL.reach!,
  fade,
});

const num = z.number().refine(Number.isFinite, 'must be a finite number');
const unit = z.number().min(0).max(1);

/** The mirror plane: normal along an axis, through `at` on that axis (cm). */
export const MirrorSchema = z.object({ axis: z.enum(['x', 'y', 'z']), at: num }).strict();

const versionSchema = <V extends readonly [number, ...number[]]>(versions: V) =>
  z.union(versions.map((v) => z.literal(v)) as unknown as [z.ZodLiteral<V[number]>, ...z.ZodLiteral<V[number]>[]]);

/**
 * A session's settings when recording started: how it starts (level, pen end, colour, mirror)
 * and what it was made with. The engine takes them as one object and the log writes them
 * verbatim; a setting's absence means the behaviour from before it existed.
 */
export const SettingsSchema = z.object({
  level: z.union([z.literal(1), z.literal(2), z.literal(3)]),
  eraser: z.boolean(),
  activeColour: z.tuple([unit, unit, unit]),
  /** New curves take their depth from the head (absent: the paper's depth only, as before). */
  followHead: z.boolean().optional(),
  /** The comb moves hair in 3D with this falloff (absent: the paper's comb in the view plane). */
  comb: z.object({ falloff: unit }).strict().optional(),
  /** Cuts cut each strand where the stroke crosses it (absent: the control curve only, as before). */
  strandCuts: z.boolean().optional(),
  /** New hairstyles (the bald head it starts on, 'new') have fill on (absent: off, as before). */
  fill: z.boolean().optional(),
  /** Strokes are mirrored across this plane (absent: no mirror). */
  mirror: MirrorSchema.optional(),
  /** Where mirror goes when switched on (absent: x = 0, the default head's mid-plane). */
  mirrorPlane: MirrorSchema.optional(),
  recognizer: versionSchema(VERSIONED.recognizer).optional(),
  picking: versionSchema(VERSIONED.picking).optional(),
  trackball: versionSchema(VERSIONED.trackball).optional(),
  mirroring: versionSchema(VERSIONED.mirroring).optional(),
  meshMath: versionSchema(VERSIONED.meshMath).optional(),
  newFill: versionSchema(VERSIONED.newFill).optional(),
  implanting: versionSchema(VERSIONED.implanting).optional(),
  homing: versionSchema(VERSIONED.homing).optional(),
  /** How many tools of the tool list strokes could choose (absent: FIRST_TOOL_COUNT). */
  tools: z.number().int().min(FIRST_TOOL_COUNT).max(256).optional(),
});

export type SessionSettings = z.infer<typeof SettingsSchema>;

/** The gesture decision: the first counted hooks at the ends as reversals, the second leaves them off. */
export type RecognizerRules = 'hooks-counted' | 'hooks-off';

/** A session's behaviours, named. */
export interface Profile {
  readonly recognizer: RecognizerRules;
  /** "No hair within 30 px" (the colour wheel's clearance) is measured from the hair's silhouette, not its control curve. */
  readonly silhouettePicking: boolean;
  /** An eraser drag begun right where an eraser tap ended is that tap's second half (copying). */
  readonly tapThenDrag: boolean;
  /** With fill on, a stroke that starts on fill is on hair. */
  readonly fillIsHair: boolean;
  /** An eraser stroke begun in empty space is not a colour stroke: it cuts, thins or clumps what it crosses. */
  readonly eraserSkipsWheel: boolean;
  /** A lengthening stroke may start up to 30 px past a cluster's end (on from its last segment), not only within 16 px of it. */
  readonly endReachesPast: boolean;
  /** View turns with + - * / and sqrt only (the same bits in every engine). */
  readonly exactTurns: boolean;
  /** The wheel's zoom factor from exactExp (the same bits in every engine). */
  readonly exactZoom: boolean;
  /** Mirror carries a clump change to the partner. */
  readonly mirrorClump: boolean;
  /** A loaded mesh's distance field from exact arithmetic (math/exact.ts). */
  readonly exactMeshMath: boolean;
  /** How many tools of the tool list strokes can choose: the first this many. */
  readonly toolCount: number;
  /** New curves take their depth from the head where no neighbours guide them. */
  readonly followHead: boolean;
  /** The 3D comb's falloff to start with, or null: the paper's comb in the view plane. */
  readonly comb: { readonly falloff: number } | null;
  /** A cut cuts each strand where the stroke crosses it. */
  readonly strandCuts: boolean;
  /** The fill new hairstyles start with ('new', the bald head), or null for none. */
  readonly newFill: FillSetting | null;
  /** An implant rooted inside a lock's footprint adds a lock beside it instead of replacing that one. */
  readonly implantAdds: boolean;
  /** Home (and New, the Front button) frames the mesh loaded last, not the view the session started with. */
  readonly homeFramesMesh: boolean;
}

const version = <K extends VersionName>(s: VersionSettings, k: K): Versioned[K][number] =>
  (s[k] ?? 1) as Versioned[K][number];

/** The behaviours a session's settings name. */
export function profileOf(s: SessionSettings): Profile {
  const picking = version(s, 'picking');
  const trackball = version(s, 'trackball');
  return {
    recognizer: version(s, 'recognizer') === 1 ? 'hooks-counted' : 'hooks-off',
    silhouettePicking: picking >= 2,
    tapThenDrag: picking >= 2,
    fillIsHair: picking >= 3,
    eraserSkipsWheel: picking >= 4,
    endReachesPast: picking >= 4,
    exactTurns: trackball >= 2,
    exactZoom: trackball >= 3,
    mirrorClump: version(s, 'mirroring') >= 2,
    exactMeshMath: version(s, 'meshMath') >= 2,
    toolCount: s.tools ?? FIRST_TOOL_COUNT,
    followHead: s.followHead === true,
    comb: s.comb ? { falloff: s.comb.falloff } : null,
    strandCuts: s.strandCuts === true,
    newFill: s.fill === true ? (version(s, 'newFill') >= 2 ? NEW_FILL : DEFAULT_FILL) : null,
    implantAdds: version(s, 'implanting') >= 2,
    homeFramesMesh: version(s, 'homing') >= 2,
  };
}

/** The newest behaviours with no new-work features: what strokes read like in code made now. */
export const NEWEST_PROFILE: Profile = profileOf({
  level: 3,
  eraser: false,
  activeColour: [0, 0, 0],
  ...NEWEST,
});

/** Which default head a surface reference names: a ref without a version is the first head, 2 the mannequin. */
export const headOf = (ref: SurfaceRef | undefined): HeadName =>
  ref?.kind === 'default-head' && ref.version === 2 ? 'mannequin' : 'first';

/** The surface reference new work on a default head writes. */
export const headRef = (head: HeadName): SurfaceRef =>
  head === 'mannequin' ? { kind: 'default-head', version: 2 } : { kind: 'default-head' };
