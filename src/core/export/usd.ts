// USD export (.usda text): the surface as a Mesh and the hair as one BasisCurves prim
// (cubic Catmull-Rom, pinned so each curve runs from its root to its tip), in centimetres
// (metersPerUnit 0.01) with +Y up, as hairsketch itself works. What hairsketch needs to open the
// file as the same hairstyle rides along (formats/usd-hair.ts): the cluster parameters as
// primvars on guides, and on both kinds an exact record of the clusters and the hairstyle's settings.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import { clusterJson } from '../formats/project.ts';
import {
  ACTIVE_COLOUR_PROPERTY,
  CLUSTER_PRIMVARS,
  type ClusterPrimvar,
  FILL_PREFIX,
  NEXT_ID_PROPERTY,
  PRIMVAR_FIELDS,
  primvarNames,
  propertyNames,
  RECORD_PROPERTY,
} from '../formats/usd-hair.ts';
import type { HairStrands } from '../strands/hair-strands.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { faceCross } from '../surface/triangle.ts';
import { ByteWriter } from './byte-writer.ts';
import {
  type CurveBlocks,
  type CurveMode,
  curveBlocks,
  GUIDE_WIDTH_CM,
  strandRootWidth,
  strandWidths,
} from './curves.ts';
import type { ByteSink } from './sink.ts';
import { pageWidthsOf } from '../profile/profile.ts';

export interface ExportInput {
  readonly style: Hairstyle;
  readonly mesh: TriMesh;
  readonly mode: CurveMode;
  /** Needed for mode 'strands': every generated strand, the clusters' and the fill's. */
  readonly strands?: HairStrands;
  /** The colour new clusters take (a project's), kept in the file for opening it again. */
  readonly activeColour?: Colour;
}

const PER_LINE = 8; // values per line in long arrays: readable, and diffs stay small

function writeVec3s(w: ByteWriter, a: ArrayLike<number>, counts?: Int32Array): void {
  // one curve per line (or PER_LINE points per line for a mesh)
  w.text('[');
  let i = 0;
  const nc = counts ? counts.length : Math.ceil(a.length / 3 / PER_LINE);
  for (let c = 0; c < nc; c++) {
    if (c) w.text(',\n            ');
    const end = Math.min(a.length, i + (counts ? counts[c]! : PER_LINE) * 3);
    w.vec3s(a, i / 3, end / 3).spill();
    i = end;
  }
  w.text(']');
}

function writeInts(w: ByteWriter, a: ArrayLike<number>): void {
  w.text('[');
  for (let i = 0; i < a.length; i++) {
    if (i) w.text(i % (PER_LINE * 4) === 0 ? ',\n            ' : ', ');
    w.int(a[i]!).spill();
  }
  w.text(']');
}

/** One int per curve (`of` the curve's block), laid out as writeInts lays out an array. */
function writeCurveInts(w: ByteWriter, curves: CurveBlocks, of: (b: CurveBlocks['blocks'][number]) => number): void {
  w.text('[');
  let i = 0;
  for (const b of curves.blocks) {
    const v = of(b);
    for (let j = 0; j < b.curves; j++, i++) {
      if (i) w.text(i % (PER_LINE * 4) === 0 ? ',\n            ' : ', ');
      w.int(v);
    }
    w.spill();
  }
  w.text(']');
}

function extent(parts: readonly ArrayLike<number>[], pad: number): [number, number, number, number, number, number] {
  let x0 = Infinity,
    y0 = Infinity,
    z0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity,
    z1 = -Infinity;
  for (const a of parts)
    for (let i = 0; i < a.length; i += 3) {
      const x = a[i]!,
        y = a[i + 1]!,
        z = a[i + 2]!;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
      if (z < z0) z0 = z;
      if (z > z1) z1 = z;
    }
  // Rounded outwards so the written extent still contains every written point.
  const lo = (v: number) => Math.floor((v - pad) * 1e4) / 1e4,
    hi = (v: number) => Math.ceil((v + pad) * 1e4) / 1e4;
  return [lo(x0), lo(y0), lo(z0), hi(x1), hi(y1), hi(z1)];
}

function writeExtent(w: ByteWriter, parts: readonly ArrayLike<number>[], pad: number, indent: string): void {
  const e = extent(parts, pad);
  w.text(`${indent}float3[] extent = [(`).num(e[0]).text(', ').num(e[1]).text(', ').num(e[2]).text('), (');
  w.num(e[3]).text(', ').num(e[4]).text(', ').num(e[5]).text(')]\n');
}

