// The progress line for a large mesh: reading the file (a bar by bytes read), parsing it, then
// building its surface and distance field (seconds for a large mesh, on this thread). Each step
// is painted before it runs, so the page says what it is doing instead of looking frozen.

/** From this size up a mesh shows its progress; a small one opens before a line could be read. */
export const MESH_PROGRESS_BYTES = 512 * 1024;

export type MeshStep = 'reading' | 'parsing' | 'field';

const STEP_TEXT: Record<MeshStep, string> = {
  reading: 'Reading',
  parsing: 'Parsing',
  field: 'Building the surface and distance field of',
};

export interface MeshProgress {
  /** Shows a step (fraction 0..1 of the whole when known) and waits until it is on screen. */
  step(step: MeshStep, detail: string, fraction?: number): Promise<void>;
  /** A fraction of the reading step, without waiting for a frame. */
  reading(fraction: number): void;
  done(): void;
}

const painted = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));

export function createMeshProgress(parent: HTMLElement): MeshProgress {
  const el = Object.assign(document.createElement('div'), { id: 'mesh-progress', hidden: true });
  el.setAttribute('role', 'status');
  const text = document.createElement('span');
  const bar = Object.assign(document.createElement('progress'), { max: 1, value: 0 });
  el.append(text, bar);
  parent.append(el);
  // reading is the first third of the bar, parsing the second, the field the last
  const at: Record<MeshStep, number> = { reading: 0, parsing: 1 / 3, field: 2 / 3 };
  let name = '';
  return {
    async step(step, detail, fraction) {
      name = detail;
      text.textContent = `${STEP_TEXT[step]} ${detail}…`;
      el.dataset.step = step;
      bar.value = fraction ?? at[step];
      el.hidden = false;
      await painted();
    },
    reading(fraction) {
      bar.value = Math.min(1, Math.max(0, fraction)) / 3;
      text.textContent = `${STEP_TEXT.reading} ${name}… ${Math.round(fraction * 100)}%`;
    },
    done() {
      el.hidden = true;
      delete el.dataset.step;
    },
  };
}

/** A file's bytes, read in parts so `onPart` can report how far it got. */
export async function readWithProgress(file: File, onPart: (fraction: number) => void): Promise<Uint8Array> {
  const out = new Uint8Array(file.size);
  const reader = file.stream().getReader();
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (n + value.length > out.length) throw new Error(`${file.name} grew while it was read`);
    out.set(value, n);
    n += value.length;
    onPart(file.size ? n / file.size : 1);
  }
  return n === out.length ? out : out.subarray(0, n);
}
