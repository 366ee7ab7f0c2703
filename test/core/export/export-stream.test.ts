// Streaming export: the USD, OBJ and Alembic writers hand their file to a sink a chunk at a
// time, and the bytes are exactly the whole-file writers' (and the bytes this release wrote
// before exports streamed: the digests below were taken from that writer).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { exportAbc, streamAbc } from '../../../src/core/export/alembic.ts';
import { exportObj, streamObj } from '../../../src/core/export/obj.ts';
import { MemorySink } from '../../../src/core/export/sink.ts';
import { exportUsd, streamUsd } from '../../../src/core/export/usd.ts';
import { runs } from '../../support/fc-runs.ts';
import { handMadeExport, sha256 } from '../../support/export-inputs.ts';

type Kind = 'usd' | 'obj' | 'obj-m' | 'abc';
const KINDS: readonly Kind[] = ['usd', 'obj', 'obj-m', 'abc'];

function whole(kind: Kind, input: Parameters<typeof exportUsd>[0]): Uint8Array {
  if (kind === 'usd') return exportUsd(input);
  if (kind === 'abc') return exportAbc(input);
  return exportObj({ ...input, units: kind === 'obj-m' ? 'm' : 'cm' });
}

/** The streamed file, and how many chunks it came in. */
function streamed(kind: Kind, input: Parameters<typeof exportUsd>[0], spill?: number) {
  const sink = new MemorySink();
  const size =
    kind === 'usd'
      ? streamUsd(input, sink, spill)
      : kind === 'abc'
        ? streamAbc(input, sink, spill)
        : streamObj({ ...input, units: kind === 'obj-m' ? 'm' : 'cm' }, sink, spill);
  return { bytes: sink.bytes(), size, chunks: sink.parts.length };
}

// sha256 of each file as written before streaming (commit e057621), for handMadeExport(n, seed),
// except the two 9-cluster OBJ files of strands: those once left out a fill group that came after
// its cluster's turn, and now carry it (see 'OBJ carries the fill strands' below); and the USD
// files with curves, which gained each curve's rootPosition and, on guides, the clusters' parameters
// (taken from the whole-file writer that added them). USD files since carry our custom properties
// (the cluster record and the hairstyle's settings, issue 21): they are the bytes below with those
// lines added, and nothing else changed.
const BEFORE: Record<string, string> = {
  '0/strands/usd': '3b78a12197a1c54f00194aa8831c866a71c925c3748b5b93056d68da10041b83',
  '0/strands/obj': '43991c480a0de21f6887407fa38f9df70bc5d3c5102bcac3fd91c825f159a8b0',
  '0/strands/obj-m': '75f52aa046f4b55851acad8a7251b8888ed71885611d41c0d8b06d931f01adba',
  '0/strands/abc': '46242001cc18db2e8d28c7fdeb947225a432bef2871fe4d0f888459b4c5648dd',
  '0/guides/usd': '56b7c54eec83f038a955e3159f776461bf9fc83490ff994bbb3ffab83ada2b0d',
  '0/guides/obj': 'ab055702a72f5914bc331b217ae558bfc8db7fe692e30e33b26ffc66edf564fe',
  '0/guides/obj-m': 'af137dd7a7cc44a0390a5b8b3cfbb79dde3812408a02e9da013367d801d2b596',
  '0/guides/abc': 'c124b7d30e933d4db0011f99ae4a723e8bc6aa476018e1f0ec6c06e320812147',
  '1/strands/usd': '9761a042cacab4ba704d604cfee0df177fb9f53496e888918334da183d04cb6d',
  '1/strands/obj': 'ff3336d96f601105e211e4e4c7a5546eb1ceb79ae197c7fbe95ecdfefc96d15b',
  '1/strands/obj-m': 'f0e19ec3ce33a8d0de785035666d4cd6e6c5a26dd49a279c466aae749525a0de',
  '1/strands/abc': '166f5837ffe623dc880ab9a03d4db6c59883f50237c2870d357af55e35c6da30',
  '1/guides/usd': '3db7822c45056d0c2f5abf8089fbdba91c21ec88de5a5fe84503ebe9284ad402',
  '1/guides/obj': '8cc57888ad6c3f56c130aaffba47c11cb9c5bb8689c040cb5f8eb4558295d8bd',
  '1/guides/obj-m': 'e676688eee2b123b2feddb03e8d0beeee105108ec50b8ac8b4166daf7f9245e9',
  '1/guides/abc': 'c93e2cb04520e533f0c28a99da8dca520e7ebfb321b36f9630b63a628894d69e',
  '9/strands/usd': '96b4648eeb2a2f3f27f212750a3bdcbd6172cbb38e78bd0d896d3302604ede84',
  '9/strands/obj': 'ef7ca50a96cf35e7a7ddad7bad966be2dad449511ab7f4aa8f9454725ef92ef7',
  '9/strands/obj-m': 'eedd4256bcf39726f52124d19503aaf99bd1ca7b3cf6da2de88f91a240493d1f',
  '9/strands/abc': 'b6c61e0c62e54e4cf7ddf48f0caab39010b52fb48e568373953f89f39fe3735f',
  '9/guides/usd': 'f7930aabf487d90df326ccbf19e1f8a9999dfeba69c2c5b519c1059bf5fce492',
  '9/guides/obj': '25c531808e5245d53ff2a3472188d40e243818b4892d56cd139b5221e1811e8c',
  '9/guides/obj-m': 'c8daaf4b3a9ef2afcb87e23dda3d6caf6ab5c6c7549b4367c0e5a307b6014633',
  '9/guides/abc': '97e91b941d15b5df0cc3fb7433e97f2aec4149a8636239b45756f53a125bb3e3',
};

