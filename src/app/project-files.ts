// Project files and meshes in the page: Save downloads `name.hairsketch.json`; Load and
// drag-and-drop open a project, a session log, USD guides (.usda: clusters on their mesh), or a
// mesh (OBJ, glTF/GLB, a .gltf with its .bin, PLY, STL) to grow a new hairstyle on; the Export buttons write USD, OBJ and PNG. A file that cannot be opened
// is said in the page and changes nothing.
import { parseSessionLog } from '../core/formats/session-log.ts';
import { newWorkEngine } from './new-work.ts';
import { midPlane } from '../core/hair/mirror.ts';
import type { Engine } from '../core/engine/engine.ts';
import { streamAbc } from '../core/export/alembic.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import {
  describeLoadedMesh,
  MESH_EXTENSIONS,
  MESH_LIMITS,
  type LoadedMesh,
  readMesh,
  type ReadOptions,
} from '../core/import/meshes.ts';
import { streamObj } from '../core/export/obj.ts';
import { MemorySink } from '../core/export/sink.ts';
import {
  loadProject,
  PROJECT_EXTENSION,
  PROJECT_LIMITS,
  saveProject,
  type EmbeddedMesh,
  type Project,
} from '../core/formats/project.ts';
import { openProject as openOnSurface } from '../core/open/project-scene.ts';
import { buildSurface, type BuiltSurface } from '../core/surface/built-surface.ts';
import { UNITS, UP_AXES, type Units, type UpAxis } from '../core/formats/units.ts';
import { streamUsd } from '../core/export/usd.ts';
import { importUsdGuides } from '../core/import/usd-guides.ts';
import { USDA_LIMITS, UsdaError } from '../core/import/usda-reader.ts';
import type { HairStrands } from '../core/strands/hair-strands.ts';
import { MeshError } from '../core/surface/mesh.ts';
import { withViewport } from '../core/view/camera.ts';
import type { HairView } from '../render/types.ts';
import { createMeshProgress, MESH_PROGRESS_BYTES, readWithProgress } from './mesh-progress.ts';

export type ExportKind = 'usd-strands' | 'usd-guides' | 'abc' | 'obj' | 'obj-m' | 'png' | 'png-sheet';

export interface FilesHost {
  engine(): Engine;
  scene(): BuiltSurface;
  embedded(): EmbeddedMesh | undefined;
  /**
   * Shows a new engine on a scene; `embedded` is the mesh saved with it (none for the default
   * head), kept as read: the scene's copy has its triangles in BVH order, which hashes differently.
   */
  show(scene: BuiltSurface, engine: Engine, embedded: EmbeddedMesh | undefined): void;
  /** Strands of a hairstyle as the page draws them. */
  strands(style: Hairstyle): HairStrands;
  /** Opens a session log (hairsketch-session JSON); throws with a message when it is bad. */
  replayLog(text: string): void;
  /** The time stamp the page gives its events (ms). */
  now(): number;
  readonly view: HairView;
}

export interface ProjectFiles {
  save(): void;
  /** Asks for a file and opens it. */
  load(): void;
  open(file: File, opts?: ReadOptions): Promise<boolean>;
  /** Several files chosen or dropped together: a .gltf with its .bin, or one file. */
  openFiles(files: readonly File[]): Promise<boolean>;
  exportAs(kind: ExportKind): Promise<void>;
  /** Asks before the hairstyle is replaced (when it has clusters); false: keep the work. */
  mayReplace(what: string): boolean;
  /** Shows a message in the page, with an optional control after it (a button). */
  notify(text: string, error?: boolean, extra?: HTMLElement): void;
  /** The last message shown (tests read it). */
  readonly message: { text: string; error: boolean } | null;
}

