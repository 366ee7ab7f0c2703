// The hair: one three.js mesh per cluster (and per fill group) in each pass (colour, depth
// prepass, light depth, light opacity), all sharing the item's own strand texture, so an edit
// re-uploads only the items whose strands changed. A fill group larger than the GPU's largest
// texture is drawn in pieces: every strand the files hold is drawn.
import * as THREE from 'three';
import { STRAND_WIDTH } from '../core/hair/strand-width.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import type { HairStrands } from '../core/strands/hair-strands.ts';
import { DEFAULT_COLOUR } from '../core/hair/cluster.ts';
import { DEPTH_FRAG, HAIR_FRAG, HAIR_PREPASS_FRAG, HAIR_VERT, OPACITY_FRAG } from './shaders.ts';
import { emptyBounds, packStrands, usableStrands, type Bounds } from './strand-buffer.ts';
import { ADDITIVE, mergeBounds, opacityCommon, type Lighting } from './lighting.ts';

/** Most ribbon pieces per 2 cm control segment; fewer when the hair is small on screen. */
export const MAX_SUB = 4;
/**
 * Depth of hair the OIT pass blends behind the nearest strand of the prepass, cm: deep enough that
 * a stray strand in front of a lock does not hide the lock (its pixels would show the background).
 */
const OIT_DEPTH_CM = 0.8;
/** Target on-screen length of one ribbon piece, px. */
const PIECE_PX = 8;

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
  revealMesh: THREE.Mesh;
  depthMesh: THREE.Mesh;
  opacityMesh: THREE.Mesh;
  materials: THREE.RawShaderMaterial[];
  colourMaterial: THREE.RawShaderMaterial;
  /** Per-cluster uniforms shared by the cluster's materials. */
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

export interface StrandScenes {
  colour: THREE.Scene;
  /** OIT's coverage pass: every strand's alpha, depth-tested against the head alone. */
  reveal: THREE.Scene;
  depth: THREE.Scene;
  opacity: THREE.Scene;
}

