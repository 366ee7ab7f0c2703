// Engines for tests, made as the old flat options read: the newest behaviours (as new work has
// them), with the start (level, pen end, colour) and the features a test names; every other
// setting absent, as in a log made without it.
import { DEFAULT_COLOUR } from '../../src/core/hair/cluster.ts';
import { Engine, type EngineOptions } from '../../src/core/engine/engine.ts';
import { NEWEST, type SessionSettings } from '../../src/core/profile/profile.ts';

export type TestEngineOptions = Omit<EngineOptions, 'settings' | 'customTools'> &
  Partial<Omit<SessionSettings, 'tools'>> & {
    /** Tools in place of the built-in list. */
    readonly tools?: EngineOptions['customTools'];
  };

const SETTING_KEYS = [
  'followHead',
  'comb',
  'strandCuts',
  'fill',
  'mirror',
  'mirrorPlane',
  'recognizer',
  'picking',
  'trackball',
  'mirroring',
  'meshMath',
  'newFill',
  'implanting',
  'homing',
] as const;

/** The settings such options name. */
export function testSettings(o: Partial<Omit<SessionSettings, 'tools'>> & { tools?: unknown }): SessionSettings {
  const s: Record<string, unknown> = {
    level: o.level ?? 3,
    eraser: o.eraser ?? false,
    activeColour: o.activeColour ?? DEFAULT_COLOUR,
    ...NEWEST,
  };
  for (const k of SETTING_KEYS) if (o[k] !== undefined) s[k] = o[k];
  return s as SessionSettings;
}

export function testEngine(o: TestEngineOptions): Engine {
  const { level, eraser, activeColour, tools, ...rest } = o;
  const opts: Record<string, unknown> = { ...rest };
  for (const k of SETTING_KEYS) delete opts[k];
  return new Engine({
    ...(opts as Omit<EngineOptions, 'settings'>),
    ...(tools ? { customTools: tools } : {}),
    settings: testSettings({ ...o, tools: undefined }),
  });
}
