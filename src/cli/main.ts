// hairsketch command line: replay | export | info. Each subcommand lives in its own file.
export async function main(argv: string[]): Promise<number> {
  const [cmd] = argv;
  if (!cmd || cmd === '--help' || cmd === '-h') {
    process.stdout.write('usage: hairsketch <replay|export|info> ...\n');
    return cmd ? 0 : 2;
  }
  if (cmd === 'export') return (await import('./export.ts')).exportCommand(argv.slice(1));
  if (cmd === 'info') return (await import('./info.ts')).infoCommand(argv.slice(1));
  process.stderr.write(`hairsketch: unknown command '${cmd}'\n`);
  return 2;
}
