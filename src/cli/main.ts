// hairsketch command line: replay | export | info | import. Each subcommand lives in its own file.
import { exportCommand } from './export.ts';
import { importCommand } from './import.ts';
import { infoCommand } from './info.ts';
import { oneLine, quietOnClosedPipe } from './output.ts';
import { replayCommand } from './replay.ts';

const COMMANDS: Record<string, (args: string[]) => Promise<number>> = {
  replay: replayCommand,
  export: exportCommand,
  info: infoCommand,
  import: importCommand,
};

export async function main(argv: string[]): Promise<number> {
  quietOnClosedPipe();
  const [cmd, ...rest] = argv;
  if (!cmd || cmd === '--help' || cmd === '-h') {
    process.stdout.write('usage: hairsketch <replay|export|info|import> ...\n');
    return cmd ? 0 : 2;
  }
  const run = COMMANDS[cmd];
  if (run) return run(rest);
  process.stderr.write(`${oneLine(`hairsketch: unknown command '${cmd}'`)}\n`);
  return 2;
}
