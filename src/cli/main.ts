// hairsketch command line: replay | export | info. Each subcommand lives in its own file.
import { exportCommand } from './export.ts';
import { infoCommand } from './info.ts';
import { oneLine, quietOnClosedPipe } from './output.ts';
import { replayCommand } from './replay.ts';

const COMMANDS: Record<string, (args: string[]) => Promise<number>> = {
  replay: replayCommand,
  export: exportCommand,
  info: infoCommand,
};

export async function main(argv: string[]): Promise<number> {
  quietOnClosedPipe();
  const [cmd, ...rest] = argv;
  if (!cmd || cmd === '--help' || cmd === '-h') {
    process.stdout.write('usage: hairsketch <replay|export|info> ...\n');
    return cmd ? 0 : 2;
  }
  const run = COMMANDS[cmd];
  if (run) return run(rest);
  process.stderr.write(`${oneLine(`hairsketch: unknown command '${cmd}'`)}\n`);
  return 2;
}