/** Area-weighted vertex normals (unit length; +Y where a vertex has no area around it). */
function vertexNormals(mesh: TriMesh): Float32Array {
  const P = mesh.positions,
    I = mesh.indices;
  const n = new Float64Array(P.length);
  for (let t = 0; t < I.length; t += 3) {
    // the cross product's length is twice the area: the weight comes for free
    const [x, y, z] = faceCross(P, I, t / 3);
    const a = I[t]! * 3,
      b = I[t + 1]! * 3,
      c = I[t + 2]! * 3;
    for (const v of [a, b, c]) {
      n[v] += x;
      n[v + 1] += y;
      n[v + 2] += z;
    }
  }
  const out = new Float32Array(P.length);
  for (let i = 0; i < n.length; i += 3) {
    const l = Math.sqrt(n[i]! * n[i]! + n[i + 1]! * n[i + 1]! + n[i + 2]! * n[i + 2]!);
    if (l > 0) out.set([n[i]! / l, n[i + 1]! / l, n[i + 2]! / l], i);
    else out[i + 1] = 1;
  }
  return out;
}

/** Shortest text that reads back as the same double (USDA reads exponents), -0 included. */
const exact = (v: number): string => (Object.is(v, -0) ? '-0' : String(v));

/**
 * Where each curve meets the surface, per curve: its first point (tools root clusters on the
 * surface, strand generation moves each strand's root onto it). Blender's USD importer turns any
 * uniform array primvar into a curve-domain attribute, so this arrives as `rootPosition`.
 */
function writeRoots(w: ByteWriter, curves: CurveBlocks): void {
  w.text('        point3f[] primvars:rootPosition = [');
  let c = 0;
  for (const b of curves.blocks) {
    const n = b.pointsPerCurve;
    for (let j = 0; j < b.curves; j++, c++) {
      if (c) w.text(c % PER_LINE === 0 ? ',\n            ' : ', ');
      w.vec3s(b.points, j * n, j * n + 1);
    }
    w.spill();
  }
  w.text('] (\n            interpolation = "uniform"\n        )\n');
}

/**
 * The clusters' own parameters on the guides, one primvar per field of CLUSTER_PRIMVARS (numbers
 * exact), so hairsketch opens the file as the same clusters (import/usd-guides.ts), and of types
 * Blender maps to attributes of its hair curves.
 */
function writeClusterPrimvars(w: ByteWriter, style: Hairstyle): void {
  const cl = style.clusters;
  for (const k of PRIMVAR_FIELDS) {
    const f = CLUSTER_PRIMVARS[k] as ClusterPrimvar<typeof k>;
    if (f.plain) continue; // displayColor: written with the curves
    w.text(`        ${f.type}[] ${primvarNames(f.name)[0]} = [`);
    cl.forEach((c, i) => {
      const v = f.write(c);
      if (f.per === 'vertex') {
        if (i) w.text(',\n            ');
        w.text(v.map(exact).join(', '));
      } else {
        if (i) w.text(i % PER_LINE === 0 ? ',\n            ' : ', ');
        w.text(f.tuple === 1 ? exact(v[0]!) : `(${v.map(exact).join(', ')})`);
      }
      w.spill();
    });
    w.text(`] (\n            interpolation = "${f.per === 'vertex' ? 'vertex' : 'uniform'}"\n        )\n`);
  }
}

/**
 * What no primvar holds exactly, as custom properties of the curves (Blender keeps them, as
 * custom properties of its hair curves, and writes them back): every cluster's every field in
 * one JSON string, the next cluster id, the active colour, and each key of the fill setting.
 */
function writeHairProperties(w: ByteWriter, style: Hairstyle, activeColour: Colour | undefined): void {
  const name = (n: string) => propertyNames(n)[0]!;
  if (style.clusters.length) {
    // one cluster per line, as a project file writes it (formats/project.ts)
    w.text(`        custom string ${name(RECORD_PROPERTY)} = '''[`);
    style.clusters.forEach((c, i) => {
      w.text(i ? ',\n' : '\n')
        .text(clusterJson(c))
        .spill();
    });
    w.text("\n]'''\n");
  }
  w.text(`        custom double ${name(NEXT_ID_PROPERTY)} = ${exact(style.nextId)}\n`);
  if (activeColour)
    w.text(`        custom double3 ${name(ACTIVE_COLOUR_PROPERTY)} = (${activeColour.map(exact).join(', ')})\n`);
  // every key of the fill setting, as it is: a setting added later round-trips without more code
  for (const [k, v] of Object.entries(style.fill ?? {})) {
    if (!/^[A-Za-z_][A-Za-z0-9_]*$/.test(k)) continue;
    if (typeof v === 'boolean') w.text(`        custom bool ${name(FILL_PREFIX + k)} = ${v ? 1 : 0}\n`);
    else if (typeof v === 'number' && Number.isFinite(v))
      w.text(`        custom double ${name(FILL_PREFIX + k)} = ${exact(v)}\n`);
  }
}

/** The .usda text as bytes (ASCII), whole. */
export function exportUsd(input: ExportInput): Uint8Array {
  const { mesh } = input;
  const curves = curveBlocks(input.style, input.mode, input.strands);
  const w = new ByteWriter(64 * 1024 + mesh.positions.length * 12 + mesh.indices.length * 8 + curves.pointCount * 40);
  writeUsd(input, curves, w);
  return w.bytes();
}

