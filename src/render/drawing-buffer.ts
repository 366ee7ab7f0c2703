// The drawing buffer never exceeds what the GPU can allocate: each side is clamped to the
// smallest of MAX_VIEWPORT_DIMS, MAX_RENDERBUFFER_SIZE and MAX_TEXTURE_SIZE, and the area to
// MAX_PIXELS (a 4K frame), keeping the aspect ratio. The canvas keeps its CSS size and the
// browser scales the image.
export const MAX_PIXELS = 3840 * 2160;

export function clampDrawingBuffer(
  gl: WebGL2RenderingContext | null,
  width: number,
  height: number,
  pixelRatio = 1,
): { width: number; height: number } {
  const pr = Number.isFinite(pixelRatio) && pixelRatio > 0 ? pixelRatio : 1;
  let w = Number.isFinite(width) ? Math.max(1, Math.round(width * pr)) : 1;
  let h = Number.isFinite(height) ? Math.max(1, Math.round(height * pr)) : 1;
  let maxSide = 4096;
  if (gl) {
    const vp = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
    maxSide = Math.min(
      vp[0]!,
      vp[1]!,
      gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number,
      gl.getParameter(gl.MAX_TEXTURE_SIZE) as number,
    );
  }
  const s = Math.min(1, maxSide / w, maxSide / h, Math.sqrt(MAX_PIXELS / (w * h)));
  if (s < 1) {
    w = Math.max(1, Math.floor(w * s));
    h = Math.max(1, Math.floor(h * s));
  }
  return { width: w, height: h };
}
