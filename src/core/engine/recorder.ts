// Session recording: everything fed to the engine, in order, with what it started from, so a
// log replays through a fresh engine to the same hairstyle (in the page or in `hairsketch replay`).
import type { Hairstyle } from '../hair/hairstyle.ts';
import { type EmbeddedMesh, embeddedMeshJson, type MeshSurfaceJson } from '../formats/project.ts';
import type { SessionEvent, SessionLog } from '../formats/session-log.ts';
import { SESSION_FORMAT, SESSION_VERSION } from '../formats/session-log.ts';
import type { Camera } from '../view/camera.ts';

export interface RecordingStart {
  readonly camera: Camera;
  readonly settings: SessionLog['settings'];
  readonly style?: Hairstyle;
  readonly history?: { readonly past: readonly Hairstyle[]; readonly future: readonly Hairstyle[] };
  /** The mesh the starting style grows on (absent on a built-in head). */
  readonly embedded?: EmbeddedMesh;
}

export class SessionRecorder {
  private readonly recorded: SessionEvent[] = [];
  private readonly mesh: MeshSurfaceJson | undefined;

  constructor(private readonly start: RecordingStart) {
    const s = start.style?.surface;
    // the log embeds the mesh its starting hairstyle grows on, under the name the hairstyle gives it
    this.mesh = start.embedded && s?.kind === 'mesh' ? embeddedMeshJson(start.embedded, s.name) : undefined;
  }

  record(ev: SessionEvent): void {
    this.recorded.push(ev);
  }

  get events(): readonly SessionEvent[] {
    return this.recorded;
  }

  /** The log of everything recorded so far. */
  log(): SessionLog {
    const { camera, settings, style, history } = this.start;
    const mesh = this.mesh;
    return {
      format: SESSION_FORMAT,
      version: SESSION_VERSION,
      viewport: { width: camera.width, height: camera.height },
      camera,
      settings,
      ...(style ? { style } : {}),
      ...(mesh ? { surface: mesh } : {}),
      ...(history ? { history: { past: history.past, future: history.future } } : {}),
      events: this.recorded.slice(),
    };
  }
}
