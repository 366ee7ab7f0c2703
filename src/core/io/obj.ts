// OBJ export: the surface as faces (`f`) and the hair as polylines (`l`), one group per cluster,
// so Blender, Houdini or Maya see a mesh object beside curve-like line objects. cm, +Y up.
import { ByteWriter } from './byte-writer.ts';
import { collectCurves } from './curves.ts';
import type { ExportInput } from './usd.ts';

export function exportObj(input: ExportInput): Uint8Array {
  const { style, mesh, mode } = input;
  const curves = collectCurves(style, mode, input.strands);
  const P = mesh.positions,
    I = mesh.indices;
  const w = new ByteWriter(4096 + P.length * 12 + I.length * 8 + curves.points.length * 14 + curves.counts.length * 16);
  w.text(
    `# hairsketch: ${curves.counts.length} ${mode === 'guides' ? 'guide curves' : 'strands'} of ${style.clusters.length} clusters; centimetres, +Y up\n`,
  );
  w.text('o surface\n');
  for (let i = 0; i < P.length; i += 3)
    w.text('v ')
      .num(P[i]!)
      .byte(32)
      .num(P[i + 1]!)
      .byte(32)
      .num(P[i + 2]!)
      .byte(10);
  for (let t = 0; t < I.length; t += 3)
    w.text('f ')
      .int(I[t]! + 1)
      .byte(32)
      .int(I[t + 1]! + 1)
      .byte(32)
      .int(I[t + 2]! + 1)
      .byte(10);

  w.text('o hair\n');
  const pts = curves.points;
  let base = P.length / 3 + 1; // OBJ indices are 1-based and global
  let p = 0,
    c = 0;
  for (let ci = 0; ci < style.clusters.length; ci++) {
    if (c >= curves.counts.length || curves.clusterIndex[c] !== ci) continue;
    w.text('g cluster_').int(style.clusters[ci]!.id).byte(10);
    for (; c < curves.counts.length && curves.clusterIndex[c] === ci; c++) {
      const n = curves.counts[c]!;
      for (let j = 0; j < n; j++, p += 3)
        w.text('v ')
          .num(pts[p]!)
          .byte(32)
          .num(pts[p + 1]!)
          .byte(32)
          .num(pts[p + 2]!)
          .byte(10);
      w.byte(108); // 'l'
      for (let j = 0; j < n; j++) w.byte(32).int(base + j);
      w.byte(10);
      base += n;
    }
  }
  return w.bytes();
}
