#!/usr/bin/env node
// The command-line tool runs the same TypeScript core as the app, through tsx.
import { tsImport } from 'tsx/esm/api';

const { main } = await tsImport('../src/cli/main.ts', import.meta.url);
process.exitCode = await main(process.argv.slice(2));
