// The bob of issue 10, as a person would draw it with mirror and fill on: 15 level-3 locks and 2
// level-2 eraser cuts (17 strokes), drawn from the front (a fringe), the side and the back. Each
// lock is given as points on and below the head (cm); the browser test finds the head under the
// first point from the view it is drawn in and draws through the others' pixels, so the plan does
// not depend on the exact turn. Mirror (x = 0) draws the other side; fill grows between the locks.
import type { Vec3 } from '../src/core/math/vec3.ts';
import { SESSION_FORMAT, SESSION_VERSION, type SessionLog } from '../src/core/formats/session-log.ts';
import { defaultCamera } from '../src/core/view/camera.ts';
import { NEW_HEAD } from '../src/core/hair/hairstyle.ts';
import { DEFAULT_COLOUR } from '../src/core/hair/cluster.ts';

export const BOB_VIEW = { width: 640, height: 480 };
/** The mannequin's jaw line (the jaw's angles, src/core/surface/mannequin-head.ts), cm. */
export const JAW_Y = -4;
/** The top of the ears (their rim), cm: the scalp above this must not show. */
export const EAR_TOP_Y = 8;
/**
 * Fill density in the browser: 0.15 of the default 0.5 keeps SwiftShader frames to about a
 * minute on a busy machine. The Node test checks coverage at this density and at 0.5.
 */
export const BOB_FILL_DENSITY = 0.15;

export type BobStep =
  | { readonly implant: readonly Vec3[] }
  /** A level-2 eraser stroke across the hair at this height, in the view's screen direction. */
  | { readonly cut: { readonly y: number; readonly leftToRight: boolean } }
  /** Turn the view about the vertical by this many degrees (right-button drags). */
  | { readonly turn: number };

export const BOB: readonly BobStep[] = [
  // from the front: the fringe, down to the brows
  {
    implant: [
      [0, 15.5, 6],
      [0, 12, 10],
      [0, 9.5, 10.8],
    ],
  },
  {
    implant: [
      [2.5, 15.2, 5.5],
      [3, 12, 9.7],
      [3.2, 9.5, 10.3],
    ],
  },
  {
    implant: [
      [4.8, 14, 4.5],
      [5.7, 11.5, 8],
      [6, 9.5, 8.5],
    ],
  },
  { turn: 90 },
  // from the side (this turn shows the head's -x side): top, temple, over and behind the ear,
  // from the crown; every lock falls past the jaw, to be cut
  {
    implant: [
      [-1.5, 16, 1],
      [-6.5, 13, 1],
      [-8.5, 6, 1],
      [-8.5, -8, 1],
    ],
  },
  {
    implant: [
      [-5.5, 12.5, 2],
      [-7.8, 8, 3],
      [-8.2, 0, 3],
      [-7.8, -8, 3],
    ],
  },
  {
    implant: [
      [-6, 11, -1],
      [-8.5, 6, -1],
      [-8.5, -8, -1],
    ],
  },
  {
    implant: [
      [-5.5, 8, -5],
      [-8, 4, -5],
      [-8, -8, -5],
    ],
  },
  {
    implant: [
      [-3, 15, -6],
      [-6.5, 9, -8],
      [-6.5, -8, -8],
    ],
  },
  {
    implant: [
      [-5.5, 3, -5.5],
      [-7.5, 0, -6],
      [-7.5, -8, -6],
    ],
  },
  { cut: { y: JAW_Y, leftToRight: true } },
  { turn: 90 },
  // from the back: the crown, beside the middle, and the nape
  {
    implant: [
      [0, 16, -6],
      [0, 8, -11.5],
      [0, -8, -10.5],
    ],
  },
  {
    implant: [
      [-3, 14, -8],
      [-4, 6, -11.5],
      [-4, -8, -10.5],
    ],
  },
  {
    implant: [
      [-5.5, 10, -8],
      [-7, 2, -9.5],
      [-7, -8, -8.5],
    ],
  },
  {
    implant: [
      [-2, 6, -10],
      [-2.5, 0, -10],
      [-2.5, -8, -9.5],
    ],
  },
  {
    implant: [
      [-2.5, 2, -8.5],
      [-3, -2, -9],
      [-3, -8, -9],
    ],
  },
  {
    implant: [
      [-5.5, 4, -7.5],
      [-6.5, 0, -8.5],
      [-6.5, -8, -8.5],
    ],
  },
  { cut: { y: JAW_Y, leftToRight: false } },
];

/** The session the bob is drawn in: a bald mannequin, as new work starts, fill thinned for SwiftShader. */
export function bobStartLog(): SessionLog {
  return {
    format: SESSION_FORMAT,
    version: SESSION_VERSION,
    viewport: BOB_VIEW,
    camera: defaultCamera(BOB_VIEW.width, BOB_VIEW.height),
    settings: {
      level: 3,
      eraser: false,
      activeColour: [...DEFAULT_COLOUR] as [number, number, number],
      followHead: true,
      fill: true,
      recognizer: 2,
      picking: 2,
      trackball: 2,
    },
    style: { surface: NEW_HEAD, clusters: [], nextId: 1, fill: { on: true, density: BOB_FILL_DENSITY } },
    events: [],
  };
}
