// Hairstyles fill has to get right, as a person draws them in the page with fill on (new work):
// a parting, one cut lock, the README's bob, long hair with a centre parting, the README's
// ponytail and a mohawk. Each step is given in cm on and around the mannequin (18 cm from chin to
// crown, +Y up, facing +Z); the player finds the pixels from the view the step is drawn in, so a
// plan does not depend on the exact turn. Mirror (x = 0) draws the other side where a plan says.
import type { Vec3 } from '../src/core/math/vec3.ts';
import { BOB, JAW_Y } from './tools-bob-plan.ts';

export type SceneStep =
  /** A level-3 pen stroke: from the head under the first point through the others. */
  | { readonly implant: readonly Vec3[] }
  /** A level-2 eraser stroke across all the hair at this height, in the view's screen direction. */
  | { readonly cut: { readonly y: number; readonly leftToRight: boolean } }
  /** Turn the view about the vertical by this many degrees (right-button drags). */
  | { readonly turn: number }
  /** A level-1 pen stroke from the cluster end nearest `from` (on screen), through the points. */
  | { readonly lengthen: { readonly from: Vec3; readonly through: readonly Vec3[] } }
  /** A level-2 double tap at this point: every cluster on the ray is pinned there. */
  | { readonly pin: Vec3 }
  /** A pen stroke through the points at this level (a comb). */
  | { readonly comb: { readonly through: readonly Vec3[]; readonly level: 1 | 2 } };

export interface Scene {
  readonly name: string;
  /** Mirror on for every stroke. */
  readonly mirror: boolean;
  readonly steps: readonly SceneStep[];
  /** Where cuts leave the hair (cm): fill below it ends within 1 cm of it. */
  readonly cutY?: number;
}

/** One lock from beside the crown over to the right, and its mirror twin to the left: a parting. */
export const PARTING: Scene = {
  name: 'parting',
  mirror: true,
  steps: [
    {
      implant: [
        [1.5, 16.8, 1],
        [5, 15.5, 2],
        [8.3, 10, 2],
        [8.6, 2, 2],
      ],
    },
  ],
};

/** One lock down the side of the head, cut straight across at y = -4. */
export const CUT_LOCK: Scene = {
  name: 'cut-lock',
  mirror: false,
  cutY: -4,
  steps: [
    { turn: 90 },
    {
      implant: [
        [-5, 14.5, 0],
        [-8.6, 8, 0],
        [-8.6, 0, 0],
        [-8.2, -10, 0],
      ],
    },
    { cut: { y: -4, leftToRight: true } },
  ],
};

/** The README's bob (17 strokes, tools-bob-plan.ts), cut at the jaw. */
export const BOB_SCENE: Scene = { name: 'bob', mirror: true, cutY: JAW_Y, steps: BOB };

const LONG_END_Y = -26;

