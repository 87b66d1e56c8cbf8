// End-to-end test of the operator console: a naoxcs-server (sim backend when it is built in),
// a naoxcs-client console on it over DDS, and the page in headless Chromium driven by Playwright.
//
//   node console_e2e.mjs --bin DIR --shots DIR [--backend sim|mock]
//
// Every wait is bounded and says what it waited for; exit code 0 passes, 1 fails.
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, mkdirSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
const bin = args.bin;
const shots = process.env.NAOXCS_CONSOLE_SHOTS || args.shots;
// The sim backend when this build has it, else the mock (plain frames, no red target).
const backend = args.backend && args.backend !== 'auto' ? args.backend :
  (execFileSync(join(bin, 'naoxcs-server'), ['--help']).toString().match(/^\s*sim\b/m) ? 'sim' : 'mock');
const scale = Number(process.env.NAOXCS_E2E_TIME_SCALE || '1');  // sanitizer builds are slower
if (shots) mkdirSync(shots, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'naoxcs-console-e2e-'));
const children = [];
let failures = 0;

function log(...m) { console.log('[e2e]', ...m); }
function check(ok, what) {
  if (ok) { log('ok  -', what); } else { failures++; console.error('[e2e] FAIL -', what); }
}

function start(name, argv, env) {
  const child = spawn(argv[0], argv.slice(1), { env: { ...process.env, ...env }, stdio: ['pipe', 'pipe', 'pipe'] });
  child.output = '';
  child.stdout.on('data', (d) => { child.output += d; });
  child.stderr.on('data', (d) => { child.output += d; });
  child.on('exit', (code, signal) => { child.exited = { code, signal }; });
  child.label = name;
  children.push(child);
  return child;
}

async function waitFor(what, probe, ms) {
  const deadline = Date.now() + ms * scale;
  let last;
  while (Date.now() < deadline) {
    try { last = await probe(); if (last) return last; } catch (e) { last = e.message; }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`timed out after ${ms * scale} ms waiting for ${what} (last: ${last})`);
}

