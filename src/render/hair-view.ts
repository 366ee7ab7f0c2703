// The hair renderer: matte head, Kajiya-Kay strands as camera-facing ribbons, deep opacity
// shadow maps from a key light, and the editing overlays. One three.js mesh per cluster, each
// with its own strand texture, so an edit re-uploads only the clusters whose strands changed.
import * as THREE from 'three';
import type { HairView, Overlay } from './types.ts';
import type { Camera } from '../core/view/camera.ts';
import type { TriMesh } from '../core/surface/mesh.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import { DEFAULT_COLOUR } from '../core/hair/cluster.ts';
import { DEPTH_FRAG, HAIR_FRAG, HAIR_VERT, HEAD_FRAG, HEAD_VERT, OPACITY_FRAG } from './shaders.ts';
import { DeepOpacityMaps } from './shadow.ts';
import { emptyBounds, packStrands, usableStrands, type Bounds } from './strand-buffer.ts';
import { PinMarkers } from './pins.ts';
import { countUploads, type UploadCounter } from './upload-counter.ts';
import { clampDrawingBuffer } from './drawing-buffer.ts';

/** Most ribbon pieces per 2 cm control segment; fewer when the hair is small on screen. */
const MAX_SUB = 4;
/** Target on-screen length of one ribbon piece, px. */
const PIECE_PX = 8;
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

interface ClusterGpu {
  strands: ClusterStrands;
  /** Control points per strand and strands drawn (texture width and height). */
  P: number;
  rows: number;
  texture: THREE.DataTexture | null;
  geometry: THREE.InstancedBufferGeometry;
  colourMesh: THREE.Mesh;
  /** Depth-only pass before blended (level 3) hair, so each pixel blends only the nearest strand. */
  prepassMesh: THREE.Mesh;
  depthMesh: THREE.Mesh;
  opacityMesh: THREE.Mesh;
  materials: THREE.RawShaderMaterial[];
  colourMaterial: THREE.RawShaderMaterial;
  /** Per-cluster uniforms shared by the cluster's three materials. */
  points: { value: THREE.DataTexture | null };
  pointsPerStrand: { value: number };
  bounds: Bounds;
}

