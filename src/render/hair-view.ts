// The hair renderer: matte head (head.ts), strands as camera-facing ribbons (strands.ts) shaded
// Kajiya-Kay plus Marschner and blended order-independently (oit.ts), key, fill and rim lights
// with deep opacity shadow maps (lighting.ts, shadow.ts), the editing overlays (overlays.ts)
// and clean pictures for export (picture.ts). This file wires them into one HairView.
import * as THREE from 'three';
import type { HairView, Overlay } from './types.ts';
import type { Camera } from '../core/view/camera.ts';
import type { TriMesh } from '../core/surface/mesh.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { HairStrands } from '../core/strands/hair-strands.ts';
import { countUploads, type UploadCounter } from './upload-counter.ts';
import { clampDrawingBuffer } from './drawing-buffer.ts';
import { Lighting, mergeBounds } from './lighting.ts';
import { HeadLayer } from './head.ts';
import { StrandLayer } from './strands.ts';
import { Overlays } from './overlays.ts';
import { emptyBounds } from './strand-buffer.ts';
import { OitPass } from './oit.ts';
import { FramePresenter } from './present.ts';
import { encodePng, pictureSize, renderTiled, sheetCameras, type TileRenderer } from './picture.ts';
import type { PictureOptions } from './types.ts';
import type { Vec3 } from '../core/math/vec3.ts';

/** Share of the strands drawn while a stroke is drawn or the view turns. */
export const MOVING_FRACTION = 0.25;
const BACKGROUND = new THREE.Color().setRGB(0.2, 0.21, 0.23, THREE.SRGBColorSpace);
// The same grey for a target of our own (the frame shown later, a picture's tile): three.js
// encodes the clear colour for the canvas only, while a target's pixels are copied or saved as
// they are, so the encoded values go in as they stand (else the background comes out near black).
const BACKGROUND_ENCODED = new THREE.Color().setRGB(0.2, 0.21, 0.23, THREE.LinearSRGBColorSpace);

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
  /** Weighted blended OIT (the default where float targets blend) or opaque MSAA ribbons. */
  setTransparency(mode: 'oit' | 'msaa'): void;
  /** Key light fixed in the world (towards the light), or null to follow the camera again. */
  setKeyLight(dir: readonly [number, number, number] | null): void;
  /** Gains of the Marschner lobes R, TT and TRT (defaults 0.75, 1.2, 1). */
  setLobes(r: number, tt: number, trt: number): void;
  /** The lights as the shaders have them for the current camera (another renderer can match them). */
  lights(): LightRig;
  /**
   * RGBA of a clean frame (no overlays, full detail) drawn apart from the canvas, top row first,
   * straight alpha. `hairOnly`: the head is a holdout (it hides the hair behind it but is not drawn)
   * on a transparent background, so alpha is where hair covers the picture.
   */
  readFrame(options?: { hairOnly?: boolean }): { width: number; height: number; data: Uint8Array };
  /**
   * Draws a frame without making the caller wait for the GPU: it is drawn apart and shown on
   * the canvas when the GPU has finished it, then `shown` runs. While one is on its way
   * (`busy`) nothing is drawn and false comes back; ask again from `shown`.
   */
  renderSoon(shown: () => void): boolean;
  readonly busy: boolean;
  /** The transparency mode in use and the fraction of strands drawn. */
  readonly mode: { transparency: 'oit' | 'msaa'; fraction: number };
  readonly renderer: THREE.WebGLRenderer;
}

/** Key, fill and rim: unit vectors towards each light (world), linear RGB strengths, the ambient. */
export interface LightRig {
  readonly key: Vec3;
  readonly fill: Vec3;
  readonly rim: Vec3;
  readonly keyColour: Vec3;
  readonly fillColour: Vec3;
  readonly rimColour: Vec3;
  readonly ambient: Vec3;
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

