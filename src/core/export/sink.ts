// Where an export's bytes go, a chunk at a time, so a large hairstyle's file never has to be
// held whole: the command line hands a file, the page and the tests collect the chunks.

/** Takes the file's bytes in order. A chunk is only valid during the call: copy it to keep it. */
export interface ByteSink {
  write(chunk: Uint8Array): void;
}

/** A sink that can also overwrite bytes it already took (Alembic names its root position last). */
export interface SeekableSink extends ByteSink {
  writeAt(position: number, bytes: Uint8Array): void;
}

/** Keeps every chunk: the whole file as parts (for a Blob) or as one array. */
export class MemorySink implements SeekableSink {
  readonly parts: Uint8Array[] = [];
  private size = 0;

  get length(): number {
    return this.size;
  }

  write(chunk: Uint8Array): void {
    if (chunk.length === 0) return;
    this.parts.push(chunk.slice());
    this.size += chunk.length;
  }

  writeAt(position: number, bytes: Uint8Array): void {
    if (position < 0 || position + bytes.length > this.size)
      throw new RangeError(`cannot overwrite bytes ${position}..${position + bytes.length} of ${this.size}`);
    let start = 0;
    for (const p of this.parts) {
      const end = start + p.length;
      // the overlap of [position, position + bytes.length) with this part
      const from = Math.max(position, start),
        to = Math.min(position + bytes.length, end);
      if (from < to) p.set(bytes.subarray(from - position, to - position), from - start);
      start = end;
      if (start >= position + bytes.length) break;
    }
  }

  /** The parts joined into one array. */
  bytes(): Uint8Array {
    if (this.parts.length === 1) return this.parts[0]!;
    const out = new Uint8Array(this.size);
    let o = 0;
    for (const p of this.parts) {
      out.set(p, o);
      o += p.length;
    }
    return out;
  }
}
