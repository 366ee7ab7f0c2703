// The hair renderer: matte head (head.ts), Kajiya-Kay strands as camera-facing ribbons
// (strands.ts), deep opacity shadow maps from a key light (lighting.ts, shadow.ts) and the
// editing overlays (overlays.ts). This file wires them into one HairView.
import * as THREE from 'three';
import type { HairView, Overlay } from './types.ts';
import type { Camera } from '../core/view/camera.ts';
import type { TriMesh } from '../core/surface/mesh.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import { countUploads, type UploadCounter } from './upload-counter.ts';
import { clampDrawingBuffer } from './drawing-buffer.ts';
import { Lighting, mergeBounds } from './lighting.ts';
import { HeadLayer } from './head.ts';
import { StrandLayer } from './strands.ts';
import { Overlays } from './overlays.ts';
import { emptyBounds } from './strand-buffer.ts';
const BACKGROUND = new THREE.Color().setRGB(0.2, 0.21, 0.23, THREE.SRGBColorSpace);

export interface RenderStats {
  /** Buffer and texture uploads (calls that carry data) since the view was made. */
  readonly uploads: number;
  readonly uploadBytes: number;
  /** Draw calls of the last render() (shadow passes included when they ran). */
  readonly drawCalls: number;
  readonly clusters: number;
  readonly strands: number;
  /** Times the shadow maps were rendered. */
  readonly shadowUpdates: number;
  readonly frames: number;
  /** Drawing buffer size in device pixels after clamping. */
  readonly width: number;
  readonly height: number;
  /** MSAA samples of the drawing buffer: they give thin ribbons their anti-aliased coverage. */
  readonly samples: number;
}

/** HairView plus what tests and the benchmark need. */
export interface HairViewDebug extends HairView {
  stats(): RenderStats;
  /** Shadows on (default) or off, for tests and comparisons. */
  setShadows(on: boolean): void;
  /** Renders shadow maps on the next frame even if nothing changed (benchmark: editing cost). */
  invalidateShadows(): void;
  /** RGBA pixels of a fresh render, top row first. */
  readPixels(): { width: number; height: number; data: Uint8Array };
  /** Strand width in cm (default 0.04) and the narrowest ribbon in px (default 0.7 with MSAA, else 1). */
  setStrandWidth(cm: number, minPx?: number): void;
  readonly renderer: THREE.WebGLRenderer;
}

export function createHairView(canvas: HTMLCanvasElement): HairViewDebug {
  const renderer = new THREE.WebGLRenderer({
    canvas,
    antialias: true,
    alpha: false,
    powerPreference: 'high-performance',
  });
  renderer.autoClear = false;
  renderer.info.autoReset = false;
  renderer.setPixelRatio(1);
  renderer.setClearColor(BACKGROUND, 1);
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const counter: UploadCounter = countUploads(gl);
  const samples = gl.getParameter(gl.SAMPLES) as number;
  const maxTexture = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  const floatBlend =
    renderer.extensions.has('EXT_color_buffer_float') || renderer.extensions.has('EXT_color_buffer_half_float');

  const scene = new THREE.Scene();
  const depthScene = new THREE.Scene();
  const opacityScene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, 1, 1, 500);
  const lighting = new Lighting(floatBlend);
  const head = new HeadLayer(lighting, [scene, depthScene, opacityScene]);
  const hair = new StrandLayer(
    renderer,
    lighting,
    { colour: scene, depth: depthScene, opacity: opacityScene },
    head.centre,
    maxTexture,
    samples,
  );
  const overlays = new Overlays(scene, head, hair);
  const bounds = emptyBounds();
  let size = { width: 1, height: 1 };
  let frames = 0;
  let drawCalls = 0;

  function recomputeBounds(): void {
    Object.assign(bounds, emptyBounds());
    mergeBounds(bounds, head.bounds);
    mergeBounds(bounds, hair.bounds);
  }

  const view: HairViewDebug = {
    renderer,
    setSurface(mesh: TriMesh): void {
      head.set(mesh);
      recomputeBounds();
      lighting.dirty = true;
    },

    setCamera(cam: Camera): void {
      camera.fov = cam.fovY;
      camera.aspect = cam.width / Math.max(1, cam.height);
      camera.near = cam.near;
      camera.far = cam.far;
      camera.position.set(cam.eye[0], cam.eye[1], cam.eye[2]);
      camera.up.set(cam.up[0], cam.up[1], cam.up[2]);
      camera.lookAt(cam.target[0], cam.target[1], cam.target[2]);
      camera.updateProjectionMatrix();
      camera.updateMatrixWorld(true);
      lighting.follow(camera);
    },

    setHair(style: Hairstyle, strands: ReadonlyMap<number, ClusterStrands>): void {
      if (!hair.set(style, strands)) return;
      recomputeBounds();
      lighting.dirty = true;
    },

    setOverlay(o: Partial<Overlay>): void {
      overlays.set(o);
    },

    resize(width: number, height: number, pixelRatio = 1): void {
      const b = clampDrawingBuffer(gl, width, height, pixelRatio);
      size = b;
      renderer.setSize(b.width, b.height, false);
      canvas.style.width = `${Math.max(1, Math.round(width))}px`;
      canvas.style.height = `${Math.max(1, Math.round(height))}px`;
      hair.setViewport(b.width, b.height);
    },

    render(): void {
      renderer.info.reset();
      hair.chooseDetail(lighting.eye, camera.fov, size.height);
      lighting.update(renderer, bounds, depthScene, opacityScene);
      renderer.setRenderTarget(null);
      renderer.clear(true, true, false);
      renderer.render(scene, camera);
      drawCalls = renderer.info.render.calls;
      frames++;
    },

    async toPNG(): Promise<Blob> {
      const { width, height, data } = view.readPixels();
      const c2 = document.createElement('canvas');
      c2.width = width;
      c2.height = height;
      const ctx = c2.getContext('2d')!;
      const img = ctx.createImageData(width, height);
      img.data.set(data);
      ctx.putImageData(img, 0, 0);
      return await new Promise<Blob>((resolve, reject) =>
        c2.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png'),
      );
    },

    readPixels() {
      view.render();
      const { width, height } = size;
      const raw = new Uint8Array(width * height * 4);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
      const data = new Uint8Array(raw.length);
      const row = width * 4;
      for (let y = 0; y < height; y++) data.set(raw.subarray((height - 1 - y) * row, (height - y) * row), y * row);
      return { width, height, data };
    },

    stats(): RenderStats {
      return {
        uploads: counter.calls,
        uploadBytes: counter.bytes,
        drawCalls,
        clusters: hair.size,
        strands: hair.strandTotal,
        shadowUpdates: lighting.updates,
        frames,
        width: size.width,
        height: size.height,
        samples,
      };
    },
    setShadows(on: boolean): void {
      lighting.setShadows(on);
    },
    invalidateShadows(): void {
      lighting.dirty = true;
    },
    setStrandWidth(cm: number, minPx?: number): void {
      hair.setWidth(cm, minPx);
      lighting.dirty = true;
    },

    dispose(): void {
      hair.dispose();
      head.dispose();
      overlays.dispose();
      lighting.dispose();
      renderer.dispose();
    },
  };

  view.resize(canvas.clientWidth || canvas.width || 300, canvas.clientHeight || canvas.height || 150);
  return view;
}