/** Index buffer of one strand's ribbon: `ends` pairs of vertices, two triangles between pairs. */
function ribbonGeometry(P: number): THREE.InstancedBufferGeometry {
  const geometry = new THREE.InstancedBufferGeometry();
  const ends = P >= 2 ? (P - 1) * MAX_SUB + 1 : 0;
  const idx: number[] = [];
  for (let e = 0; e + 1 < ends; e++) {
    const a = 2 * e;
    idx.push(a, a + 1, a + 2, a + 2, a + 1, a + 3);
  }
  geometry.setIndex(idx);
  // Shaders place everything; bounds are only for three's bookkeeping (culling is off).
  geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 1e6);
  return geometry;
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
  const shadows = new DeepOpacityMaps(undefined, floatBlend);

  const scene = new THREE.Scene();
  const depthScene = new THREE.Scene();
  const opacityScene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, 1, 1, 500);
  const lightDir = new THREE.Vector3(0, 1, 0);
  const eye = new THREE.Vector3();
  const headCentre = new THREE.Vector3(0, 6, 0);
  let size = { width: 1, height: 1 };

  const light = {
    uEye: { value: eye },
    uLightDir: { value: lightDir },
    uLightColour: { value: new THREE.Vector3(1.25, 1.2, 1.12) },
    uAmbient: { value: new THREE.Vector3(0.22, 0.23, 0.26) },
  };
  const hairShared = {
    ...shadows.uniforms,
    ...light,
    uHeadCentre: { value: headCentre },
    uViewport: { value: new THREE.Vector2(1, 1) },
    uWidth: { value: 0.04 },
    uMinPx: { value: samples > 1 ? 0.7 : 1 },
    uSub: { value: MAX_SUB },
    uOpacity: { value: 1 },
    uSpec: { value: new THREE.Vector4(-0.12, 90, 0.12, 24) },
    uSpecGain: { value: new THREE.Vector2(0.6, 0.5) },
  };
  const lightHairUniforms = {
    uViewport: { value: shadows.mapSize },
    uWidth: hairShared.uWidth,
    uMinPx: { value: 1 },
    uSub: hairShared.uSub,
  };
  const opacityCommon = {
    uDepthMap: shadows.uniforms.uDepthMap,
    uMapSize: { value: shadows.mapSize },
    uLayers: shadows.uniforms.uLayers,
    uDepthRange: shadows.uniforms.uDepthRange,
  };
  const additive = {
    blending: THREE.CustomBlending,
    blendEquation: THREE.AddEquation,
    blendSrc: THREE.OneFactor,
    blendDst: THREE.OneFactor,
    depthTest: false,
    depthWrite: false,
  } as const;
  const hairDepthMaterial = (own: Record<string, THREE.IUniform>): THREE.RawShaderMaterial =>
    new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: HAIR_VERT,
      fragmentShader: DEPTH_FRAG,
      side: THREE.DoubleSide,
      uniforms: { ...lightHairUniforms, ...own },
    });
  const hairOpacityUniforms = {
    ...lightHairUniforms,
    ...opacityCommon,
    uAlpha: { value: 0.5 },
    uDepthOffset: { value: 0 },
  };
  const hairOpacityMaterial = (own: Record<string, THREE.IUniform>): THREE.RawShaderMaterial =>
    new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: HAIR_VERT,
      fragmentShader: OPACITY_FRAG,
      side: THREE.DoubleSide,
      ...additive,
      uniforms: { ...hairOpacityUniforms, ...own },
    });

  // Head
  const headUniforms = {
    ...shadows.uniforms,
    ...light,
    uSkin: { value: new THREE.Vector3(0.72, 0.5, 0.4) },
    uShowScalp: { value: 0 },
    uFootCentre: { value: new THREE.Vector3() },
    uFootNormal: { value: new THREE.Vector3(0, 1, 0) },
    uFootRadius: { value: 0 },
  };
  const headMaterial = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: HEAD_VERT,
    fragmentShader: HEAD_FRAG,
    uniforms: headUniforms,
    side: THREE.DoubleSide,
  });
  const headDepthMaterial = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: HEAD_VERT,
    fragmentShader: DEPTH_FRAG,
    uniforms: {},
    side: THREE.DoubleSide,
  });
  // The head blocks the light entirely, counted half a cm under its surface so that hair lying on
  // it is not darkened by it.
  const headOpacityMaterial = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: HEAD_VERT,
    fragmentShader: OPACITY_FRAG,
    side: THREE.DoubleSide,
    ...additive,
    uniforms: { ...opacityCommon, uAlpha: { value: 6 }, uDepthOffset: { value: 0.5 } },
  });
  let head: { geometry: THREE.BufferGeometry; meshes: THREE.Mesh[]; bounds: Bounds } | null = null;

  const pins = new PinMarkers();
  scene.add(pins.mesh);

  const clusters = new Map<number, ClusterGpu>();
  let strandTotal = 0;
  let shadowDirty = true;
  let shadowsOn = true;
  let shadowUpdates = 0;
  let frames = 0;
  let drawCalls = 0;
  let hairOpacity = 1;
  let highlight = new Set<number>();
  const bounds = emptyBounds();

  function setHairBlend(opacity: number): void {
    const blended = opacity < 0.999;
    hairShared.uOpacity.value = blended ? Math.max(0, opacity) : 1;
    if (blended === hairOpacity < 0.999) {
      hairOpacity = opacity;
      return;
    }
    hairOpacity = opacity;
    for (const c of clusters.values()) {
      applyBlend(c.colourMaterial);
      c.prepassMesh.visible = c.colourMesh.visible && opacity < 0.999;
    }
  }
  function applyBlend(m: THREE.RawShaderMaterial): void {
    const blended = hairOpacity < 0.999;
    m.transparent = blended;
    m.depthWrite = !blended;
    m.blending = THREE.NormalBlending;
    m.needsUpdate = true;
  }

  function makeCluster(cs: ClusterStrands): ClusterGpu {
    const points = { value: null as THREE.DataTexture | null };
    const pointsPerStrand = { value: 2 };
    const own = { uPoints: points, uPointsPerStrand: pointsPerStrand };
    const colourMaterial = new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: HAIR_VERT,
      fragmentShader: HAIR_FRAG,
      side: THREE.DoubleSide,
      uniforms: {
        ...hairShared,
        ...own,
        uColour: { value: new THREE.Vector3(...DEFAULT_COLOUR) },
        uSeed: { value: (cs.clusterId * 40503) % 65536 },
        uHighlight: { value: 0 },
      },
    });
    applyBlend(colourMaterial);
    const depthMaterial = hairDepthMaterial(own);
    const opacityMaterial = hairOpacityMaterial(own);
    const prepassMaterial = new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: HAIR_VERT,
      fragmentShader: DEPTH_FRAG,
      side: THREE.DoubleSide,
      uniforms: { ...hairShared, ...own },
      colorWrite: false,
    });
    const geometry = ribbonGeometry(2);
    const mk = (m: THREE.Material, sc: THREE.Scene): THREE.Mesh => {
      const mesh = new THREE.Mesh(geometry, m);
      mesh.frustumCulled = false;
      mesh.matrixAutoUpdate = false;
      sc.add(mesh);
      return mesh;
    };
    const c: ClusterGpu = {
      strands: cs,
      P: 2,
      rows: 0,
      texture: null,
      geometry,
      colourMesh: mk(colourMaterial, scene),
      prepassMesh: mk(prepassMaterial, scene),
      depthMesh: mk(depthMaterial, depthScene),
      opacityMesh: mk(opacityMaterial, opacityScene),
      materials: [colourMaterial, prepassMaterial, depthMaterial, opacityMaterial],
      colourMaterial,
      points,
      pointsPerStrand,
      bounds: emptyBounds(),
    };
    updateCluster(c, cs);
    return c;
  }
  function dropCluster(c: ClusterGpu): void {
    for (const m of [c.colourMesh, c.prepassMesh, c.depthMesh, c.opacityMesh]) m.removeFromParent();
    c.geometry.dispose();
    c.texture?.dispose();
    for (const m of c.materials) m.dispose();
  }
  /** Puts a cluster's new strands on the GPU: refills its own texture when the size is unchanged. */
  function updateCluster(c: ClusterGpu, cs: ClusterStrands): void {
    const P = Math.max(0, Math.floor(cs.pointsPerStrand));
    const rows = P >= 2 && P <= maxTexture ? usableStrands(cs, maxTexture) : 0;
    c.strands = cs;
    c.rows = rows;
    if (P !== c.P) {
      c.geometry.dispose();
      c.geometry = ribbonGeometry(P);
      c.colourMesh.geometry = c.prepassMesh.geometry = c.depthMesh.geometry = c.opacityMesh.geometry = c.geometry;
      c.P = P;
    }
    c.pointsPerStrand.value = P;
    c.geometry.instanceCount = rows;
    c.geometry.setDrawRange(0, 6 * Math.max(0, P - 1) * hairShared.uSub.value);
    const visible = rows > 0;
    c.colourMesh.visible = c.depthMesh.visible = c.opacityMesh.visible = visible;
    c.prepassMesh.visible = visible && hairOpacity < 0.999;
    if (!visible) {
      c.bounds = emptyBounds();
      return;
    }
    let tex = c.texture;
    if (!tex || tex.image.width !== P || tex.image.height !== rows) {
      tex?.dispose();
      tex = new THREE.DataTexture(new Float32Array(P * rows * 4), P, rows, THREE.RGBAFormat, THREE.FloatType);
      tex.minFilter = THREE.NearestFilter;
      tex.magFilter = THREE.NearestFilter;
      tex.generateMipmaps = false;
      c.texture = tex;
      c.points.value = tex;
    }
    c.bounds = packStrands(cs, rows, tex.image.data as Float32Array);
    tex.needsUpdate = true;
    // Upload now rather than at the next draw, so the cost lands on the edit, not on a frame.
    renderer.initTexture(tex);
  }

  function recomputeBounds(): void {
    const mn = bounds.min,
      mx = bounds.max;
    mn[0] = mn[1] = mn[2] = Infinity;
    mx[0] = mx[1] = mx[2] = -Infinity;
    bounds.valid = false;
    const merge = (b: Bounds): void => {
      if (!b.valid) return;
      for (let i = 0; i < 3; i++) {
        mn[i] = Math.min(mn[i]!, b.min[i]!);
        mx[i] = Math.max(mx[i]!, b.max[i]!);
      }
      bounds.valid = true;
    };
    if (head) merge(head.bounds);
    for (const c of clusters.values()) merge(c.bounds);
  }

  function updateLight(): void {
    // Key light above, left and in front of the viewer: it turns with the camera so the side
    // being edited is always lit.
    const m = camera.matrixWorld.elements;
    const rx = m[0]!,
      ry = m[1]!,
      rz = m[2]!,
      ux = m[4]!,
      uy = m[5]!,
      uz = m[6]!,
      bx = m[8]!,
      by = m[9]!,
      bz = m[10]!;
    lightDir
      .set(-0.45 * rx + 0.75 * ux + 0.55 * bx, -0.45 * ry + 0.75 * uy + 0.55 * by, -0.45 * rz + 0.75 * uz + 0.55 * bz)
      .normalize();
  }

  const view: HairViewDebug = {
    renderer,
    setSurface(mesh: TriMesh): void {
      if (head) {
        for (const m of head.meshes) m.removeFromParent();
        head.geometry.dispose();
        head = null;
      }
      if (mesh.positions.length < 9 || mesh.indices.length < 3) {
        shadowDirty = true;
        recomputeBounds();
        return;
      }
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
      geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
      geometry.computeVertexNormals();
      const nv = mesh.positions.length / 3;
      const scalp = mesh.scalp && mesh.scalp.length === nv ? mesh.scalp : new Float32Array(nv);
      geometry.setAttribute('scalp', new THREE.BufferAttribute(scalp, 1));
      const hb = emptyBounds();
      const p = mesh.positions;
      for (let i = 0; i < p.length; i += 3) {
        const x = p[i]!,
          y = p[i + 1]!,
          z = p[i + 2]!;
        if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) continue;
        hb.valid = true;
        hb.min[0] = Math.min(hb.min[0], x);
        hb.min[1] = Math.min(hb.min[1], y);
        hb.min[2] = Math.min(hb.min[2], z);
        hb.max[0] = Math.max(hb.max[0], x);
        hb.max[1] = Math.max(hb.max[1], y);
        hb.max[2] = Math.max(hb.max[2], z);
      }
      if (hb.valid)
        headCentre.set(
          (hb.min[0] + hb.max[0]) / 2,
          (hb.min[1] + hb.max[1]) / 2 + 0.1 * (hb.max[1] - hb.min[1]),
          (hb.min[2] + hb.max[2]) / 2,
        );
      const mk = (m: THREE.Material, s: THREE.Scene, order: number): THREE.Mesh => {
        const mesh = new THREE.Mesh(geometry, m);
        mesh.frustumCulled = false;
        mesh.renderOrder = order;
        s.add(mesh);
        return mesh;
      };
      head = {
        geometry,
        bounds: hb,
        meshes: [
          mk(headMaterial, scene, -1),
          mk(headDepthMaterial, depthScene, -1),
          mk(headOpacityMaterial, opacityScene, -1),
        ],
      };
      recomputeBounds();
      shadowDirty = true;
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
      eye.copy(camera.position);
      const lx = lightDir.x,
        ly = lightDir.y,
        lz = lightDir.z;
      updateLight();
      // The shadow maps depend on the light only, which turns with the camera: a camera that was
      // set again unchanged (or only moved, zoomed or resized) keeps them.
      if (Math.abs(lightDir.x - lx) + Math.abs(lightDir.y - ly) + Math.abs(lightDir.z - lz) > 1e-7) shadowDirty = true;
    },

    setHair(style: Hairstyle, strands: ReadonlyMap<number, ClusterStrands>): void {
      let changed = false;
      for (const [id, c] of clusters) {
        if (!strands.has(id)) {
          dropCluster(c);
          clusters.delete(id);
          changed = true;
        }
      }
      for (const [id, cs] of strands) {
        const c = clusters.get(id);
        if (c && c.strands === cs) continue;
        changed = true;
        if (c) updateCluster(c, cs);
        else clusters.set(id, makeCluster(cs));
      }
      strandTotal = 0;
      for (const c of clusters.values()) {
        c.colourMaterial.uniforms.uColour!.value.set(DEFAULT_COLOUR[0], DEFAULT_COLOUR[1], DEFAULT_COLOUR[2]);
        strandTotal += c.rows;
      }
      for (const cl of style.clusters) {
        const c = clusters.get(cl.id);
        if (!c) continue;
        const col = cl.colour;
        c.colourMaterial.uniforms.uColour!.value.set(col[0], col[1], col[2]);
        const seedU = c.colourMaterial.uniforms.uSeed!;
        seedU.value = cl.seed % 65536;
      }
      applyHighlight();
      if (changed) {
        recomputeBounds();
        shadowDirty = true;
      }
    },

    setOverlay(o: Partial<Overlay>): void {
      if (o.hairOpacity !== undefined && Number.isFinite(o.hairOpacity))
        setHairBlend(Math.min(1, Math.max(0, o.hairOpacity)));
      if (o.highlightIds !== undefined) {
        highlight = new Set(o.highlightIds);
        applyHighlight();
      }
      if (o.pins !== undefined) pins.set(o.pins);
      if (o.showScalp !== undefined) headUniforms.uShowScalp.value = o.showScalp ? 1 : 0;
      if (o.footprint !== undefined) {
        const f = o.footprint;
        if (f && Number.isFinite(f.radius) && f.radius > 0) {
          headUniforms.uFootCentre.value.set(f.centre[0], f.centre[1], f.centre[2]);
          headUniforms.uFootNormal.value.set(f.normal[0], f.normal[1], f.normal[2]).normalize();
          headUniforms.uFootRadius.value = f.radius;
        } else headUniforms.uFootRadius.value = 0;
      }
    },

    resize(width: number, height: number, pixelRatio = 1): void {
      const b = clampDrawingBuffer(gl, width, height, pixelRatio);
      size = b;
      renderer.setSize(b.width, b.height, false);
      canvas.style.width = `${Math.max(1, Math.round(width))}px`;
      canvas.style.height = `${Math.max(1, Math.round(height))}px`;
      hairShared.uViewport.value.set(b.width, b.height);
    },

    render(): void {
      renderer.info.reset();
      chooseDetail();
      if (shadowDirty && shadowsOn) {
        shadows.fit(bounds, lightDir);
        shadows.render(renderer, depthScene, opacityScene);
        shadowDirty = false;
        shadowUpdates++;
      }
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
        clusters: clusters.size,
        strands: strandTotal,
        shadowUpdates,
        frames,
        width: size.width,
        height: size.height,
        samples,
      };
    },
    setShadows(on: boolean): void {
      shadowsOn = on;
      shadows.uniforms.uShadowOn.value = on ? 1 : 0;
      shadowDirty = true;
    },
    invalidateShadows(): void {
      shadowDirty = true;
    },
    setStrandWidth(cm: number, minPx?: number): void {
      if (Number.isFinite(cm) && cm > 0) hairShared.uWidth.value = cm;
      if (minPx !== undefined && Number.isFinite(minPx) && minPx > 0) hairShared.uMinPx.value = minPx;
      shadowDirty = true;
    },

    dispose(): void {
      for (const c of clusters.values()) dropCluster(c);
      clusters.clear();
      if (head) head.geometry.dispose();
      head = null;
      pins.dispose();
      shadows.dispose();
      for (const m of [headMaterial, headDepthMaterial, headOpacityMaterial]) m.dispose();
      renderer.dispose();
    },
  };

  /** Ribbon pieces per control segment from the on-screen size of a 2 cm segment at the hair. */
  function chooseDetail(): void {
    let dist = 60;
    if (bounds.valid) {
      const cx = (bounds.min[0] + bounds.max[0]) / 2,
        cy = (bounds.min[1] + bounds.max[1]) / 2,
        cz = (bounds.min[2] + bounds.max[2]) / 2;
      dist = Math.max(1, Math.hypot(cx - eye.x, cy - eye.y, cz - eye.z));
    }
    const focal = size.height / 2 / Math.tan((camera.fov * Math.PI) / 360);
    const sub = Math.min(MAX_SUB, Math.max(1, Math.ceil((2 * focal) / dist / PIECE_PX)));
    if (sub === hairShared.uSub.value) return;
    hairShared.uSub.value = sub;
    for (const c of clusters.values()) c.geometry.setDrawRange(0, 6 * Math.max(0, c.P - 1) * sub);
  }

  function applyHighlight(): void {
    for (const [id, c] of clusters) c.colourMaterial.uniforms.uHighlight!.value = highlight.has(id) ? 1 : 0;
  }

  view.resize(canvas.clientWidth || canvas.width || 300, canvas.clientHeight || canvas.height || 150);
  return view;
}
