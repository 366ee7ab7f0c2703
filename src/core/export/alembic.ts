// Alembic export (.abc, Ogawa) of the hair as AbcGeom curves for Unreal's groom importer,
// Houdini, Maya and Blender: the strands (mode 'strands') and every cluster's guide curve, each
// a cubic Catmull-Rom curve through its points, in centimetres with +Y up (as hairsketch works
// and as Unreal's importer expects by default). Widths per vertex in the standard `width`
// parameter; Unreal's groom attributes in .arbGeomParams: groom_version_major/minor, groom_width
// (per vertex), groom_color (per curve), groom_group_id (per curve: the cluster's index) and
// groom_guide (1 on the guide curves). The surface mesh is not written (the USD export has it).
import { type AbcObject, type MetaData, POD, type Property, streamAlembic, writeAlembic } from './alembic-archive.ts';
import { type CurveBlock, type CurveBlocks, curveBlocks, GUIDE_WIDTH_CM, strandWidths } from './curves.ts';
import type { ByteParts } from './ogawa.ts';
import type { SeekableSink } from './sink.ts';
import type { ExportInput } from './usd.ts';
import { pageWidthsOf } from '../profile/profile.ts';

/** Alembic's curve type codes written in curveBasisAndType: cubic, non-periodic, Catmull-Rom. */
const CUBIC = 0,
  NON_PERIODIC = 0,
  CATMULL_ROM = 3;

/** The groom schema version this file follows (Unreal's "Alembic for Grooms" 1.4). */
const GROOM_VERSION: readonly [number, number] = [1, 4];

type Scope = 'con' | 'uni' | 'vtx';

const bytesOf = (a: ArrayBufferView): Uint8Array => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);

function geomParam(
  name: string,
  pod: (typeof POD)['int16' | 'int32' | 'float32'],
  extent: number,
  scope: Scope,
  values: ArrayBufferView | ByteParts,
  interpretation?: string,
): Property {
  const podName = pod === POD.int16 ? 'int16_t' : pod === POD.int32 ? 'int32_t' : 'float32_t';
  const meta: Record<string, string> = {
    arrayExtent: '1',
    geoScope: scope,
    isGeomParam: 'true',
    podExtent: String(extent),
    podName,
  };
  if (interpretation) meta.interpretation = interpretation;
  const bytes = 'parts' in values ? values : bytesOf(values);
  return { kind: 'array', name, pod, extent, meta, bytes };
}

/** Float32 points of a block (guides keep theirs in Float64 and are few). */
const float32Points = (b: CurveBlock): Float32Array =>
  b.points instanceof Float32Array ? b.points : Float32Array.from(b.points);

/** A per-vertex or per-curve array made block by block: `perBlock` gives a block's part. */
function blockParts(
  curves: CurveBlocks,
  bytesPer: (b: CurveBlock) => number,
  perBlock: (b: CurveBlock) => ArrayBufferView,
): ByteParts {
  let length = 0;
  for (const b of curves.blocks) length += bytesPer(b);
  return {
    length,
    *parts() {
      for (const b of curves.blocks) yield bytesOf(perBlock(b));
    },
  };
}

function bounds(curves: CurveBlocks): Float64Array {
  const b = Float64Array.of(Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity);
  for (const blk of curves.blocks) {
    const p = float32Points(blk);
    for (let i = 0; i < p.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        const v = p[i + k]!;
        if (v < b[k]!) b[k] = v;
        if (v > b[k + 3]!) b[k + 3] = v;
      }
    }
  }
  return b;
}

/** Widths along one curve of n points: strands taper from root to tip; guides keep one width. */
function widthRow(n: number, guides: boolean, pageWidths: boolean): Float32Array {
  return guides ? new Float32Array(n).fill(GUIDE_WIDTH_CM) : Float32Array.from(strandWidths(n, pageWidths));
}

/** Each curve's value repeated for a block: `row` once per curve. */
function repeated(row: ArrayLike<number>, times: number, make: (n: number) => Float32Array | Int32Array) {
  const out = make(row.length * times);
  for (let c = 0; c < times; c++) for (let j = 0; j < row.length; j++) out[c * row.length + j] = row[j]!;
  return out;
}