export class StrandLayer {
  /** Uniforms of the colour and prepass materials shared by every cluster. */
  readonly shared;
  readonly bounds = emptyBounds();
  strandTotal = 0;
  /** Drawn items: `c<id>` a cluster's strands, `f<group>:<piece>` a piece of a fill group's. */
  private readonly clusters = new Map<string, ClusterGpu>();
  /** The pieces of each fill group (the same objects while the group is, so they are not re-uploaded). */
  private readonly pieces = new WeakMap<ClusterStrands, readonly ClusterStrands[]>();
  private readonly lightUniforms;
  private readonly opacityUniforms;
  private opacity = 1;
  private highlight = new Set<number>();
  /** Weighted blended transparency (when the GPU can blend float targets) or opaque MSAA ribbons. */
  private transparency: 'oit' | 'msaa' = 'msaa';
  private width: number = STRAND_WIDTH.rootCm;
  /** How far behind the front hair the OIT pass still blends, cm. */
  private readonly push = { value: 0 };
  private fraction = 1;

  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    lighting: Lighting,
    private readonly scenes: StrandScenes,
    headCentre: THREE.Vector3,
    private readonly maxTexture: number,
    samples: number,
  ) {
    this.shared = {
      ...lighting.shadows.uniforms,
      ...lighting.uniforms,
      uHeadCentre: { value: headCentre },
      uViewport: { value: new THREE.Vector2(1, 1) },
      uWidth: { value: STRAND_WIDTH.rootCm as number },
      uMinPx: { value: samples > 1 ? 0.7 : 1 },
      uSub: { value: MAX_SUB },
      uOpacity: { value: 1 },
      uLobes: { value: new THREE.Vector3(0.75, 1.2, 1.0) },
      uAoKappa: { value: 0.3 },
      uHairGain: { value: 1.3 },
      uNearCm: { value: 0 },
      uPushCm: { value: 0 },
      uAaPx: { value: 0 },
    };
    this.lightUniforms = {
      uViewport: { value: lighting.shadows.mapSize },
      uWidth: this.shared.uWidth,
      uMinPx: { value: 1 },
      uSub: this.shared.uSub,
      uPushCm: { value: 0 },
      uAaPx: { value: 0 },
    };
    this.opacityUniforms = {
      ...this.lightUniforms,
      ...opacityCommon(lighting.shadows),
      // A strand passes most of the light: lower than its visible alpha, as in Yuksel and Keyser.
      uAlpha: { value: 0.4 },
      uDepthOffset: { value: 0 },
    };
  }

  /** A fill group in pieces of at most the texture's height in strands. */
  private piecesOf(g: ClusterStrands): readonly ClusterStrands[] {
    let out = this.pieces.get(g);
    if (out) return out;
    const rows = this.maxTexture;
    const list: ClusterStrands[] = [];
    const P = g.pointsPerStrand;
    for (let at = 0; at < g.strandCount; at += rows) {
      const n = Math.min(rows, g.strandCount - at);
      list.push({ ...g, strandCount: n, positions: g.positions.subarray(at * P * 3, (at + n) * P * 3) });
    }
    out = list;
    this.pieces.set(g, out);
    return out;
  }

  /**
   * Shows these strands: only items whose strands object changed are re-uploaded. Fill groups take
   * the colour and seed of the cluster they are nearest to.
   */
  set(style: Hairstyle, hair: HairStrands): boolean {
    const strands = new Map<string, ClusterStrands>();
    const look = new Map<string, { colour: readonly number[]; seed: number }>();
    const byId = new Map(style.clusters.map((c) => [c.id, c]));
    for (const [id, cs] of hair.clusters) strands.set(`c${id}`, cs);
    for (const c of style.clusters) look.set(`c${c.id}`, c);
    for (const [gid, g] of hair.fill) {
      // (fill shown while a build runs may have lost its cluster since)
      const src = byId.get(g.sourceId);
      if (!src) continue;
      this.piecesOf(g).forEach((piece, k) => {
        strands.set(`f${gid}:${k}`, piece);
        look.set(`f${gid}:${k}`, src);
      });
    }
    let changed = false;
    for (const [id, c] of this.clusters) {
      if (!strands.has(id)) {
        this.drop(c);
        this.clusters.delete(id);
        changed = true;
      }
    }
    for (const [id, cs] of strands) {
      const c = this.clusters.get(id);
      if (c && c.strands === cs) continue;
      changed = true;
      if (c) this.update(c, cs);
      else this.clusters.set(id, this.make(cs));
    }
    this.strandTotal = 0;
    for (const c of this.clusters.values()) {
      c.colourMaterial.uniforms.uColour!.value.set(DEFAULT_COLOUR[0], DEFAULT_COLOUR[1], DEFAULT_COLOUR[2]);
      this.strandTotal += c.rows;
    }
    for (const [key, cl] of look) {
      const c = this.clusters.get(key);
      if (!c) continue;
      const col = cl.colour;
      c.colourMaterial.uniforms.uColour!.value.set(col[0]!, col[1]!, col[2]!);
      c.colourMaterial.uniforms.uSeed!.value = cl.seed % 65536;
    }
    this.applyHighlight();
    if (changed) this.recomputeBounds();
    return changed;
  }

  /** Level 3 draws the hair semi-transparent over a depth prepass; 1 is opaque. */
  setOpacity(opacity: number): void {
    const blended = opacity < 0.999;
    this.shared.uOpacity.value = blended ? Math.max(0, opacity) : 1;
    const was = this.opacity < 0.999;
    this.opacity = opacity;
    if (blended !== was) this.applyBlendAll();
  }

  /**
   * Order-independent transparency or opaque MSAA. Level 3's see-through hair always takes the
   * MSAA path with its prepass: many blended layers of faint hair would hide the scalp again.
   */
  setTransparency(mode: 'oit' | 'msaa', msaaMinPx: number): void {
    if (mode === this.transparency) return;
    this.transparency = mode;
    this.shared.uMinPx.value = mode === 'oit' ? 1 : msaaMinPx;
    this.applyBlendAll();
  }

  /** True when this frame's hair goes to the OIT targets. */
  get oit(): boolean {
    return this.transparency === 'oit' && this.opacity >= 0.999;
  }

  /**
   * Level of detail: draws the first `fraction` of every cluster's strands (their roots are
   * spread at random over the footprint, so any prefix is an even thinning), each widened by
   * 1 / fraction so the hair covers as much of the picture.
   */
  setFraction(fraction: number): void {
    const f = Math.min(1, Math.max(0.01, Number.isFinite(fraction) ? fraction : 1));
    if (f === this.fraction) return;
    this.fraction = f;
    this.shared.uWidth.value = this.width / f;
    for (const c of this.clusters.values()) c.geometry.instanceCount = this.drawn(c.rows);
  }

  /** Strands drawn of a cluster's `rows`. */
  private drawn(rows: number): number {
    return rows > 0 ? Math.max(1, Math.ceil(rows * this.fraction)) : 0;
  }

  private applyBlendAll(): void {
    this.push.value = this.oit ? OIT_DEPTH_CM : 0;
    this.shared.uAaPx.value = this.oit ? 1 : 0;
    for (const c of this.clusters.values()) {
      this.applyBlend(c.colourMaterial);
      this.applyBlend(c.materials[1]!, true);
      this.applyBlend(c.materials[4]!);
      c.prepassMesh.visible = this.prepassShown(c.colourMesh.visible);
      c.revealMesh.visible = c.colourMesh.visible;
    }
  }

  /** The prepass runs for OIT and for level 3's blended hair. */
  private prepassShown(visible: boolean): boolean {
    return visible && (this.oit || this.opacity < 0.999);
  }

  setHighlight(ids: readonly number[]): void {
    this.highlight = new Set(ids);
    this.applyHighlight();
  }

  setViewport(width: number, height: number): void {
    this.shared.uViewport.value.set(width, height);
  }

  setWidth(cm: number, minPx?: number): void {
    if (Number.isFinite(cm) && cm > 0) this.width = cm;
    this.shared.uWidth.value = this.width / this.fraction;
    if (minPx !== undefined && Number.isFinite(minPx) && minPx > 0) this.shared.uMinPx.value = minPx;
  }

  /** Ribbon pieces per control segment from the on-screen size of a 2 cm segment at the hair. */
  chooseDetail(eye: THREE.Vector3, fovDeg: number, heightPx: number): void {
    const b = this.bounds;
    let dist = 60;
    if (b.valid) {
      const cx = (b.min[0] + b.max[0]) / 2,
        cy = (b.min[1] + b.max[1]) / 2,
        cz = (b.min[2] + b.max[2]) / 2;
      dist = Math.max(1, Math.hypot(cx - eye.x, cy - eye.y, cz - eye.z));
    }
    const focal = heightPx / 2 / Math.tan((fovDeg * Math.PI) / 360);
    const sub = Math.min(MAX_SUB, Math.max(1, Math.ceil((2 * focal) / dist / PIECE_PX)));
    if (sub === this.shared.uSub.value) return;
    this.shared.uSub.value = sub;
    for (const c of this.clusters.values()) c.geometry.setDrawRange(0, 6 * Math.max(0, c.P - 1) * sub);
  }

  get size(): number {
    return this.clusters.size;
  }

  /** Bounds of all the hair. */
  recomputeBounds(): void {
    const b = this.bounds;
    b.min[0] = b.min[1] = b.min[2] = Infinity;
    b.max[0] = b.max[1] = b.max[2] = -Infinity;
    b.valid = false;
    for (const c of this.clusters.values()) mergeBounds(b, c.bounds);
  }

  dispose(): void {
    for (const c of this.clusters.values()) this.drop(c);
    this.clusters.clear();
  }

  private applyHighlight(): void {
    for (const [key, c] of this.clusters)
      c.colourMaterial.uniforms.uHighlight!.value = key[0] === 'c' && this.highlight.has(Number(key.slice(1))) ? 1 : 0;
  }

  private applyBlend(m: THREE.RawShaderMaterial, prepass = false): void {
    if (prepass) {
      m.defines = this.oit ? { OIT: '' } : {};
      m.needsUpdate = true;
      return;
    }
    if (this.oit) {
      const reveal = m.userData.reveal === true;
      // accum.rgb adds colour x weight, accum.a keeps the product of (1 - alpha); the second
      // target adds the weights in its red channel. One blend state serves both targets.
      m.defines = reveal ? { OIT: '', REVEAL: '' } : { OIT: '' };
      m.transparent = true;
      m.depthWrite = false;
      m.blending = THREE.CustomBlending;
      m.blendEquation = m.blendEquationAlpha = THREE.AddEquation;
      m.blendSrc = THREE.OneFactor;
      m.blendDst = THREE.OneFactor;
      m.blendSrcAlpha = THREE.ZeroFactor;
      m.blendDstAlpha = THREE.OneMinusSrcAlphaFactor;
    } else {
      const blended = this.opacity < 0.999;
      m.defines = {};
      m.transparent = blended;
      m.depthWrite = !blended;
      m.blending = THREE.NormalBlending;
    }
    m.needsUpdate = true;
  }

  private make(cs: ClusterStrands): ClusterGpu {
    const points = { value: null as THREE.DataTexture | null };
    const pointsPerStrand = { value: 2 };
    const own = { uPoints: points, uPointsPerStrand: pointsPerStrand };
    const raw = (p: THREE.ShaderMaterialParameters): THREE.RawShaderMaterial =>
      new THREE.RawShaderMaterial({ glslVersion: THREE.GLSL3, vertexShader: HAIR_VERT, side: THREE.DoubleSide, ...p });
    const colourMaterial = raw({
      fragmentShader: HAIR_FRAG,
      uniforms: {
        ...this.shared,
        ...own,
        uColour: { value: new THREE.Vector3(...DEFAULT_COLOUR) },
        uSeed: { value: (cs.clusterId * 40503) % 65536 },
        uHighlight: { value: 0 },
      },
    });
    this.applyBlend(colourMaterial);
    const prepassMaterial = raw({
      fragmentShader: HAIR_PREPASS_FRAG,
      uniforms: { ...this.shared, ...own, uPushCm: this.push },
      colorWrite: false,
    });
    this.applyBlend(prepassMaterial, true);
    const revealMaterial = raw({ fragmentShader: HAIR_FRAG, uniforms: colourMaterial.uniforms });
    revealMaterial.userData.reveal = true;
    this.applyBlend(revealMaterial);
    const depthMaterial = raw({ fragmentShader: DEPTH_FRAG, uniforms: { ...this.lightUniforms, ...own } });
    const opacityMaterial = raw({
      fragmentShader: OPACITY_FRAG,
      ...ADDITIVE,
      uniforms: { ...this.opacityUniforms, ...own },
    });
    const geometry = ribbonGeometry(2);
    const mk = (m: THREE.Material, sc: THREE.Scene): THREE.Mesh => {
      const mesh = new THREE.Mesh(geometry, m);
      mesh.frustumCulled = false;
      mesh.matrixAutoUpdate = false;
      sc.add(mesh);
      return mesh;
    };
    const { colour, reveal, depth, opacity } = this.scenes;
    const c: ClusterGpu = {
      strands: cs,
      P: 2,
      rows: 0,
      texture: null,
      geometry,
      colourMesh: mk(colourMaterial, colour),
      prepassMesh: mk(prepassMaterial, colour),
      revealMesh: mk(revealMaterial, reveal),
      depthMesh: mk(depthMaterial, depth),
      opacityMesh: mk(opacityMaterial, opacity),
      materials: [colourMaterial, prepassMaterial, depthMaterial, opacityMaterial, revealMaterial],
      colourMaterial,
      points,
      pointsPerStrand,
      bounds: emptyBounds(),
    };
    this.update(c, cs);
    return c;
  }

  private drop(c: ClusterGpu): void {
    for (const m of [c.colourMesh, c.prepassMesh, c.revealMesh, c.depthMesh, c.opacityMesh]) m.removeFromParent();
    c.geometry.dispose();
    c.texture?.dispose();
    for (const m of c.materials) m.dispose();
  }

  /** Puts a cluster's new strands on the GPU: refills its own texture when the size is unchanged. */
  private update(c: ClusterGpu, cs: ClusterStrands): void {
    const P = Math.max(0, Math.floor(cs.pointsPerStrand));
    const rows = P >= 2 && P <= this.maxTexture ? usableStrands(cs, this.maxTexture) : 0;
    c.strands = cs;
    c.rows = rows;
    if (P !== c.P) {
      c.geometry.dispose();
      c.geometry = ribbonGeometry(P);
      c.colourMesh.geometry =
        c.prepassMesh.geometry =
        c.revealMesh.geometry =
        c.depthMesh.geometry =
        c.opacityMesh.geometry =
          c.geometry;
      c.P = P;
    }
    c.pointsPerStrand.value = P;
    c.geometry.instanceCount = this.drawn(rows);
    c.geometry.setDrawRange(0, 6 * Math.max(0, P - 1) * this.shared.uSub.value);
    const visible = rows > 0;
    c.colourMesh.visible = c.revealMesh.visible = c.depthMesh.visible = c.opacityMesh.visible = visible;
    c.prepassMesh.visible = this.prepassShown(visible);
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
    this.renderer.initTexture(tex);
  }
}
