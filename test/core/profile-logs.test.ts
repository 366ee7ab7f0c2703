// Old work stays valid: every recorded session log replays, under the profile it names, to the
// bytes pinned when it was made (its project, its undo history and every strand it grows, fill
// included). The logs stand for each release's settings; scripts/record-profile-logs.ts made them.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { ROOT } from '../support/paths.ts';
import { logDigests } from '../support/log-digests.ts';

const pinned = JSON.parse(readFileSync(resolve(ROOT, 'test', 'fixtures', 'logs', 'digests.json'), 'utf8')) as Record<
  string,
  ReturnType<typeof logDigests>
>;

describe('recorded session logs', () => {
  it('cover every profile a log can name', () => {
    expect(Object.keys(pinned).length).toBeGreaterThanOrEqual(14);
  });
  for (const [file, want] of Object.entries(pinned))
    it(`${file} replays to its pinned bytes`, () => {
      expect(logDigests(readFileSync(resolve(ROOT, file), 'utf8'))).toEqual(want);
    });
});
