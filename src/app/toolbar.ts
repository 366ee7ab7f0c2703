// The buttons along the top and the status line (level, pen end, what the last stroke did, message).
import type { Feedback } from '../core/engine/engine.ts';
import type { Level } from '../core/sketch/pressure.ts';
import type { MirrorPlane } from '../core/hair/mirror.ts';
import { combFalloffName, commandNamed, fillFadeName } from '../core/engine/commands.ts';

export interface ToolbarActions {
  load(): void;
  save(): void;
  newStyle(): void;
  undo(): void;
  redo(): void;
  downloadLog(): void;
  home(): void;
  level(l: Level): void;
  eraser(): void;
  fill(): void;
  /** The fill's next fade (3 cm, 6 cm, none, 1.5 cm). */
  fillFade(): void;
  mirror(): void;
  /** Mirror across the next axis (x, y, z) through the middle of the head (and switch mirror on). */
  mirrorAxis(): void;
  /** The comb's next falloff (even, tips more, tips only). */
  combFalloff(): void;
  help(): void;
}

export interface Toolbar {
  /** `outcome`: what the last stroke did (see outcomeText), shown until the next stroke; `note`: a
   * remark on it (an implant outside the scalp); `mirrorPlane`: where mirror goes when on. */
  update(
    fb: Feedback,
    info: {
      clusters: number;
      strands: number;
      outcome?: string | null;
      note?: string | null;
      mirrorPlane?: MirrorPlane;
    },
  ): void;
}