async function main() {
  const env = {
    NAOXCS_DDS_TAG: `console-e2e-${process.pid}`,
    NAOXCS_DOMAIN: String(100 + (process.pid % 100)),
  };
  const server = start('naoxcs-server', [join(bin, 'naoxcs-server'), '--backend', backend, '--seed', '7',
                                         ...(backend === 'sim' ? ['--scenario', 'two-left'] : [])], env);
  const client = start('naoxcs-client', [join(bin, 'naoxcs-client'), 'console', '--port', '0', '--json',
                                         '--seed', '7', '--step-delay-ms', '15',
                                         '--population-dir', join(work, 'populations')], env);
  const url = await waitFor('the console to print its URL', () => {
    if (client.exited) throw new Error(`naoxcs-client exited ${JSON.stringify(client.exited)}:\n${client.output}`);
    if (server.exited) throw new Error(`naoxcs-server exited ${JSON.stringify(server.exited)}:\n${server.output}`);
    const line = client.output.split('\n').find((l) => l.startsWith('{"'));
    return line ? JSON.parse(line).url : null;
  }, 20000);
  log('console at', url);

  const context = await chromium.launchPersistentContext(join(work, 'profile'), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1500, height: 1000 },
  });
  const page = await context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  const text = async (id) => (await page.textContent('#' + id)).trim();
  const number = async (id) => Number(await text(id));

  // Connected to the server, and the backend named.
  await waitFor('the page to show the server connected', async () => (await text('server-state')) === 'connected', 10000);
  check((await text('backend')) === backend, `the page names the backend (${await text('backend')})`);

  // Frames arrive: one step makes one, and the live view shows a decoded image.
  await page.click('#step');
  await waitFor('frames to arrive', async () => (await number('frames-seen')) > 0, 10000);
  await waitFor('the camera image to decode', () => page.$eval('#camera', (img) => img.naturalWidth > 0), 10000);
  // The bits come with the state the page polls, which can lag the frame stream by a poll period.
  const bits = await waitFor('the 9 bits of the step', async () => {
    const b = await text('bits');
    return /^[01]{9}/.test(b) ? b : null;
  }, 10000).catch((e) => e.message);
  check(/^[01]{9}/.test(bits), `the 9 bits are shown (${bits})`);

  // Learning: the trial counter and the plots move.
  await page.click('#start');
  await waitFor('three trials to finish', async () =>
    page.evaluate(() => window.naoxcsPlots.steps.data[0].length >= 3), 60000);
  const trial = await number('trial-number');
  check(trial >= 3, `the trial counter moved (${trial})`);
  check((await text('run-state')) === 'running', 'the run state says running');
  check(await page.evaluate(() => window.naoxcsPlots.population.data[0].length >= 3), 'the population plot has points');
  await waitFor('population rows', async () => (await page.$$('#population-table tbody tr')).length > 0, 10000);
  if (shots) await page.screenshot({ path: join(shots, 'console-learning.png'), fullPage: true });

  // A live learning-rate change.
  await page.fill('#beta_p', '0.8');
  await page.click('#apply-rates');
  await waitFor('beta_p 0.8 in the state', async () => (await text('rates-now')).startsWith('(0.8,'), 5000);

  // An environment change, applied by the sim (or, on the mock, reported as it comes back).
  if (backend === 'sim') {
    await page.selectOption('#scenario', 'three-right').catch(() => page.fill('#scenario-name', 'three-right'));
    await page.click('#apply-scenario');
    await waitFor('the change to be applied', async () =>
      (await page.getAttribute('#env-last', 'data-outcome')) === 'applied', 10000);
    check((await text('env-last')).includes('three-right'), `the page shows the change (${await text('env-last')})`);
  } else {
    const answer = await page.evaluate(async () => (await fetch('api/command/change', {
      method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ kind: 'rotate-body', yaw_rad: 0.5 }) })).status);
    await waitFor('the change outcome on the page', async () => (await page.getAttribute('#env-last', 'data-outcome')), 10000);
    check([200, 422].includes(answer), `the mock answers the change (${answer}): ${await text('env-last')}`);
  }

  // Save the population, then load it back.
  await page.click('#pause');
  await waitFor('paused', async () => (await text('run-state')) === 'paused', 10000);
  await page.fill('#save-name', 'e2e.xcs');
  await page.click('#save');
  await waitFor('the save message', async () => (await text('message')).startsWith('saved'), 10000);
  const saved = Number((await text('message')).match(/saved (\d+)/)[1]);
  check(saved > 0, `saved ${saved} classifiers`);
  await waitFor('the file in the load list', async () =>
    (await page.$$eval('#load-name option', (o) => o.map((x) => x.value))).includes('e2e.xcs'), 5000);
  await page.selectOption('#load-name', 'e2e.xcs');
  await page.click('#load');
  await waitFor('the load message', async () => (await text('message')).startsWith('loaded'), 10000);
  check((await text('message')).includes(`loaded ${saved} classifiers`), `loaded back: ${await text('message')}`);
  await page.fill('#save-name', 'e2e.xcs');
  await page.click('#save');
  await waitFor('the refusal to overwrite', async () => (await text('message')).includes('exists'), 5000);
  check(await page.$eval('#message', (m) => m.classList.contains('error')), 'a refused save is shown as an error');

  // Emergency stop while running: halted at once, nothing moves until released.
  await page.click('#start');
  await waitFor('running again', async () => (await text('run-state')) === 'running', 5000);
  await page.click('#estop');
  await waitFor('halted', async () => (await text('run-state')) === 'halted', 5000);
  const stepsAtHalt = await number('steps-total');
  await page.waitForTimeout(500);
  check((await number('steps-total')) === stepsAtHalt, 'no step runs after the emergency stop');
  check(await page.isVisible('#release'), 'the release button is offered');
  if (shots) await page.screenshot({ path: join(shots, 'console-halted.png'), fullPage: true });
  await page.click('#start');
  await waitFor('the refusal to start while halted', async () => (await text('message')).includes('emergency stop'), 5000);
  await page.click('#release');
  await waitFor('paused after release', async () => (await text('run-state')) === 'paused', 5000);

  // The red-mask view.
  await page.check('#mask-toggle');
  await page.click('#step');
  await waitFor('the mask image to decode', () => page.$eval('#camera', (img) => img.naturalWidth > 0 && img.src.includes('mask=1')), 10000);
  if (shots) await page.screenshot({ path: join(shots, 'console-mask.png'), clip: { x: 0, y: 0, width: 1500, height: 560 } });

  check(pageErrors.length === 0, `no script errors on the page (${pageErrors.join('; ')})`);
  await context.close();
}

function cleanup() {
  for (const c of children) if (!c.exited) c.kill('SIGTERM');
}

try {
  await main();
} catch (e) {
  failures++;
  console.error('[e2e] FAIL -', e.message);
  for (const c of children) console.error(`--- ${c.label} output ---\n${c.output.slice(-4000)}`);
} finally {
  cleanup();
  await new Promise((r) => setTimeout(r, 300));
  for (const c of children) if (!c.exited) c.kill('SIGKILL');
  rmSync(work, { recursive: true, force: true });
}
console.log(`${failures === 0 ? 1 : 0} passed, ${failures === 0 ? 0 : 1} failed`);
process.exit(failures === 0 ? 0 : 1);
