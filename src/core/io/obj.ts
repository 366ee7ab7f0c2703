// OBJ export: the surface as faces (`f`) and the hair as polylines (`l`), one group per cluster,
// so Blender, Houdini or Maya see a mesh object beside curve-like line objects. +Y up; in cm,
// or in metres with units 'm' (OBJ has no units: Blender reads every number as metres).
import { ByteWriter } from './byte-writer.ts';
import { collectCurves } from './curves.ts';
import type { ExportInput } from './usd.ts';

export type ObjUnits = 'cm' | 'm';

export function exportObj(input: ExportInput & { readonly units?: ObjUnits }): Uint8Array {
  const { style, mesh, mode } = input;
  const metres = input.units === 'm';
  const curves = collectCurves(style, mode, input.strands);
  const P = mesh.positions,
    I = mesh.indices;
  const w = new ByteWriter(4096 + P.length * 12 + I.length * 8 + curves.points.length * 14 + curves.counts.length * 16);
  w.text(
    `# hairsketch: ${curves.counts.length} ${mode === 'guides' ? 'guide curves' : 'strands'} of ${style.clusters.length} clusters; ${metres ? 'metres' : 'centimetres'}, +Y up\n`,
  );
  w.text(metres ? '# units: m (1 unit = 1 m)\n' : '# units: cm (1 unit = 1 cm; import at scale 0.01 for metres)\n');
  // metres keep 1 micrometre with 6 decimals; centimetres take the fast 4-decimal path
  const v = metres
    ? (x: number, y: number, z: number) =>
        w.text(`v ${Math.round(x * 1e4) / 1e6} ${Math.round(y * 1e4) / 1e6} ${Math.round(z * 1e4) / 1e6}\n`)
    : (x: number, y: number, z: number) => w.text('v ').num(x).byte(32).num(y).byte(32).num(z).byte(10);
  w.text('o surface\n');
  for (let i = 0; i < P.length; i += 3) v(P[i]!, P[i + 1]!, P[i + 2]!);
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
      for (let j = 0; j < n; j++, p += 3) v(pts[p]!, pts[p + 1]!, pts[p + 2]!);
      w.byte(108); // 'l'
      for (let j = 0; j < n; j++) w.byte(32).int(base + j);
      w.byte(10);
      base += n;
    }
  }
  return w.bytes();
}