/** The same bytes handed to `sink` curve by curve, about a megabyte at a time; returns the file's size. */
export function streamUsd(input: ExportInput, sink: ByteSink, spillBytes?: number): number {
  const w = new ByteWriter(0, sink, spillBytes);
  writeUsd(input, curveBlocks(input.style, input.mode, input.strands), w);
  return w.flush().position;
}

function writeUsd(input: ExportInput, curves: CurveBlocks, w: ByteWriter): void {
  const { style, mesh, mode } = input;
  w.text('#usda 1.0\n(\n');
  w.text(
    `    doc = "hairsketch: ${curves.curveCount} ${mode === 'guides' ? 'guide curves' : 'strands'} of ${style.clusters.length} clusters"\n`,
  );
  w.text('    defaultPrim = "hairsketch"\n    metersPerUnit = 0.01\n    upAxis = "Y"\n)\n\n');
  // a component model: asset resolvers, Omniverse and Houdini's Solaris treat it as one asset
  w.text('def Xform "hairsketch" (\n    kind = "component"\n)\n{\n');

  w.text('    def Mesh "surface"\n    {\n');
  writeExtent(w, [mesh.positions], 0, '        ');
  const nt = mesh.indices.length / 3;
  w.text('        int[] faceVertexCounts = [');
  for (let i = 0; i < nt; i++) w.text(i ? (i % 32 === 0 ? ',\n            3' : ', 3') : '3').spill();
  w.text(']\n        int[] faceVertexIndices = ');
  writeInts(w, mesh.indices);
  w.text('\n        normal3f[] normals = ');
  writeVec3s(w, vertexNormals(mesh));
  w.text(' (\n            interpolation = "vertex"\n        )');
  w.text('\n        point3f[] points = ');
  writeVec3s(w, mesh.positions);
  w.text('\n        uniform token subdivisionScheme = "none"\n    }\n');

  if (curves.curveCount > 0) {
    const guides = mode === 'guides';
    const pageWidths = pageWidthsOf(input.style.fill);
    const blocks = curves.blocks;
    w.text(`\n    def BasisCurves "${guides ? 'guides' : 'hair'}"\n    {\n`);
    w.text(
      '        uniform token type = "cubic"\n        uniform token basis = "catmullRom"\n        uniform token wrap = "pinned"\n',
    );
    writeExtent(
      w,
      blocks.map((b) => b.points),
      guides ? GUIDE_WIDTH_CM / 2 : strandRootWidth(pageWidths) / 2,
      '        ',
    );
    w.text('        int[] curveVertexCounts = ');
    writeCurveInts(w, curves, (b) => b.pointsPerCurve);
    // one curve per line
    w.text('\n        point3f[] points = [');
    let c = 0;
    for (const b of blocks) {
      const n = b.pointsPerCurve;
      for (let j = 0; j < b.curves; j++, c++) {
        if (c) w.text(',\n            ');
        w.vec3s(b.points, j * n, (j + 1) * n).spill();
      }
    }
    w.text(']');
    w.text('\n        float[] widths = [');
    // Every curve of n points has the same widths: write each row once, then copy it.
    const rows = new Map<number, Uint8Array>();
    c = 0;
    for (const b of blocks) {
      const n = b.pointsPerCurve;
      let row = rows.get(n);
      if (!row) {
        const r = new ByteWriter(n * 8);
        const widths = guides ? new Float64Array(n).fill(GUIDE_WIDTH_CM) : strandWidths(n, pageWidths);
        for (let j = 0; j < n; j++) {
          if (j) r.byte(44).byte(32);
          r.num(widths[j]!);
        }
        row = r.bytes().slice();
        rows.set(n, row);
      }
      for (let j = 0; j < b.curves; j++, c++) {
        if (c) w.text(',\n            ');
        w.raw(row).spill();
      }
    }
    w.text('] (\n            interpolation = "vertex"\n        )\n');
    w.text('        color3f[] primvars:displayColor = [');
    c = 0;
    for (const b of blocks) {
      const col = curves.colours[b.clusterIndex]!;
      for (let j = 0; j < b.curves; j++, c++) {
        if (c) w.text(c % PER_LINE === 0 ? ',\n            ' : ', ');
        // guides carry the exact colour (few curves, and hairsketch reads it back); strands 4 decimals
        if (guides) w.text(`(${exact(col[0])}, ${exact(col[1])}, ${exact(col[2])})`);
        else w.byte(40).num(col[0]).text(', ').num(col[1]).text(', ').num(col[2]).byte(41);
      }
      w.spill();
    }
    w.text('] (\n            interpolation = "uniform"\n        )\n');
    w.text('        int[] primvars:clusterIndex = ');
    writeCurveInts(w, curves, (b) => b.clusterIndex);
    w.text(' (\n            interpolation = "uniform"\n        )\n');
    writeRoots(w, curves);
    if (guides) writeClusterPrimvars(w, style);
    writeHairProperties(w, style, input.activeColour);
    w.text('    }\n');
  }
  w.text('}\n');
}
