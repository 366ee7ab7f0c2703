// A tool that is not built in, written the way docs/architecture.md walks through adding one: an
// eraser double tap on a lock makes it 1 cm shorter. `naiveShortenTool` is the first try, on a
// plain eraser tap, which the grammar check refuses: that tap is the first half of copying.
import { mapClusters } from '../../src/core/hair/hairstyle.ts';
import { trimBy } from '../../src/core/hair/trim.ts';
import { defineTool, type Tool, unchanged } from '../../src/core/tools/tool.ts';

/** How much one double tap takes off. */
export const SHORTEN_CM = 1;

export const shortenTool = defineTool({
  name: 'shorten',
  when: [
    {
      gestures: ['tap'],
      end: 'eraser',
      levels: [1, 2],
      after: 'tap',
      startsOn: 'hair',
      says: 'eraser, double tap on a cluster: 1 cm shorter (1 closest, 2 all on the ray)',
    },
  ],
  cursor: 'cut',
  apply(style, _stroke, targets, ctx) {
    const ids = new Set(targets.clusters.map((c) => c.id));
    if (ids.size === 0) return unchanged(style, 'shorten: double tap on a cluster');
    return { style: mapClusters(style, (c) => (ids.has(c.id) ? trimBy(c, SHORTEN_CM, ctx.field) : undefined)) };
  },
});

/** The same tool on a single eraser tap: it would shorten every copy's source. */
export const naiveShortenTool: Tool = {
  ...shortenTool,
  when: shortenTool.when.map(({ after: _, ...w }) => w),
};
