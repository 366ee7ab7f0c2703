// Frames the caller does not wait for. Where the page is composited in software (a software
// renderer such as SwiftShader, or Chromium without a GPU), every WebGL frame drawn on the
// canvas is read back on the main thread at the end of the task, and that read waits for the
// whole frame: seconds with much hair, and no input is handled meanwhile. So the page draws
// its frame into a target of its own, sets a fence, and copies the finished picture onto the
// canvas only once the fence says the GPU is done; the read-back then waits for one copy.
import * as THREE from 'three';
import { COPY_FRAG, OIT_VERT } from './shaders.ts';

/** How often the fence is asked, ms (asking never blocks). */
const POLL_MS = 8;

export class FramePresenter {
  private target: THREE.WebGLRenderTarget | null = null;
  private readonly quad: THREE.Mesh;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private pending: { sync: WebGLSync | null; stale: boolean; shown: () => void } | null = null;
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    private readonly gl: WebGL2RenderingContext,
    private readonly samples: number,
  ) {
    const material = new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: OIT_VERT,
      fragmentShader: COPY_FRAG,
      uniforms: { uFrame: { value: null } },
      depthTest: false,
      depthWrite: false,
    });
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
    this.quad.frustumCulled = false;
    this.scene.add(this.quad);
  }

  /** A frame is drawn and not yet on the canvas. */
  get busy(): boolean {
    return this.pending !== null;
  }

  /** The target to draw the next frame into (width x height px, the canvas's samples). */
  begin(width: number, height: number): THREE.WebGLRenderTarget {
    if (!this.target) this.target = new THREE.WebGLRenderTarget(width, height, { samples: this.samples });
    else if (this.target.width !== width || this.target.height !== height) this.target.setSize(width, height);
    return this.target;
  }

  /** The frame in the target is complete: it goes on the canvas when the GPU has drawn it. */
  end(shown: () => void): void {
    const gl = this.gl;
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    this.pending = { sync, stale: false, shown };
    if (!sync) this.finish();
    else this.poll();
  }

  /** The canvas was drawn directly since: the frame in flight is not copied over it. */
  supersede(): void {
    if (this.pending) this.pending.stale = true;
  }

  private poll = (): void => {
    const p = this.pending;
    if (!p) return;
    const gl = this.gl;
    if (p.sync && !gl.isContextLost() && gl.getSyncParameter(p.sync, gl.SYNC_STATUS) !== gl.SIGNALED) {
      this.timer = setTimeout(this.poll, POLL_MS);
      return;
    }
    this.finish();
  };

  private finish(): void {
    const p = this.pending!;
    this.pending = null;
    if (p.sync) this.gl.deleteSync(p.sync);
    if (!p.stale && this.target && !this.gl.isContextLost()) {
      (this.quad.material as THREE.RawShaderMaterial).uniforms.uFrame!.value = this.target.texture;
      this.renderer.setRenderTarget(null);
      this.renderer.render(this.scene, this.camera);
    }
    p.shown();
  }

  dispose(): void {
    clearTimeout(this.timer);
    if (this.pending?.sync) this.gl.deleteSync(this.pending.sync);
    this.pending = null;
    this.target?.dispose();
    this.quad.geometry.dispose();
    (this.quad.material as THREE.Material).dispose();
  }
}