export function createToolbar(hud: HTMLElement, app: HTMLElement, act: ToolbarActions): Toolbar {
  const button = (label: string, title: string, fn: () => void, id?: string): HTMLButtonElement => {
    const b = document.createElement('button');
    b.textContent = label;
    b.title = title;
    if (id) b.id = id;
    b.addEventListener('click', (e) => {
      e.preventDefault();
      fn();
      (b as HTMLElement).blur();
    });
    return b;
  };
  const group = (...items: HTMLElement[]): HTMLElement => {
    const g = document.createElement('div');
    g.className = 'group';
    g.append(...items);
    return g;
  };
  const sep = (): HTMLElement => Object.assign(document.createElement('div'), { className: 'sep' });

  // a command's button: its label and tooltip from the command table (engine/commands.ts)
  const command = (name: string, fn: () => void, id: string): HTMLButtonElement => {
    const b = commandNamed(name)?.button;
    return button(b?.label ?? name, b?.title ?? '', fn, id);
  };
  const undo = command('undo', act.undo, 'btn-undo');
  const redo = command('redo', act.redo, 'btn-redo');
  const levels = ([1, 2, 3] as Level[]).map((l) =>
    button(String(l), `Level ${l} for mouse and touch (key ${l})`, () => act.level(l), `btn-level-${l}`),
  );
  const eraser = command('eraser', act.eraser, 'btn-eraser');
  const fill = command('fill', act.fill, 'btn-fill');
  const fade = command('fill fade', act.fillFade, 'btn-fill-fade');
  const mirror = command('mirror', act.mirror, 'btn-mirror');
  const axis = command('mirror axis', act.mirrorAxis, 'btn-mirror-axis');
  axis.className = 'axis';
  const comb = command('comb', act.combFalloff, 'btn-comb');
  hud.append(
    group(
      button(
        'Load',
        'Open a project, a mesh (OBJ, glTF, GLB, PLY, STL) or a session log; or drop one on the page',
        act.load,
        'btn-load',
      ),
      button('Save', 'Save the project (.hairsketch.json)', act.save, 'btn-save'),
      command('new', act.newStyle, 'btn-new'),
      command('home', act.home, 'btn-home'),
    ),
    sep(),
    group(undo, redo),
    sep(),
    group(...levels, eraser),
    sep(),
    group(fill, fade, mirror, axis, comb),
    sep(),
    group(
      button('Log', 'Download the session log', act.downloadLog, 'btn-log'),
      button('?', 'Help (?)', act.help, 'btn-help'),
    ),
  );
  const status = document.createElement('div');
  status.id = 'status';
  const message = document.createElement('div');
  message.id = 'message';
  app.append(status, message);
  let shown = '';

  return {
    update(fb, info) {
      undo.disabled = !fb.canUndo;
      redo.disabled = !fb.canRedo;
      levels.forEach((b, i) => {
        b.classList.toggle('on', fb.level === i + 1);
      });
      eraser.classList.toggle('on', fb.eraser);
      fill.classList.toggle('on', fb.fill);
      const fadeLabel = fb.fillFade === null ? 'Fade' : fb.fillFade === 0 ? 'Fade: none' : `Fade: ${fb.fillFade} cm`;
      if (fade.textContent !== fadeLabel) {
        fade.textContent = fadeLabel;
        fade.title =
          fb.fillFade === null
            ? 'Fill full to the edge of its reach; Shift+F or click: fade it out beyond the outermost clusters'
            : `Fill ${fb.fillFade === 0 ? 'does not fade' : `fades out over ${fb.fillFade} cm`} beyond the outermost clusters; Shift+F or click for the next (3 cm, 6 cm, none, 1.5 cm)`;
      }
      mirror.classList.toggle('on', fb.mirror !== null);
      const plane = fb.mirror ?? info.mirrorPlane;
      if (plane && axis.textContent !== plane.axis) axis.textContent = plane.axis;
      const axisTitle = plane
        ? `Mirror plane: across ${plane.axis} = ${plane.at.toFixed(1)} cm; click or Shift+M for the next axis (x, y, z) through the middle of the head`
        : '';
      if (axis.title !== axisTitle) axis.title = axisTitle;
      const combLabel = fb.comb === null ? 'Comb: flat' : `Comb: ${combFalloffName(fb.comb)}`;
      if (comb.textContent !== combLabel) {
        comb.textContent = combLabel;
        comb.title =
          fb.comb === null
            ? "The comb moves hair in the view's plane, as the paper's (C: the 3D comb)"
            : `The 3D comb moves ${fb.comb === 0 ? 'every point of the hair alike' : fb.comb === 1 ? 'the tips, and the roots not at all' : 'the tips more than the roots'}; C or click for the next (even, tips more, tips only)`;
      }
      // written on every engine change (each pointer sample): touch the DOM only when something shown changed
      const modes = `${fb.fill ? ` · fill${fb.fillFade !== null ? ` ${fillFadeName(fb.fillFade)}` : ''}` : ''}${fb.mirror ? ` · mirror ${fb.mirror.axis} = ${fb.mirror.at.toFixed(1)}` : ''}${fb.comb !== null ? ` · comb ${combFalloffName(fb.comb)}` : ''}`;
      // a hovering pen's level is what its pressure will pick, not the buttons' (those are the mouse's)
      const level = fb.levelByPressure ? 'by pressure' : String(fb.level);
      const key = [level, fb.eraser, info.clusters, info.strands, info.outcome, info.note, modes].join('|');
      if (key !== shown) {
        shown = key;
        status.innerHTML = `Level <b>${level}</b> · <b>${fb.eraser ? 'eraser' : 'tip'}</b> · ${info.clusters} ${info.clusters === 1 ? 'cluster' : 'clusters'}, ${info.strands} strands${modes}`;
        if (info.outcome) {
          const last = document.createElement('span');
          last.id = 'outcome';
          last.textContent = info.outcome;
          status.append(' · ', last);
        }
        if (info.note) {
          const note = document.createElement('i');
          note.id = 'scalp-note';
          note.textContent = info.note;
          status.append(' · ', note);
        }
        status.dataset.level = String(fb.level);
        status.dataset.eraser = String(fb.eraser);
      }
      const text = fb.message ?? '';
      if (message.textContent !== text) message.textContent = text;
    },
  };
}
