// Length units and up axes a loaded mesh may come in; everything inside hairsketch is cm, +Y up.
export const UNITS = ['mm', 'cm', 'dm', 'm', 'in'] as const;
export type Units = (typeof UNITS)[number];
export const CM_PER_UNIT: Readonly<Record<Units, number>> = { mm: 0.1, cm: 1, dm: 10, m: 100, in: 2.54 };

export const UP_AXES = ['+Y', '+Z'] as const;
/** +Z is Blender's convention (face towards -Y); it is turned so that it faces +Z with +Y up. */
export type UpAxis = (typeof UP_AXES)[number];