  // The head, the hair and the pins are drawn in that order, each from its own scene; the
  // light's depth and opacity passes and the view's occluder (head depth) have theirs.
  const headScene = new THREE.Scene();
  const hairScene = new THREE.Scene();
  const overlayScene = new THREE.Scene();
  const depthScene = new THREE.Scene();
  const opacityScene = new THREE.Scene();
  const occluderScene = new THREE.Scene();
  const revealScene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, 1, 1, 500);
  const lookTarget = new THREE.Vector3();
  const lighting = new Lighting(floatBlend);
  const head = new HeadLayer(lighting, [headScene, depthScene, opacityScene, occluderScene]);
  const hair = new StrandLayer(
    renderer,
    lighting,
    { colour: hairScene, reveal: revealScene, depth: depthScene, opacity: opacityScene },
    head.centre,
    maxTexture,
    samples,
  );
  const overlays = new Overlays(overlayScene, head, hair);
  const oit = new OitPass();
  const presenter = new FramePresenter(renderer, gl, samples);
  const msaaMinPx = samples > 1 ? 0.7 : 1;
  let transparency: 'oit' | 'msaa' = floatBlend ? 'oit' : 'msaa';
  hair.setTransparency(transparency, msaaMinPx);
  let fraction = 1;
  let moving = false;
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
      lookTarget.set(cam.target[0], cam.target[1], cam.target[2]);
      camera.updateProjectionMatrix();
      camera.updateMatrixWorld(true);
      lighting.follow(camera);
    },

    setHair(style: Hairstyle, strands: HairStrands): void {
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
      setFraction(moving ? MOVING_FRACTION : 1);
      draw(null, camera, size.width, size.height, false, false);
      presenter.supersede();
      drawCalls = renderer.info.render.calls;
      frames++;
    },

    renderSoon(shown: () => void): boolean {
      if (presenter.busy) return false;
      renderer.info.reset();
      setFraction(moving ? MOVING_FRACTION : 1);
      draw(presenter.begin(size.width, size.height), camera, size.width, size.height, false, false);
      drawCalls = renderer.info.render.calls;
      frames++;
      presenter.end(shown);
      return true;
    },

    get busy() {
      return presenter.busy;
    },

    async picture(options: PictureOptions = {}): Promise<Blob> {
      const aspect = size.width / Math.max(1, size.height);
      const sheet = options.sheet === true;
      const longest = options.size ?? Math.max(size.width, size.height);
      const full = pictureSize(longest, aspect);
      const cell = sheet ? pictureSize(Math.max(16, Math.floor(longest / 2)), aspect) : full;
      const c2 = document.createElement('canvas');
      c2.width = sheet ? 2 * cell.width : cell.width;
      c2.height = sheet ? 2 * cell.height : cell.height;
      const ctx = c2.getContext('2d')!;
      const cams = sheet ? sheetCameras(camera, lookTarget) : [camera.clone()];
      const clean = overlays.clean();
      const was = fraction;
      setFraction(1);
      const tile: TileRenderer = (target, cam, fw, fh) =>
        draw(target, cam, fw, fh, true, options.transparent === true, target.width, target.height);
      try {
        cams.forEach((cam, i) => {
          cam.aspect = cell.width / cell.height;
          lighting.follow(cam);
          renderTiled(renderer, tile, cam, cell.width, cell.height, ctx, (i % 2) * cell.width, (i >> 1) * cell.height);
        });
      } finally {
        clean.restore();
        lighting.follow(camera);
        setFraction(was);
        renderer.setRenderTarget(null);
      }
      return await encodePng(c2);
    },

    setMoving(on: boolean): void {
      moving = on;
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
      return await encodePng(c2);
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
    setTransparency(mode: 'oit' | 'msaa'): void {
      transparency = mode === 'oit' && floatBlend ? 'oit' : 'msaa';
      hair.setTransparency(transparency, msaaMinPx);
    },
    setKeyLight(dir): void {
      lighting.keyOverride = dir ? new THREE.Vector3(dir[0], dir[1], dir[2]) : null;
      lighting.follow(camera);
      lighting.dirty = true;
    },
    setLobes(r: number, tt: number, trt: number): void {
      hair.shared.uLobes.value.set(r, tt, trt);
    },
    lights(): LightRig {
      const u = lighting.uniforms;
      const v = (x: THREE.Vector3): Vec3 => [x.x, x.y, x.z];
      return {
        key: v(u.uLightDir.value),
        fill: v(u.uFillDir.value),
        rim: v(u.uRimDir.value),
        keyColour: v(u.uLightColour.value),
        fillColour: v(u.uFillColour.value),
        rimColour: v(u.uRimColour.value),
        ambient: v(u.uAmbient.value),
      };
    },
    readFrame(options = {}) {
      const { width, height } = size;
      const target = new THREE.WebGLRenderTarget(width, height, { samples: 4 });
      const clean = overlays.clean();
      const was = fraction;
      setFraction(1);
      const raw = new Uint8Array(width * height * 4);
      try {
        draw(target, camera, width, height, true, options.hairOnly === true, width, height, options.hairOnly === true);
        renderer.readRenderTargetPixels(target, 0, 0, width, height, raw);
      } finally {
        clean.restore();
        setFraction(was);
        renderer.setRenderTarget(null);
        target.dispose();
      }
      // rows bottom up, colour premultiplied by alpha (the blend): flipped and made straight
      const data = new Uint8Array(raw.length);
      for (let y = 0; y < height; y++) {
        const src = (height - 1 - y) * width * 4;
        for (let i = 0; i < width * 4; i += 4) {
          const a = raw[src + i + 3]!;
          const k = a > 0 && a < 255 ? 255 / a : 1;
          const o = y * width * 4 + i;
          for (let c = 0; c < 3; c++) data[o + c] = Math.min(255, Math.round(raw[src + i + c]! * k));
          data[o + 3] = a;
        }
      }
      return { width, height, data };
    },
    get mode() {
      return { transparency, fraction };
    },

    dispose(): void {
      hair.dispose();
      head.dispose();
      overlays.dispose();
      lighting.dispose();
      oit.dispose();
      presenter.dispose();
      renderer.dispose();
    },
  };

  // The shadow maps are not redrawn for a change of detail: while moving they are kept as they
  // are (see draw), and the thinned hair casts about the shadow the full hair does.
  function setFraction(f: number): void {
    if (f === fraction) return;
    fraction = f;
    hair.setFraction(f);
  }

  /**
   * One frame into `target` (null: the canvas) through `cam`, whose full picture is
   * fullWidth x fullHeight px (a tile's camera has a view offset); `clean` leaves out the
   * overlays' pins, `transparent` clears to alpha 0, `holdout` draws the head into depth only.
   */
  function draw(
    target: THREE.WebGLRenderTarget | null,
    cam: THREE.PerspectiveCamera,
    fullWidth: number,
    fullHeight: number,
    clean: boolean,
    transparent: boolean,
    width = fullWidth,
    height = fullHeight,
    holdout = false,
  ): void {
    hair.chooseDetail(lighting.eye, cam.fov, fullHeight);
    // While a stroke is drawn or the view turns the last maps serve (they follow once idle);
    // maps first drawn from thinned hair are drawn again from the full hair.
    if (!(moving && fraction < 1 && lighting.updates > 0)) {
      const before = lighting.updates;
      lighting.update(renderer, bounds, depthScene, opacityScene);
      if (fraction < 1 && lighting.updates > before) lighting.dirty = true;
    }
    hair.setViewport(width, height);
    hair.shared.uNearCm.value = nearestHair(cam.position);
    renderer.setRenderTarget(target);
    renderer.setClearColor(target ? BACKGROUND_ENCODED : BACKGROUND, transparent ? 0 : 1);
    renderer.clear(true, true, false);
    renderer.render(holdout ? occluderScene : headScene, cam);
    if (hair.oit) oit.render(renderer, target, width, height, occluderScene, revealScene, hairScene, cam);
    else renderer.render(hairScene, cam);
    if (!clean) renderer.render(overlayScene, cam);
    renderer.setClearColor(BACKGROUND, 1);
    if (target) hair.setViewport(size.width, size.height);
  }

  /** Distance from `eye` to the hair's bounding box (0 inside): the OIT weights start there. */
  function nearestHair(eye: THREE.Vector3): number {
    const b = hair.bounds;
    if (!b.valid) return 0;
    const dx = Math.max(b.min[0] - eye.x, 0, eye.x - b.max[0]),
      dy = Math.max(b.min[1] - eye.y, 0, eye.y - b.max[1]),
      dz = Math.max(b.min[2] - eye.z, 0, eye.z - b.max[2]);
    return Math.hypot(dx, dy, dz);
  }

  view.resize(canvas.clientWidth || canvas.width || 300, canvas.clientHeight || canvas.height || 150);
  return view;
}