/** Long hair parted in the middle (11 strokes, mirror on): every lock falls past the neck. */
export const LONG_HAIR: Scene = {
  name: 'long-hair',
  mirror: true,
  steps: [
    // from the front: beside the parting, over the temple
    {
      implant: [
        [1.2, 16.8, 2],
        [5.5, 14.5, 5.5],
        [8.3, 8, 5],
        [8.8, -4, 3],
        [8.8, LONG_END_Y, 2],
      ],
    },
    {
      implant: [
        [1.2, 16, 5],
        [4.5, 13.5, 8],
        [7.8, 8, 7.5],
        [8.6, -4, 5],
        [8.6, LONG_END_Y, 4],
      ],
    },
    { turn: 90 },
    // from the side (-x): beside the parting further back, the crown, above and behind the ear
    {
      implant: [
        [-1.2, 17, -1],
        [-5.5, 14.5, -2],
        [-8.3, 8, -2],
        [-8.5, -4, -2],
        [-8.5, LONG_END_Y, -2],
      ],
    },
    {
      implant: [
        [-1.2, 16.5, -4],
        [-5.5, 13.5, -6],
        [-8, 8, -6],
        [-8, -4, -6],
        [-8, LONG_END_Y, -6],
      ],
    },
    {
      implant: [
        [-6.5, 11, 2],
        [-8.6, 6, 1],
        [-8.6, -4, 0],
        [-8.6, LONG_END_Y, 0],
      ],
    },
    {
      implant: [
        [-6, 8, -5],
        [-8.2, 4, -5],
        [-8.2, LONG_END_Y, -5],
      ],
    },
    { turn: 90 },
    // from the back: beside the parting at the crown, the back of the head, the nape
    {
      implant: [
        [-1.2, 15, -6],
        [-4, 9, -11],
        [-4.5, -4, -9.5],
        [-4.5, LONG_END_Y, -9],
      ],
    },
    {
      implant: [
        [-1.2, 10, -10],
        [-2, 4, -11.5],
        [-2, -4, -9.5],
        [-2, LONG_END_Y, -9],
      ],
    },
    {
      implant: [
        [-5.5, 11, -8],
        [-7.5, 4, -9],
        [-7, LONG_END_Y, -8],
      ],
    },
    {
      implant: [
        [-2.5, 3, -8.5],
        [-3, -2, -9.2],
        [-3, LONG_END_Y, -9],
      ],
    },
    {
      implant: [
        [-5.5, 4, -7.5],
        [-7, 0, -8],
        [-7, LONG_END_Y, -8],
      ],
    },
  ],
};

/** Where the README's ponytail gathers: low on the back of the head. */
export const PONY_AT: Vec3 = [0, 3, -12.5];
const PONY_TAIL: Vec3 = [0, -14, -13.5];

/**
 * The README's ponytail (mirror on): from the side, locks from the hairline back towards the
 * crown; from the back, locks up to one point; each lengthened downwards from its end; one
 * double tap where they meet pins them; a comb down the tail.
 */
export const PONYTAIL: Scene = {
  name: 'ponytail',
  mirror: true,
  steps: [
    { turn: 90 },
    {
      implant: [
        [-6, 12.5, 5],
        [-7.6, 10, 0],
        [-6.5, 7, -7],
        [-2, 3.5, -12],
      ],
    },
    {
      implant: [
        [-3, 16.2, 3],
        [-5, 14, -4],
        [-4, 8.5, -10.5],
        [-1.5, 4, -12.5],
      ],
    },
    { turn: 90 },
    {
      implant: [
        [-2, 15, -6.5],
        [-2, 9, -11.5],
        [-1, 4.5, -12.5],
      ],
    },
    {
      implant: [
        [-5.5, 10, -8.5],
        [-4.5, 6, -11],
        [-1.5, 3.5, -12.5],
      ],
    },
    {
      implant: [
        [-3, 0.5, -8],
        [-2, 2, -11],
        [-1, 3, -12.5],
      ],
    },
    // the ends meet at the gathering point: each lengthened downwards into the tail
    ...Array.from({ length: 10 }, () => ({ lengthen: { from: PONY_AT, through: [[0, -4, -13.5], PONY_TAIL] } })),
    { pin: PONY_AT },
    {
      comb: {
        through: [
          [0, 1, -13],
          [0, -6, -13.5],
          [0, -12, -13.5],
        ],
        level: 2,
      },
    },
  ] as SceneStep[],
};

/** A mohawk (mirror off): locks straight up along the middle from the forehead to the nape. */
export const MOHAWK: Scene = {
  name: 'mohawk',
  mirror: false,
  steps: [
    { turn: 90 },
    // from the side (-x): locks standing up from the middle line, front to back
    ...(
      [
        [12, 7.5],
        [15, 4.5],
        [16.8, 1],
        [16.6, -2.5],
        [15, -6],
        [12.5, -8.8],
        [9, -10.2],
        [5.5, -9.8],
      ] as const
    ).map(([y, z]) => ({
      implant: [
        [0, y, z],
        [0, y + 7, z * 1.2],
        [0, y + 13, z * 1.3],
      ] as Vec3[],
    })),
  ],
};

export const SCENES: readonly Scene[] = [PARTING, CUT_LOCK, BOB_SCENE, LONG_HAIR, PONYTAIL, MOHAWK];
