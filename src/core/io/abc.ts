// Alembic export (.abc, Ogawa) of the hair as AbcGeom curves for Unreal's groom importer,
// Houdini, Maya and Blender: the strands (mode 'strands') and every cluster's guide curve, each
// a cubic Catmull-Rom curve through its points, in centimetres with +Y up (as hairsketch works
// and as Unreal's importer expects by default). Widths per vertex in the standard `width`
// parameter; Unreal's groom attributes in .arbGeomParams: groom_version_major/minor, groom_width
// (per vertex), groom_color (per curve), groom_group_id (per curve: the cluster's index) and
// groom_guide (1 on the guide curves). The surface mesh is not written (the USD export has it).
import { type AbcObject, type MetaData, POD, type Property, writeAlembic } from './alembic.ts';
import { collectCurves, type CurveSet, GUIDE_WIDTH_CM, STRAND_ROOT_WIDTH_CM, STRAND_TIP_WIDTH_CM } from './curves.ts';
import type { ExportInput } from './usd.ts';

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
  values: ArrayBufferView,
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
  return { kind: 'array', name, pod, extent, meta, bytes: bytesOf(values) };
}

function bounds(p: Float32Array): Float64Array {
  const b = Float64Array.of(Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity);
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const v = p[i + k]!;
      if (v < b[k]!) b[k] = v;
      if (v > b[k + 3]!) b[k + 3] = v;
    }
  }
  return b;
}

/** Widths per vertex: strands taper from root to tip; guides keep one width. */
function vertexWidths(counts: Int32Array, nPoints: number, guides: boolean): Float32Array {
  const w = new Float32Array(nPoints);
  if (guides) return w.fill(GUIDE_WIDTH_CM);
  const rows = new Map<number, Float32Array>();
  let o = 0;
  for (let c = 0; c < counts.length; c++) {
    const n = counts[c]!;
    let row = rows.get(n);
    if (!row) {
      row = new Float32Array(n);
      for (let j = 0; j < n; j++)
        row[j] = STRAND_ROOT_WIDTH_CM + ((STRAND_TIP_WIDTH_CM - STRAND_ROOT_WIDTH_CM) * j) / Math.max(1, n - 1);
      rows.set(n, row);
    }
    w.set(row, o);
    o += n;
  }
  return w;
}

function curvesObject(name: string, curves: CurveSet, guides: boolean): AbcObject {
  const P = curves.points instanceof Float32Array ? curves.points : Float32Array.from(curves.points);
  const n = curves.counts.length;
  const widths = vertexWidths(curves.counts, P.length / 3, guides);
  const colours = new Float32Array(n * 3);
  for (let c = 0; c < n; c++) colours.set(curves.colours[curves.clusterIndex[c]!]!, c * 3);
  const arb: Property[] = [
    geomParam('groom_version_major', POD.int16, 1, 'con', Int16Array.of(GROOM_VERSION[0])),
    geomParam('groom_version_minor', POD.int16, 1, 'con', Int16Array.of(GROOM_VERSION[1])),
    geomParam('groom_group_id', POD.int32, 1, 'uni', curves.clusterIndex),
    geomParam('groom_color', POD.float32, 3, 'uni', colours, 'rgb'),
    geomParam('groom_width', POD.float32, 1, 'vtx', widths),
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
        bytes: bytesOf(bounds(P)),
      },
      {
        kind: 'array',
        name: 'P',
        pod: POD.float32,
        extent: 3,
        meta: { geoScope: 'vtx', interpretation: 'point' },
        bytes: bytesOf(P),
      },
      { kind: 'array', name: 'nVertices', pod: POD.int32, extent: 1, bytes: bytesOf(curves.counts) },
      {
        kind: 'scalar',
        name: 'curveBasisAndType',
        pod: POD.uint8,
        extent: 4,
        bytes: Uint8Array.of(CUBIC, NON_PERIODIC, CATMULL_ROM, CATMULL_ROM),
      },
      geomParam('width', POD.float32, 1, 'vtx', widths),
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

/** The .abc file's bytes. */
export function exportAbc(input: ExportInput): Uint8Array {
  const { style, mode } = input;
  const objects: AbcObject[] = [];
  let nStrands = 0,
    size = 4096;
  if (style.clusters.length > 0) {
    if (mode === 'strands') {
      const strands = collectCurves(style, 'strands', input.strands);
      nStrands = strands.counts.length;
      size += strands.points.length * 8 + nStrands * 24;
      objects.push(curvesObject('hair', strands, false));
    }
    const guides = collectCurves(style, 'guides');
    size += guides.points.length * 8 + guides.counts.length * 24;
    objects.push(curvesObject('guides', guides, true));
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
  return writeAlembic({ name: 'ABC', props: [], children: objects }, meta, size);
}
