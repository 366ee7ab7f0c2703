// Runs the command line in this process (faster than a child), capturing what it prints.
import { main } from '../../src/cli/main.ts';

export async function runCli(...args: string[]): Promise<{ code: number; err: string; out: string }> {
  const err: string[] = [],
    out: string[] = [];
  const e = process.stderr.write.bind(process.stderr),
    o = process.stdout.write.bind(process.stdout);
  process.stderr.write = ((s: string) => err.push(String(s)) > 0) as typeof process.stderr.write;
  process.stdout.write = ((s: string) => out.push(String(s)) > 0) as typeof process.stdout.write;
  try {
    return { code: await main(args), err: err.join(''), out: out.join('') };
  } finally {
    process.stderr.write = e;
    process.stdout.write = o;
  }
}