const CSS = `
#io-message { position: absolute; left: 50%; top: calc(var(--hud-bottom, 76px) + 4px); transform: translateX(-50%); max-width: min(760px, 92vw);
  padding: 7px 12px; border-radius: 6px; background: #2c3a4ee8; border: 1px solid #4f6a8f; font-size: 13px; line-height: 1.4; z-index: 5; }
#io-message.error { background: #5a2c2ce8; border-color: #a05555; }
#io-message[hidden] { display: none; }
#io-message select { margin-left: 6px; background: #222; color: #eee; border: 1px solid #666; border-radius: 4px; }
#io-message .close { margin-left: 10px; cursor: pointer; color: #bbb; }
#io-drop { position: absolute; inset: 0; display: grid; place-items: center; background: #15306080; color: #fff; font-size: 20px;
  border: 3px dashed #8fb3ff; pointer-events: none; z-index: 6; }
#io-drop[hidden] { display: none; }
`;

const baseName = (name: string): string =>
  name.replace(/\.hairsketch\.json$/i, '').replace(/\.[^.]+$/, '') || 'hairstyle';

function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = Object.assign(document.createElement('a'), { href: url, download: name });
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

const isMeshName = (name: string): boolean => MESH_EXTENSIONS.some((e) => name.toLowerCase().endsWith(e));
const isUsdName = (name: string): boolean => /\.usda?$/i.test(name);

