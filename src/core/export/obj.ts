// OBJ export: the surface as faces (`f`) and the hair as polylines (`l`), one group per cluster,
// so Blender, Houdini or Maya see a mesh object beside curve-like line objects. +Y up; in cm,
// or in metres with units 'm' (OBJ has no units: Blender reads every number as metres).
import { ByteWriter } from './byte-writer.ts';
import { type CurveBlock, type CurveBlocks, curveBlocks } from './curves.ts';
import type { ByteSink } from './sink.ts';
import type { ExportInput } from './usd.ts';

export type ObjUnits = 'cm' | 'm';

type ObjInput = ExportInput & { readonly units?: ObjUnits };

/** The .obj text as bytes, whole. */
export function exportObj(input: ObjInput): Uint8Array {
  const P = input.mesh.positions,
    I = input.mesh.indices;
  const curves = curveBlocks(input.style, input.mode, input.strands);
  const w = new ByteWriter(4096 + P.length * 12 + I.length * 8 + curves.pointCount * 42 + curves.curveCount * 16);
  writeObj(input, curves, w);
  return w.bytes();
}

/** The same bytes handed to `sink` curve by curve, about a megabyte at a time; returns the file's size. */
export function streamObj(input: ObjInput, sink: ByteSink, spillBytes?: number): number {
  const w = new ByteWriter(0, sink, spillBytes);
  writeObj(input, curveBlocks(input.style, input.mode, input.strands), w);
  return w.flush().position;
}

function writeObj(input: ObjInput, curves: CurveBlocks, w: ByteWriter): void {
  const { style, mesh, mode } = input;
  const metres = input.units === 'm';
  const P = mesh.positions,
    I = mesh.indices;
  w.text(
    `# hairsketch: ${curves.curveCount} ${mode === 'guides' ? 'guide curves' : 'strands'} of ${style.clusters.length} clusters; ${metres ? 'metres' : 'centimetres'}, +Y up\n`,
  );
  w.text(metres ? '# units: m (1 unit = 1 m)\n' : '# units: cm (1 unit = 1 cm; import at scale 0.01 for metres)\n');
  // metres keep 1 micrometre with 6 decimals; centimetres take the fast 4-decimal path
  const v = metres
    ? (x: number, y: number, z: number) =>
        w.text(`v ${Math.round(x * 1e4) / 1e6} ${Math.round(y * 1e4) / 1e6} ${Math.round(z * 1e4) / 1e6}\n`)
    : (x: number, y: number, z: number) => w.text('v ').num(x).byte(32).num(y).byte(32).num(z).byte(10);
  w.text('o surface\n');
  for (let i = 0; i < P.length; i += 3) v(P[i]!, P[i + 1]!, P[i + 2]!).spill();
  for (let t = 0; t < I.length; t += 3)
    w.text('f ')
      .int(I[t]! + 1)
      .byte(32)
      .int(I[t + 1]! + 1)
      .byte(32)
      .int(I[t + 2]! + 1)
      .byte(10)
      .spill();

  w.text('o hair\n');
  let base = P.length / 3 + 1; // OBJ indices are 1-based and global
  // One group per cluster, in cluster order: its own strands, then the fill strands nearest to
  // it (before 2026-12-18 fill groups that came after their cluster's turn were left out).
  const byCluster = new Map<number, CurveBlock[]>();
  for (const b of curves.blocks) {
    const list = byCluster.get(b.clusterIndex);
    if (list) list.push(b);
    else byCluster.set(b.clusterIndex, [b]);
  }
  for (let ci = 0; ci < style.clusters.length; ci++) {
    const list = byCluster.get(ci);
    if (!list) continue;
    w.text('g cluster_').int(style.clusters[ci]!.id).byte(10);
    for (const b of list) {
      const n = b.pointsPerCurve,
        pts = b.points;
      for (let j = 0, p = 0; j < b.curves; j++) {
        for (let q = 0; q < n; q++, p += 3) v(pts[p]!, pts[p + 1]!, pts[p + 2]!);
        w.byte(108); // 'l'
        for (let q = 0; q < n; q++) w.byte(32).int(base + q);
        w.byte(10).spill();
        base += n;
      }
    }
  }
}
