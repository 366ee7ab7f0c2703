// Paths the tests read: the repository, its test fixtures, and the optional shared head meshes.
import { resolve } from 'node:path';

export const ROOT = resolve(import.meta.dirname, '..', '..');
export const FIXTURES = resolve(ROOT, 'test', 'fixtures');
/** Real head meshes made by others, beside the checkout; tests that need them skip without them. */
export const HEADS = resolve(ROOT, '..', 'shared', 'fixtures', 'heads');
