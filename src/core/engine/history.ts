// Undo and redo over snapshots. Hairstyles are immutable values sharing unchanged clusters, so a
// snapshot costs one array of references; every change the engine makes is one step.
export const HISTORY_LIMIT = 500;

export class History<T> {
  private past: T[] = [];
  private future: T[] = [];
  private current: T;

  constructor(
    initial: T,
    private readonly limit = HISTORY_LIMIT,
  ) {
    this.current = initial;
  }

  get present(): T {
    return this.current;
  }
  get canUndo(): boolean {
    return this.past.length > 0;
  }
  get canRedo(): boolean {
    return this.future.length > 0;
  }
  get depth(): { undo: number; redo: number } {
    return { undo: this.past.length, redo: this.future.length };
  }

  /** Records a new state as one step (the same value is no step) and forgets the redo branch. */
  push(next: T): boolean {
    if (next === this.current) return false;
    this.past.push(this.current);
    if (this.past.length > this.limit) this.past.shift();
    this.current = next;
    this.future = [];
    return true;
  }

  /** Every step, for autosave: past and future each end with the step nearest the present. */
  snapshot(): { past: readonly T[]; present: T; future: readonly T[] } {
    return { past: this.past.slice(), present: this.current, future: this.future.slice() };
  }

  /** Puts back a snapshot (an autosaved session), trimmed to the limit. */
  restore(s: { past: readonly T[]; present: T; future: readonly T[] }): void {
    this.past = s.past.slice(-this.limit);
    this.current = s.present;
    this.future = s.future.slice(-this.limit);
  }

  undo(): boolean {
    const prev = this.past.pop();
    if (prev === undefined) return false;
    this.future.push(this.current);
    this.current = prev;
    return true;
  }

  redo(): boolean {
    const next = this.future.pop();
    if (next === undefined) return false;
    this.past.push(this.current);
    this.current = next;
    return true;
  }
}
