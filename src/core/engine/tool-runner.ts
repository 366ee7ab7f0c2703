// One tool's step, sandboxed: the tool gets the hairstyle from before the stroke, the stroke, its
// targets and what it may read (the view the stroke began in, the surface, the session's
// settings); a tool that throws or makes an invalid hairstyle changes nothing and says so. With
// mirror on, what the step changed is done again across the plane (hair/mirror.ts, field by
// field). Live tools (density, paper Figure 12) are run on the stroke so far, as a preview.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import { validStyle } from '../hair/cluster-schema.ts';
import { type MirrorPlane, type MirrorRules, mirrorEffect } from '../hair/mirror.ts';
import type { Profile } from '../profile/profile.ts';
import type { Gesture } from '../sketch/gestures/recognize.ts';
import type { GrammarRow } from '../sketch/grammar.ts';
import type { Level } from '../sketch/pressure.ts';
import type { Stroke } from '../sketch/sample.ts';
import type { Targets } from '../sketch/targets.ts';
import type { Tool, ToolContext, ToolResult } from '../tools/tool.ts';
import { liveRow, previewDue } from './live.ts';
import { MAX_STROKE_SAMPLES, type ReadStroke, type StrokeDrag } from './stroke-controller.ts';

export interface StrokeOutcome {
  readonly gesture: Gesture;
  readonly level: Level;
  readonly tool: string | null;
  /** The hairstyle changed (one undo step). */
  readonly changed: boolean;
  /** How many clusters the stroke added, changed or removed. */
  readonly clusters: number;
  readonly message: string | null;
  /** A colour was chosen for new clusters. */
  readonly colour: boolean;
  /** Pins placed (above 0) or taken away (below 0). */
  readonly pins: number;
}

const pinCount = (s: Hairstyle): number => s.clusters.reduce((n, c) => n + c.pins.length, 0);

/** What a tool reads besides its targets, but for the view and the gesture (the stroke's own). */
export type SessionContext = Omit<ToolContext, 'camera' | 'gesture'>;

export function runTool(tool: Tool, stroke: Stroke, targets: Targets, ctx: ToolContext): ToolResult {
  const style = targets.style;
  try {
    const out = tool.apply(style, stroke, targets, ctx);
    if (out.style !== style && !validStyle(out.style))
      return { style, message: `${tool.name}: produced an invalid hairstyle; nothing changed` };
    return out;
  } catch (e) {
    return { style, message: `${tool.name} failed: ${(e as Error).message}` };
  }
}

/** How many clusters differ between two hairstyles (added, changed or removed). */
export function clustersChanged(a: Hairstyle, b: Hairstyle): number {
  const before = new Map(a.clusters.map((c) => [c.id, c]));
  let n = 0;
  for (const c of b.clusters) {
    if (before.get(c.id) !== c) n++;
    before.delete(c.id);
  }
  return n + before.size;
}

export class ToolRunner {
  /** The live tool's hairstyle while its stroke is drawn, or null. */
  preview: Hairstyle | null = null;
  /** The outcome of the last finished stroke (tests and the status line read it). */
  last: StrokeOutcome | null = null;
  /** The last thing to tell the person (a refused stroke, nothing to undo). */
  message: string | null = null;
  private readonly byName: ReadonlyMap<string, Tool>;
  private readonly anyLive: boolean;

  constructor(
    tools: readonly Tool[],
    private readonly grammar: readonly GrammarRow[],
    private readonly rules: MirrorRules & Pick<Profile, 'followHead' | 'strandCuts' | 'implantAdds'>,
  ) {
    this.byName = new Map(tools.map((t) => [t.name, t]));
    this.anyLive = tools.some((t) => t.live);
  }

  private ctx(targets: Targets, gesture: Gesture, session: SessionContext): ToolContext {
    const { followHead, strandCuts, implantAdds } = this.rules;
    return { camera: targets.camera, gesture, ...session, followHead, strandCuts, implantAdds };
  }

  private mirrored(pre: Hairstyle, out: Hairstyle, plane: MirrorPlane | null): Hairstyle {
    return plane && out !== pre ? mirrorEffect(pre, out, plane, this.rules) : out;
  }

  /** The live tool this stroke would choose, run on it so far (against the style before it). */
  live(d: StrokeDrag, stroke: Stroke, session: SessionContext, plane: MirrorPlane | null): void {
    if (!this.anyLive || !previewDue(d.samples.length)) return;
    const end = d.eraser ? 'eraser' : 'tip';
    const row = liveRow(this.grammar, (n) => this.byName.get(n)?.live === true, end, d.level, d.targets.underFor(end));
    if (!row) {
      this.preview = null;
      return;
    }
    const gesture = row.gestures === 'any' ? 'smooth' : row.gestures[0]!;
    const out = runTool(this.byName.get(row.tool)!, stroke, d.targets, this.ctx(d.targets, gesture, session));
    this.preview = out.style === d.targets.style ? null : this.mirrored(d.targets.style, out.style, plane);
  }

  /**
   * The finished stroke's step: `commit` takes the new hairstyle (the history: false when it is
   * no change); returns the colour the tool chose, if any.
   */
  finish(
    r: ReadStroke,
    session: SessionContext,
    plane: MirrorPlane | null,
    commit: (style: Hairstyle) => boolean,
  ): Colour | undefined {
    this.preview = null;
    let message: string | null = null;
    let changed = false;
    let clusters = 0,
      pins = 0;
    let colour: Colour | undefined;
    const level = r.stroke.level;
    if (!r.row) {
      if (r.gesture !== 'tap') message = `a ${r.end} ${r.gesture} stroke at level ${level} does nothing here`;
    } else {
      const out = runTool(this.byName.get(r.row.tool)!, r.stroke, r.targets, this.ctx(r.targets, r.gesture, session));
      colour = out.colour;
      message = out.message ?? null;
      const style = this.mirrored(r.targets.style, out.style, plane);
      changed = commit(style);
      if (changed) {
        clusters = clustersChanged(r.targets.style, style);
        pins = pinCount(style) - pinCount(r.targets.style);
      }
    }
    if (r.truncated)
      message = `the stroke was longer than ${MAX_STROKE_SAMPLES} samples; the rest was ignored${message ? `; ${message}` : ''}`;
    this.message = message;
    this.last = {
      gesture: r.gesture,
      level,
      tool: r.row?.tool ?? null,
      changed,
      clusters,
      message,
      colour: colour !== undefined,
      pins,
    };
    return colour;
  }
}
