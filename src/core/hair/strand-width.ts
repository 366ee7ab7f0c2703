// How wide a strand is along its length: one definition for the page's renderer and every
// export, so a file renders as dense as the page shows it (issue 21: "a preview that is the
// export"). u runs from 0 at the root to 1 at the tip along the strand's curve parameter.
export const STRAND_WIDTH = {
  /** At the root, cm. */
  rootCm: 0.04,
  /** Over u from taperFrom to 1 the width eases (smoothstep) down to tipShare of the root's. */
  taperFrom: 0.45,
  tipShare: 0.2,
  /**
   * Over u from fadeFrom to 1 the tip fades to fadeTo: the page fades it in opacity, so ends look
   * like hair rather than a broom; files narrow it instead, which covers as much.
   */
  fadeFrom: 0.82,
  fadeTo: 0.15,
  /**
   * A fibre lets a little light through: the page draws every strand at this opacity, files make
   * it that much narrower instead (an opaque fibre in a renderer covers what the page's does).
   */
  opacity: 0.82,
} as const;

const smoothstep = (a: number, b: number, x: number): number => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

/** The ribbon's width at u (cm), before the tip fade: what the page's vertex shader draws. */
export function ribbonWidthCm(u: number): number {
  const w = STRAND_WIDTH;
  return w.rootCm * (1 - (1 - w.tipShare) * smoothstep(w.taperFrom, 1, u));
}

/** The tip fade at u: 1 along most of the strand, fadeTo at the tip. */
export function tipFade(u: number): number {
  const w = STRAND_WIDTH;
  return 1 - (1 - w.fadeTo) * smoothstep(w.fadeFrom, 1, u);
}

/** The width a strand covers at u (cm): the ribbon times its tip fade and its opacity. Exports write this. */
export const strandWidthCm = (u: number): number => ribbonWidthCm(u) * tipFade(u) * STRAND_WIDTH.opacity;