/** A USD file without the custom properties hairsketch writes on its curves (see formats/usd-hair.ts). */
function withoutOurProperties(bytes: Uint8Array): Uint8Array {
  const text = new TextDecoder().decode(bytes);
  const out = text.replace(/^ {8}custom \w+ userProperties:hairsketch:\S+ = (?:'''[\s\S]*?'''|[^\n]*)\n/gm, '');
  if (/hairsketch:clusters/.test(text)) expect(out).not.toBe(text);
  return new TextEncoder().encode(out);
}

describe('streaming export', () => {
  it('writes the bytes exports had before they streamed, whole and streamed', () => {
    for (const [n, seed] of [
      [0, 1],
      [1, 2],
      [9, 3],
    ] as const) {
      const { style, strands, mesh } = handMadeExport(n, seed);
      for (const mode of ['strands', 'guides'] as const)
        for (const kind of KINDS) {
          const key = `${n}/${mode}/${kind}`;
          const input = { style, mesh, mode, strands };
          const bytes = whole(kind, input);
          expect(sha256(kind === 'usd' ? withoutOurProperties(bytes) : bytes), key).toBe(BEFORE[key]);
          expect(sha256(streamed(kind, input, 64).bytes), key).toBe(sha256(bytes));
        }
    }
  });

  it('streams the same bytes as the whole-file writer, however small the chunks', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 30 }),
        fc.integer({ min: 1, max: 2 ** 31 - 1 }),
        fc.constantFrom<Kind>(...KINDS),
        fc.constantFrom('strands' as const, 'guides' as const),
        fc.integer({ min: 1, max: 5000 }),
        (n, seed, kind, mode, spill) => {
          const { style, strands, mesh } = handMadeExport(n, seed);
          const input = { style, mesh, mode, strands };
          const a = whole(kind, input);
          const b = streamed(kind, input, spill);
          expect(b.size).toBe(a.length);
          expect(sha256(b.bytes)).toBe(sha256(a));
        },
      ),
      { numRuns: runs(60) },
    );
  });

  it('hands a large file on in chunks of about the spill size, never the whole file at once', () => {
    const { style, strands, mesh } = handMadeExport(400, 7);
    const input = { style, mesh, mode: 'strands' as const, strands };
    for (const kind of KINDS) {
      const size = whole(kind, input).length;
      const sink = new MemorySink();
      let largest = 0;
      const spy = {
        write(c: Uint8Array) {
          largest = Math.max(largest, c.length);
          sink.write(c);
        },
      };
      const s =
        kind === 'usd'
          ? streamUsd(input, spy, 4096)
          : kind === 'abc'
            ? streamAbc(input, { ...spy, writeAt: (p, b) => sink.writeAt(p, b) }, 4096)
            : streamObj({ ...input, units: kind === 'obj-m' ? 'm' : 'cm' }, spy, 4096);
      expect(s, kind).toBe(size);
      expect(sink.parts.length, kind).toBeGreaterThan(size / 40_000);
      // a chunk is one spill's worth plus the last write, or one cluster's block of values
      expect(largest, kind).toBeLessThan(64 * 1024);
    }
  });

  it('OBJ carries the fill strands, in the group of the cluster they are nearest to', () => {
    const { style, strands, mesh } = handMadeExport(9, 3);
    const text = new TextDecoder().decode(exportObj({ style, mesh, mode: 'strands', strands }));
    const lines = text.split('\n');
    const total = [...strands.clusters.values(), ...strands.fill.values()].reduce((n, s) => n + s.strandCount, 0);
    expect(lines.filter((l) => l.startsWith('l ')).length).toBe(total);
    // the fill group (id -1, nearest to cluster 1) is the last run of polylines under cluster_1
    const g1 = lines.indexOf('g cluster_1'),
      g2 = lines.findIndex((l, i) => i > g1 && l.startsWith('g '));
    const own = strands.clusters.get(1)!.strandCount,
      fill = strands.fill.get(-1)!.strandCount;
    expect(lines.slice(g1, g2).filter((l) => l.startsWith('l ')).length).toBe(own + fill);
  });

  it('overwrites across chunk borders in memory, and refuses to write past the end', () => {
    const sink = new MemorySink();
    sink.write(Uint8Array.of(1, 2, 3));
    sink.write(Uint8Array.of(4, 5));
    sink.writeAt(2, Uint8Array.of(9, 8, 7));
    expect([...sink.bytes()]).toEqual([1, 2, 9, 8, 7]);
    expect(() => sink.writeAt(4, Uint8Array.of(0, 0))).toThrow(RangeError);
  });
});
