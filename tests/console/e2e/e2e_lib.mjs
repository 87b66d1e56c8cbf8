// What the console's browser tests share: arguments, checks, child processes, bounded waits and
// Debian's headless Chromium.
import { spawn } from 'node:child_process';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

export const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
export const scale = Number(process.env.NAOXCS_E2E_TIME_SCALE || '1');  // sanitizer builds are slower
export const children = [];
let failures = 0;

export function log(...m) { console.log('[e2e]', ...m); }
export function check(ok, what) {
  if (ok) { log('ok  -', what); } else { failures++; console.error('[e2e] FAIL -', what); }
}

export function start(name, argv, env) {
  const child = spawn(argv[0], argv.slice(1), { env: { ...process.env, ...env }, stdio: ['pipe', 'pipe', 'pipe'] });
  child.output = '';
  child.stdout.on('data', (d) => { child.output += d; });
  child.stderr.on('data', (d) => { child.output += d; });
  child.on('exit', (code, signal) => { child.exited = { code, signal }; });
  child.label = name;
  children.push(child);
  return child;
}

// Deadlines run on the monotonic clock: a wall-clock step must neither end a wait early nor
// stretch it.
export async function waitFor(what, probe, ms) {
  const deadline = performance.now() + ms * scale;
  let last;
  while (performance.now() < deadline) {
    try { last = await probe(); if (last) return last; } catch (e) { last = e.message; }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`timed out after ${ms * scale} ms waiting for ${what} (last: ${last})`);
}

// Like waitFor, for probes that answer true or the reason they are not there yet; answers true
// or the timeout with the last reason.
export async function waitForTrue(what, probe, ms) {
  let reason = '';
  return waitFor(what, async () => {
    const r = await probe();
    if (r === true) return true;
    reason = r;
    return false;
  }, ms).catch((e) => `${e.message.replace(/ \(last: .*\)$/, '')}: ${reason}`);
}

// The URL a console started with --json prints.
export async function consoleUrl(client) {
  return waitFor('the console to print its URL', () => {
    if (client.exited) throw new Error(`naoxcs-client exited ${JSON.stringify(client.exited)}:\n${client.output}`);
    const line = client.output.split('\n').find((l) => l.startsWith('{"'));
    return line ? JSON.parse(line).url : null;
  }, 20000);
}

export async function launchBrowser(profileDir, viewport = { width: 1500, height: 1000 }) {
  return chromium.launchPersistentContext(join(profileDir, 'profile'), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport,
  });
}

// Runs `main`, then ends the children; exits 0 when every check passed.
export async function run(main, cleanup = () => {}) {
  try {
    await main();
  } catch (e) {
    failures++;
    console.error('[e2e] FAIL -', e.message);
    for (const c of children) console.error(`--- ${c.label} output ---\n${c.output.slice(-4000)}`);
  } finally {
    for (const c of children) if (!c.exited) c.kill('SIGTERM');
    await new Promise((r) => setTimeout(r, 300));
    for (const c of children) if (!c.exited) c.kill('SIGKILL');
    cleanup();
  }
  console.log(`${failures === 0 ? 1 : 0} passed, ${failures === 0 ? 0 : 1} failed`);
  process.exit(failures === 0 ? 0 : 1);
}
