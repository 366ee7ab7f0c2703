// Counts uploads on a WebGL context (bufferData, bufferSubData, and texImage2D/texSubImage2D
// with data), so tests can check that an edit uploads only the clusters it changed.
export interface UploadCounter {
  calls: number;
  bytes: number;
}

type Src = ArrayBufferView | ArrayBuffer | number | null;

function byteCount(src: Src, srcOffset?: number, length?: number): number {
  if (src === null) return 0;
  if (typeof src === 'number') return src;
  if (src instanceof ArrayBuffer) return src.byteLength;
  const per = 'BYTES_PER_ELEMENT' in src ? (src as unknown as { BYTES_PER_ELEMENT: number }).BYTES_PER_ELEMENT : 1;
  if (length !== undefined && length > 0) return length * per;
  return src.byteLength - (srcOffset ?? 0) * per;
}

export function countUploads(gl: WebGL2RenderingContext): UploadCounter {
  const counter: UploadCounter = { calls: 0, bytes: 0 };
  const bufferData = gl.bufferData.bind(gl) as (...a: unknown[]) => void;
  const bufferSubData = gl.bufferSubData.bind(gl) as (...a: unknown[]) => void;
  (gl as unknown as { bufferData: (...a: unknown[]) => void }).bufferData = (...a: unknown[]) => {
    counter.calls++;
    counter.bytes += byteCount(a[1] as Src, a[3] as number | undefined, a[4] as number | undefined);
    bufferData(...a);
  };
  (gl as unknown as { bufferSubData: (...a: unknown[]) => void }).bufferSubData = (...a: unknown[]) => {
    counter.calls++;
    counter.bytes += byteCount(a[2] as Src, a[3] as number | undefined, a[4] as number | undefined);
    bufferSubData(...a);
  };
  for (const name of ['texImage2D', 'texSubImage2D'] as const) {
    const orig = (gl[name] as (...a: unknown[]) => void).bind(gl);
    (gl as unknown as Record<string, (...a: unknown[]) => void>)[name] = (...a: unknown[]) => {
      // The pixel source is the last argument; allocations (null) and DOM images are not counted.
      const src = a[a.length - 1];
      if (ArrayBuffer.isView(src)) {
        counter.calls++;
        counter.bytes += src.byteLength;
      }
      orig(...a);
    };
  }
  return counter;
}
