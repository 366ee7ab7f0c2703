// How far from the head a lock's curve stops turning with the head when fill follows it.

/** A curve farther than this from the head (cm) starts leaving the fill root's frame... */
export const FILL_LIFT_CM = 1.5;
/** ...and is only shifted, no longer turned, this much farther out (cm). */
export const FILL_BEND_CM = 4;
