// The surface the hair grows on, and the hair scene on it: the built-in head or a mesh opened in
// the session (a 'surface' event, recorded with the mesh itself so the log replays on it).
import type { Hairstyle } from '../hair/hairstyle.ts';
import { emptyHairstyle } from '../hair/hairstyle.ts';
import { type EmbeddedMesh, readMesh } from '../formats/project.ts';
import { SessionLogError, type SurfaceInput } from '../formats/session-log.ts';
import { type FillPoolMaker, HairScene } from '../scene/hair-scene.ts';
import { type BuiltSurface, buildSurface } from '../surface/built-surface.ts';

export class SurfacePart {
  built: BuiltSurface;
  /** Everything derived from the hairstyle on this surface (strands, fill, their caches). */
  hair: HairScene;
  /** The mesh hair grows on now, when it is not a built-in head. */
  embedded: EmbeddedMesh | undefined;
  /** A mesh the page opened and built already, for the 'surface' event that records it. */
  private prebuilt: BuiltSurface | null = null;

  constructor(
    built: BuiltSurface,
    embedded: EmbeddedMesh | undefined,
    private readonly makePool: FillPoolMaker | undefined,
    private readonly exactMath: boolean,
  ) {
    this.built = built;
    this.embedded = embedded;
    this.hair = new HairScene(built, makePool);
  }

  /** The page built this mesh's surface itself: the next 'surface' event takes it. */
  expect(built: BuiltSurface): void {
    this.prebuilt = built;
  }

  /** A mesh opened: the new surface, and the new (bald) hairstyle that starts on it. */
  open(ev: SurfaceInput): Hairstyle {
    const m = readMesh(ev.mesh);
    if (typeof m === 'string') throw new SessionLogError(`session log's mesh "${ev.mesh.name}": ${m}`);
    this.built = this.prebuilt ?? buildSurface(m.mesh, this.exactMath);
    this.prebuilt = null;
    this.embedded = m;
    this.hair.close();
    this.hair = new HairScene(this.built, this.makePool);
    return emptyHairstyle({ kind: 'mesh', name: m.name, hash: ev.mesh.hash });
  }
}