export function createProjectFiles(app: HTMLElement, hud: HTMLElement, host: FilesHost): ProjectFiles {
  // a constructed sheet, not a <style> element: a strict Content-Security-Policy allows it
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(CSS);
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  const box = Object.assign(document.createElement('div'), { id: 'io-message', hidden: true });
  const drop = Object.assign(document.createElement('div'), {
    id: 'io-drop',
    hidden: true,
    textContent:
      'Drop a project (.hairsketch.json), USD guides (.usda) or a mesh (OBJ, glTF with its .bin, GLB, PLY, STL)',
  });
  app.append(box, drop);
  const progress = createMeshProgress(app);

  let name = 'hairstyle';
  let last: { text: string; error: boolean } | null = null;
  let hideTimer: ReturnType<typeof setTimeout> | null = null;

  function say(text: string, error = false, extra?: HTMLElement): void {
    last = { text, error };
    box.replaceChildren(document.createTextNode(text));
    if (extra) box.append(extra);
    const close = Object.assign(document.createElement('span'), {
      className: 'close',
      textContent: '✕',
      title: 'Dismiss',
    });
    close.addEventListener('click', () => (box.hidden = true));
    box.append(close);
    box.classList.toggle('error', error);
    box.hidden = false;
    if (hideTimer) clearTimeout(hideTimer);
    hideTimer = error || extra ? null : setTimeout(() => (box.hidden = true), 8000);
  }

  /** Units and up-axis choices after a mesh was opened: picking one reads the file again. */
  function meshChoices(file: File, units: Units, guessed: boolean, up: UpAxis, beside: readonly File[]): HTMLElement {
    const span = document.createElement('span');
    const sel = (label: string, values: readonly string[], current: string, onPick: (v: string) => void): void => {
      const s = document.createElement('select');
      s.title = label;
      for (const v of values)
        s.append(new Option(v === 'auto' ? `${label}: guess` : `${label}: ${v}`, v, false, v === current));
      s.addEventListener('change', () => onPick(s.value));
      span.append(s);
    };
    sel(
      'units',
      ['auto', ...UNITS],
      guessed ? 'auto' : units,
      (v) => void open(file, { units: v as Units | 'auto', upAxis: up }, false, beside),
    );
    sel(
      'up',
      UP_AXES,
      up,
      (v) => void open(file, { units: guessed ? 'auto' : units, upAxis: v as UpAxis }, false, beside),
    );
    span.id = 'io-mesh-choices';
    return span;
  }

  function openProject(file: Project, fileName: string, readNotes: readonly string[] = []): void {
    // roots off the surface are moved onto it, and said (or the file is refused: the caller says why)
    const { project: p, scene, notes: rootNotes } = openOnSurface(file);
    const notes = [...readNotes, ...rootNotes];
    const cur = host.engine().camera;
    const engine = newWorkEngine({
      ...scene,
      camera: withViewport(p.camera, cur.width, cur.height),
      start: { activeColour: [...p.activeColour], ...(p.mesh ? { mirrorPlane: midPlane(scene.mesh) } : {}) },
      style: p.style,
      embedded: p.mesh,
    });
    host.show(scene, engine, p.mesh);
    name = baseName(fileName);
    say(
      `Opened ${fileName}: ${p.style.clusters.length} clusters on ${p.mesh ? `"${p.mesh.name}"` : 'the default head'}${notes.length ? ` (${notes.join('; ')})` : ''}.`,
    );
  }

  /**
   * Every action that replaces the hairstyle (open a project, a log or a mesh, New) asks the
   * same question first when there is work to lose; false: the person said no.
   */
  function mayReplace(what: string): boolean {
    const n = host.engine().committed.clusters.length;
    return (
      n === 0 ||
      confirm(
        `${what}? The current hairstyle (${n} cluster${n > 1 ? 's' : ''}) will be replaced; save first to keep it.`,
      )
    );
  }

  async function openMesh(file: File, opts: ReadOptions, ask: boolean, beside: readonly File[]): Promise<boolean> {
    const large = file.size >= MESH_PROGRESS_BYTES;
    const mb = `${(file.size / 1048576).toFixed(1)} MB`;
    try {
      if (large) await progress.step('reading', `${file.name} (${mb})`);
      const bytes = large
        ? await readWithProgress(file, (f) => progress.reading(f))
        : new Uint8Array(await file.arrayBuffer());
      // a .gltf's .bin (and pictures) chosen with it, by name: the reader uses only what its JSON names
      const resources = new Map<string, Uint8Array>();
      for (const f of beside) resources.set(f.name, new Uint8Array(await f.arrayBuffer()));
      if (large) await progress.step('parsing', `${file.name} (${mb})`);
      const m = await readMesh(bytes, file.name, opts, resources);
      progress.done();
      if (ask && !mayReplace(`Start a new hairstyle on ${file.name}`)) return false;
      if (large) await progress.step('field', `${(m.mesh.indices.length / 3).toLocaleString('en')} triangles`);
      // as a replay of the log builds it
      return showMesh(file, m, buildSurface(m.mesh, host.engine().profile.exactMeshMath), beside);
    } finally {
      progress.done();
    }
  }

  function showMesh(file: File, m: LoadedMesh, scene: BuiltSurface, beside: readonly File[]): boolean {
    const embedded = { mesh: m.mesh, name: file.name, sourceUnits: m.units, sourceUpAxis: m.upAxis };
    // the same engine, so the session log records the load (and each units or axis change)
    const engine = host.engine();
    engine.loadMesh(embedded, scene, host.now());
    // mirror moves to the new mesh's middle along its axis (recorded, so the log replays it)
    const plane = midPlane(scene.mesh, engine.state.mirrorChoice.axis);
    engine.handle({
      type: 'command',
      name: 'mirror',
      on: engine.feedback.mirror !== null,
      axis: plane.axis,
      at: plane.at,
      t: host.now(),
    });
    host.show(scene, engine, embedded);
    name = baseName(file.name);
    say(`${describeLoadedMesh(m)}.`, false, meshChoices(file, m.units, m.unitsGuessed, m.upAxis, beside));
    return true;
  }

  async function open(file: File, opts: ReadOptions = {}, ask = true, beside: readonly File[] = []): Promise<boolean> {
    const unchanged = ' Your work is unchanged.';
    try {
      if (isMeshName(file.name)) {
        const size = beside.reduce((n, f) => n + f.size, file.size);
        if (size > MESH_LIMITS.maxFileBytes)
          throw new MeshError(
            `${file.name}${beside.length ? ' and the files with it' : ''} are ${(size / 1048576).toFixed(0)} MB; the limit for a mesh is ${MESH_LIMITS.maxFileBytes / 1048576} MB`,
          );
        return await openMesh(file, opts, ask, beside);
      }
      if (isUsdName(file.name)) {
        if (file.size > USDA_LIMITS.maxChars)
          throw new UsdaError(
            `it is ${(file.size / 1048576).toFixed(0)} MB; the limit for USD text is ${USDA_LIMITS.maxChars / 1048576} MB`,
          );
        const g = importUsdGuides(await file.text(), file.name); // a bad file says why before anything is asked
        if (ask && !mayReplace(`Open ${file.name}`)) return false;
        openProject(g.project, file.name, g.notes);
        return true;
      }
      if (file.size > PROJECT_LIMITS.maxFileChars) {
        say(
          `Could not open ${file.name}: it is ${(file.size / 1048576).toFixed(1)} MB; the limit for a project is ${PROJECT_LIMITS.maxFileChars / 1048576} MB.${unchanged}`,
          true,
        );
        return false;
      }
      const text = await file.text();
      if (/"format"\s*:\s*"hairsketch-session"/.test(text.slice(0, 4096))) {
        parseSessionLog(text); // a bad log says why before anything is asked or replaced
        if (ask && !mayReplace(`Replay ${file.name}`)) return false;
        host.replayLog(text);
        name = baseName(file.name.replace(/\.session\.json$/i, '.json'));
        say(`Replayed the session log ${file.name}.`);
        return true;
      }
      const r = loadProject(text);
      if (!r.ok) {
        say(`Could not open ${file.name}: ${r.error}.${unchanged}`, true);
        return false;
      }
      if (ask && !mayReplace(`Open ${file.name}`)) return false;
      openProject(r.project, file.name);
      return true;
    } catch (e) {
      say(`Could not open ${file.name}: ${(e as Error).message}.${unchanged}`, true);
      return false;
    }
  }

  /** Files chosen or dropped together: one file, or a .gltf with the files it names (its .bin). */
  async function openFiles(files: readonly File[]): Promise<boolean> {
    if (files.length <= 1) return files[0] ? open(files[0]) : false;
    const gltf = files.filter((f) => /\.gltf$/i.test(f.name));
    if (gltf.length === 1)
      return open(
        gltf[0]!,
        {},
        true,
        files.filter((f) => f !== gltf[0]),
      );
    const names = files.map((f) => f.name).join(', ');
    say(`Open one file at a time (a .gltf may come with its .bin); got ${names}. Your work is unchanged.`, true);
    return false;
  }

  function pick(): void {
    const input = Object.assign(document.createElement('input'), {
      type: 'file',
      multiple: true,
      accept: [PROJECT_EXTENSION, '.json', '.usda', '.usd', ...MESH_EXTENSIONS, '.bin'].join(','),
    });
    input.addEventListener('change', () => {
      if (input.files?.length) void openFiles([...input.files]);
    });
    input.click();
  }

  function save(): void {
    const e = host.engine();
    const embedded = host.embedded();
    const p: Project = embedded
      ? { style: e.committed, camera: e.camera, activeColour: e.activeColour, mesh: embedded }
      : { style: e.committed, camera: e.camera, activeColour: e.activeColour };
    download(`${name}${PROJECT_EXTENSION}`, new Blob([saveProject(p)], { type: 'application/json' }));
    say(`Saved ${name}${PROJECT_EXTENSION}.`);
  }

  async function exportAs(kind: ExportKind): Promise<void> {
    try {
      if (kind === 'png' || kind === 'png-sheet') {
        // A clean picture: hair opaque, no overlays, at the size chosen beside the buttons.
        const size = Number(sizeSelect.value) || undefined;
        const file = `${name}${kind === 'png-sheet' ? '-sheet' : ''}.png`;
        download(
          file,
          await host.view.picture({ size, transparent: transparent.checked, sheet: kind === 'png-sheet' }),
        );
        say(`Exported ${file}.`);
        return;
      }
      const styleNow = host.engine().committed;
      const mode = kind === 'usd-guides' ? 'guides' : 'strands';
      const input = {
        style: styleNow,
        mesh: host.scene().mesh,
        mode,
        strands: mode === 'strands' ? host.strands(styleNow) : undefined,
        activeColour: host.engine().activeColour,
      } as const;
      const obj = kind === 'obj' || kind === 'obj-m';
      // the file in parts of about a megabyte: the Blob is made from them, never one large array
      const sink = new MemorySink();
      if (obj) streamObj({ ...input, units: kind === 'obj-m' ? 'm' : 'cm' }, sink);
      else if (kind === 'abc') streamAbc(input, sink);
      else streamUsd(input, sink);
      const file = obj
        ? `${name}${kind === 'obj-m' ? '-m' : ''}.obj`
        : kind === 'abc'
          ? `${name}.abc`
          : `${name}${kind === 'usd-guides' ? '-guides' : ''}.usda`;
      const type = obj ? 'model/obj' : kind === 'abc' ? 'application/octet-stream' : 'model/vnd.usda';
      download(file, new Blob(sink.parts as Uint8Array<ArrayBuffer>[], { type }));
      say(`Exported ${file} (${(sink.length / 1048576).toFixed(1)} MB).`);
    } catch (e) {
      say(`Export failed: ${(e as Error).message}`, true);
    }
  }

  // Export buttons, beside the page's own.
  const group = document.createElement('div');
  group.className = 'group';
  group.id = 'io-export';
  const exports: [string, string, Parameters<typeof exportAs>[0]][] = [
    ['USD', 'Export every strand as USD (.usda): Blender, Houdini, Maya, Omniverse', 'usd-strands'],
    ['USD guides', "Export only each cluster's control curve as USD", 'usd-guides'],
    [
      'Alembic',
      'Export every strand and guide as Alembic curves (.abc) with groom attributes: Unreal, Houdini, Maya',
      'abc',
    ],
    ['OBJ', 'Export the head and every strand as OBJ polylines, in centimetres', 'obj'],
    ['OBJ (m)', 'The same OBJ in metres (what Blender assumes for OBJ numbers)', 'obj-m'],
    ['PNG', 'Save a picture of the current view without the editing overlays', 'png'],
    ['Sheet', 'Save front, side, back and three-quarter views in one picture', 'png-sheet'],
  ];
  for (const [label, title, kind] of exports) {
    const b = document.createElement('button');
    b.textContent = label;
    b.title = title;
    b.id = `btn-export-${kind}`;
    b.addEventListener('click', (e) => {
      e.preventDefault();
      b.blur();
      void exportAs(kind);
    });
    group.append(b);
  }
  // Picture size (longest side) and background for the PNG and Sheet buttons.
  const sizeSelect = document.createElement('select');
  sizeSelect.id = 'export-size';
  sizeSelect.title = 'Picture size (longest side, pixels)';
  for (const [label, v] of [
    ['view size', ''],
    ['1024 px', '1024'],
    ['2048 px', '2048'],
    ['4096 px', '4096'],
  ])
    sizeSelect.append(Object.assign(document.createElement('option'), { textContent: label, value: v }));
  const transparent = Object.assign(document.createElement('input'), { type: 'checkbox', id: 'export-transparent' });
  const tLabel = Object.assign(document.createElement('label'), { title: 'Transparent background for pictures' });
  tLabel.append(transparent, ' transparent');
  group.append(sizeSelect, tLabel);
  const sep = Object.assign(document.createElement('div'), { className: 'sep' });
  hud.append(sep, group);

  // Drag and drop anywhere on the page.
  let depth = 0;
  addEventListener('dragenter', (e) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    depth++;
    drop.hidden = false;
  });
  addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) drop.hidden = true;
  });
  addEventListener('dragover', (e) => e.preventDefault());
  addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    drop.hidden = true;
    const files = e.dataTransfer?.files;
    if (files?.length) void openFiles([...files]);
  });

  return {
    save,
    load: pick,
    open,
    openFiles,
    exportAs,
    notify: (text, error = false, extra) => say(text, error, extra),
    mayReplace,
    get message() {
      return last;
    },
  };
}