function curvesObject(name: string, curves: CurveBlocks, guides: boolean, pageWidths: boolean): AbcObject {
  const f32 = (n: number) => new Float32Array(n),
    i32 = (n: number) => new Int32Array(n);
  const rows = new Map<number, Float32Array>();
  const rowOf = (n: number): Float32Array => {
    let r = rows.get(n);
    if (!r) rows.set(n, (r = widthRow(n, guides, pageWidths)));
    return r;
  };
  const vertexBytes = (b: CurveBlock) => b.curves * b.pointsPerCurve * 4;
  const curveBytes = (b: CurveBlock) => b.curves * 4;
  const widths = () => blockParts(curves, vertexBytes, (b) => repeated(rowOf(b.pointsPerCurve), b.curves, f32));
  const arb: Property[] = [
    geomParam('groom_version_major', POD.int16, 1, 'con', Int16Array.of(GROOM_VERSION[0])),
    geomParam('groom_version_minor', POD.int16, 1, 'con', Int16Array.of(GROOM_VERSION[1])),
    geomParam(
      'groom_group_id',
      POD.int32,
      1,
      'uni',
      blockParts(curves, curveBytes, (b) => i32(b.curves).fill(b.clusterIndex)),
    ),
    geomParam(
      'groom_color',
      POD.float32,
      3,
      'uni',
      blockParts(
        curves,
        (b) => b.curves * 12,
        (b) => repeated(curves.colours[b.clusterIndex]!, b.curves, f32),
      ),
      'rgb',
    ),
    geomParam('groom_width', POD.float32, 1, 'vtx', widths()),
  ];
  if (guides) arb.push(geomParam('groom_guide', POD.int16, 1, 'con', Int16Array.of(1)));
  const schema = 'AbcGeom_Curve_v2';
  const geom: Property = {
    kind: 'compound',
    name: '.geom',
    meta: { schema, schemaBaseType: 'AbcGeom_GeomBase_v1' },
    props: [
      {
        kind: 'scalar',
        name: '.selfBnds',
        pod: POD.float64,
        extent: 6,
        meta: { interpretation: 'box' },
        bytes: bytesOf(bounds(curves)),
      },
      {
        kind: 'array',
        name: 'P',
        pod: POD.float32,
        extent: 3,
        meta: { geoScope: 'vtx', interpretation: 'point' },
        bytes: blockParts(curves, (b) => b.curves * b.pointsPerCurve * 12, float32Points),
      },
      {
        kind: 'array',
        name: 'nVertices',
        pod: POD.int32,
        extent: 1,
        bytes: blockParts(curves, curveBytes, (b) => i32(b.curves).fill(b.pointsPerCurve)),
      },
      {
        kind: 'scalar',
        name: 'curveBasisAndType',
        pod: POD.uint8,
        extent: 4,
        bytes: Uint8Array.of(CUBIC, NON_PERIODIC, CATMULL_ROM, CATMULL_ROM),
      },
      geomParam('width', POD.float32, 1, 'vtx', widths()),
      { kind: 'compound', name: '.arbGeomParams', props: arb },
    ],
  };
  return {
    name,
    meta: { schema, schemaBaseType: 'AbcGeom_GeomBase_v1', schemaObjTitle: `${schema}:.geom` },
    props: [geom],
    children: [],
  };
}

/** The archive's objects and metadata, and a size to presize a whole file with. */
function archiveOf(input: ExportInput): { top: AbcObject; meta: MetaData; size: number } {
  const { style, mode } = input;
  const objects: AbcObject[] = [];
  let nStrands = 0,
    size = 4096;
  if (style.clusters.length > 0) {
    if (mode === 'strands') {
      const strands = curveBlocks(style, 'strands', input.strands);
      nStrands = strands.curveCount;
      size += strands.pointCount * 24 + nStrands * 24;
      objects.push(curvesObject('hair', strands, false, pageWidthsOf(style.fill)));
    }
    const guides = curveBlocks(style, 'guides');
    size += guides.pointCount * 24 + guides.curveCount * 24;
    objects.push(curvesObject('guides', guides, true, false));
  }
  const description =
    mode === 'strands'
      ? `${nStrands} strands and ${style.clusters.length} guide curves`
      : `${style.clusters.length} guide curves`;
  const meta: MetaData = {
    _ai_Application: 'hairsketch',
    _ai_Description: `${description}, centimetres, +Y up`,
    'hairsketch:units': 'cm',
    'hairsketch:upAxis': 'Y',
  };
  return { top: { name: 'ABC', props: [], children: objects }, meta, size };
}

/** The .abc file's bytes, whole. */
export function exportAbc(input: ExportInput): Uint8Array {
  const a = archiveOf(input);
  return writeAlembic(a.top, a.meta, a.size);
}

/** The same bytes handed to `sink` cluster by cluster, the header last; returns the file's size. */
export function streamAbc(input: ExportInput, sink: SeekableSink, spillBytes?: number): number {
  const a = archiveOf(input);
  return streamAlembic(a.top, a.meta, sink, spillBytes);
}
