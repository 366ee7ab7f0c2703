// `npm start` as a newcomer runs it: it prints the local URL, serves the page, and neither opens
// a browser nor prints anything that looks like an error, with or without a desktop.
import { spawn } from 'node:child_process';
import { chmodSync, existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '..');

function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      s.close(() => ok(typeof a === 'object' && a ? a.port : 0));
    });
  });
}

/** Runs `npm start` until it has served the page once; returns everything it printed. */
async function start(env: NodeJS.ProcessEnv): Promise<{ out: string; url: string; status: number }> {
  const port = await freePort();
  const child = spawn('npm', ['start', '--', '--port', String(port), '--strictPort'], {
    cwd: root,
    // no colours, so the output reads as plain text
    env: { ...env, NO_COLOR: '1', FORCE_COLOR: '0' },
    detached: true,
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  child.stdout.on('data', (d) => (out += d));
  child.stderr.on('data', (d) => (out += d));
  try {
    const url = await new Promise<string>((ok, fail) => {
      const tick = setInterval(() => {
        const m = /Local:\s+(http:\/\/\S+)/.exec(out);
        if (m) {
          clearInterval(tick);
          ok(m[1]!);
        }
      }, 100);
      child.once('exit', (code) => {
        clearInterval(tick);
        fail(new Error(`npm start exited (${code}) before printing a URL:\n${out}`));
      });
    });
    const status = (await fetch(url)).status;
    // give a browser opener (if anything tried one) time to fail and print
    await new Promise((r) => setTimeout(r, 1500));
    return { out, url, status };
  } finally {
    if (child.pid) process.kill(-child.pid, 'SIGTERM');
  }
}

it('without a desktop: prints the URL, serves the page, prints no error', async () => {
  const env = { ...process.env, DISPLAY: '', WAYLAND_DISPLAY: '', BROWSER: '' };
  const r = await start(env);
  expect(r.url).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/$/);
  expect(r.status).toBe(200);
  expect(r.out).not.toMatch(/error|ENOENT|xdg-open|spawn/i);
});

it('with a desktop: still does not open a browser', async () => {
  // a desktop's opener that leaves a mark when it is called
  const bin = mkdtempSync(join(tmpdir(), 'hairsketch-opener-'));
  const mark = join(bin, 'opened');
  for (const name of ['xdg-open', 'open', 'sensible-browser']) {
    const p = join(bin, name);
    writeFileSync(p, `#!/bin/sh\necho "$@" > "${mark}"\n`);
    chmodSync(p, 0o755);
  }
  const env = { ...process.env, DISPLAY: ':0', PATH: `${bin}:${process.env.PATH}` };
  const r = await start(env);
  expect(r.status).toBe(200);
  expect(r.out).not.toMatch(/error|ENOENT|xdg-open|spawn/i);
  expect(existsSync(mark)).toBe(false);
});
