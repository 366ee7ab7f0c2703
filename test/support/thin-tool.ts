// A tool that is not built in, written the way docs/architecture.md says a new tool is written:
// an eraser scribble thins the clusters under its start to half their density.
import { withChanges } from '../../src/core/hair/cluster.ts';
import { mapClusters } from '../../src/core/hair/hairstyle.ts';
import { defineTool, unchanged } from '../../src/core/tools/tool.ts';

export const thinTool = defineTool({
  name: 'thin',
  when: [
    {
      gestures: ['scribble'],
      end: 'eraser',
      levels: [1, 2, 3],
      startsOn: 'hair',
      says: 'eraser, scribble: halve the density (1 closest, 2 all on the ray, 3 clusters rooted under the start)',
    },
  ],
  cursor: 'cut',
  apply(style, _stroke, targets) {
    const ids = new Set(targets.clusters.map((c) => c.id));
    if (ids.size === 0) return unchanged(style, 'thin: start the scribble on hair');
    return {
      style: mapClusters(style, (c) =>
        ids.has(c.id) && c.density > 0 ? withChanges(c, { density: c.density / 2 }) : undefined,
      ),
    };
  },
});
