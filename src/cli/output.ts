// How the command line writes: files appear whole or not at all, messages are one short line
// of printable text whatever a file put into them.
import { closeSync, fsyncSync, openSync, realpathSync, renameSync, rmSync, statSync, writeSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';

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

/**
 * Writes bytes to a temporary file beside `path`, then renames it over `path`: a full disk or a
 * crash leaves the old file as it was and no partial file behind. Throws with the system's code.
 */
export function writeFileAtomic(path: string, bytes: Uint8Array | string): void {
  const tmp = join(dirname(path), `.${basename(path)}.${process.pid}.${serial++}.tmp`);
  let fd: number | undefined;
  try {
    fd = openSync(tmp, 'wx');
    const data = typeof bytes === 'string' ? Buffer.from(bytes) : bytes;
    for (let off = 0; off < data.length; ) off += writeSync(fd, data, off, Math.min(data.length - off, 1 << 24));
    fsyncSync(fd);
    closeSync(fd);
    fd = undefined;
    renameSync(tmp, path);
  } catch (e) {
    if (fd !== undefined) closeSync(fd);
    rmSync(tmp, { force: true });
    throw e;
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
