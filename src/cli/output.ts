// How the command line writes: files appear whole or not at all, messages are one short line
// of printable text whatever a file put into them.
import {
  closeSync,
  fsyncSync,
  mkdtempSync,
  openSync,
  readSync,
  realpathSync,
  renameSync,
  rmSync,
  statSync,
  writeSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, dirname, join, resolve } from 'node:path';
import type { ByteSink, SeekableSink } from '../core/export/sink.ts';

/** Longest message the command line prints (a file's text is quoted, never poured out). */
export const MAX_MESSAGE_CHARS = 300;

/** Control characters (C0, DEL, C1, line and paragraph separators) as visible escapes. */
export const escapeControl = (s: string): string =>
  // biome-ignore lint/suspicious/noControlCharactersInRegex: these are the characters being escaped
  s.replace(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/g, (c) => {
    const code = c.charCodeAt(0);
    return code < 0x100 ? `\\x${code.toString(16).padStart(2, '0')}` : `\\u${code.toString(16)}`;
  });

/** One printable line of at most MAX_MESSAGE_CHARS characters, saying how long it was when cut. */
export function oneLine(message: string): string {
  const s = escapeControl(message);
  if (s.length <= MAX_MESSAGE_CHARS) return s;
  const tail = `... (${s.length} characters)`;
  return s.slice(0, MAX_MESSAGE_CHARS - tail.length) + tail;
}

/** Whether two paths name the same file (through links, or an existing file's identity). */
export function sameFile(a: string, b: string): boolean {
  if (resolve(a) === resolve(b)) return true;
  try {
    const sa = statSync(a),
      sb = statSync(b);
    return sa.dev === sb.dev && sa.ino === sb.ino;
  } catch {
    try {
      return realpathSync(a) === resolve(b);
    } catch {
      return false;
    }
  }
}

let serial = 0;

function writeAll(fd: number, bytes: Uint8Array, position: number | null): void {
  for (let off = 0; off < bytes.length; ) {
    const n = Math.min(bytes.length - off, 1 << 24);
    off += writeSync(fd, bytes, off, n, position === null ? null : position + off);
  }
}

/**
 * A file written through a temporary file beside `path`, chunk by chunk as an export streams;
 * commit() renames it over `path`, abort() removes it. A full disk or a crash leaves the old
 * file as it was and no partial file behind. Errors carry the system's code.
 */
export class AtomicFile implements SeekableSink {
  private readonly tmp: string;
  private fd: number | undefined;

  constructor(readonly path: string) {
    this.tmp = join(dirname(path), `.${basename(path)}.${process.pid}.${serial++}.tmp`);
    this.fd = openSync(this.tmp, 'wx');
  }

  private open(): number {
    if (this.fd === undefined) throw new Error(`${this.path} is already closed`);
    return this.fd;
  }

  write(chunk: Uint8Array): void {
    writeAll(this.open(), chunk, null);
  }

  writeAt(position: number, bytes: Uint8Array): void {
    writeAll(this.open(), bytes, position);
  }

  commit(): void {
    const fd = this.open();
    fsyncSync(fd);
    closeSync(fd);
    this.fd = undefined;
    renameSync(this.tmp, this.path);
  }

  abort(): void {
    if (this.fd !== undefined) closeSync(this.fd);
    this.fd = undefined;
    rmSync(this.tmp, { force: true });
  }
}

/** Writes `fill`'s output to `path` whole or not at all (see AtomicFile); throws with the system's code. */
export function streamFileAtomic(path: string, fill: (sink: AtomicFile) => void): void {
  const f = new AtomicFile(path);
  try {
    fill(f);
    f.commit();
  } catch (e) {
    f.abort();
    throw e;
  }
}

/** Writes bytes to `path` whole or not at all (see AtomicFile). */
export function writeFileAtomic(path: string, bytes: Uint8Array | string): void {
  streamFileAtomic(path, (f) => f.write(typeof bytes === 'string' ? Buffer.from(bytes) : bytes));
}

/** Thrown by the stdout sink once the reader has gone away: the export stops there, quietly. */
export class ClosedPipe extends Error {
  override name = 'ClosedPipe';
}

/** Standard output as a sink: each chunk copied out as it comes (a pipe on Linux takes it at once). */
export const stdoutSink: ByteSink = {
  write(chunk) {
    if (process.stdout.destroyed) throw new ClosedPipe('stdout was closed');
    process.stdout.write(Buffer.from(chunk));
  },
};

/**
 * A seekable sink for standard output (Alembic writes its header last): the file goes to a
 * private temporary file, then out in chunks, and the temporary file is removed.
 */
export function throughTemporaryFile(fill: (sink: SeekableSink) => void, out: ByteSink): void {
  const dir = mkdtempSync(join(tmpdir(), 'hairsketch-'));
  try {
    const path = join(dir, 'out');
    streamFileAtomic(path, fill);
    const fd = openSync(path, 'r');
    try {
      const buf = new Uint8Array(1 << 20);
      for (let n = readSync(fd, buf); n > 0; n = readSync(fd, buf)) out.write(buf.subarray(0, n));
    } finally {
      closeSync(fd);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** A closed pipe on stdout (`| head`) ends the command quietly instead of with a stack trace. */
let quiet = false;
export function quietOnClosedPipe(): void {
  if (quiet) return;
  quiet = true;
  process.stdout.on('error', (e: NodeJS.ErrnoException) => {
    if (e.code === 'EPIPE') process.exit(process.exitCode ?? 0);
    throw e;
  });
}
