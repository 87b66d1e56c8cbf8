// End-to-end test of the operator console: a naoxcs-server (sim backend when it is built in),
// a naoxcs-client console on it over DDS, and the page in headless Chromium driven by Playwright.
//
//   node console_e2e.mjs --bin DIR --shots DIR [--backend sim|mock]
//
// Every wait is bounded and says what it waited for; exit code 0 passes, 1 fails.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, mkdirSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { args, check, consoleUrl, launchBrowser, log, run, scale, start, waitFor, waitForTrue }
  from './e2e_lib.mjs';

const bin = args.bin;
const shots = process.env.NAOXCS_CONSOLE_SHOTS || args.shots;
// The sim backend when this build has it, else the mock (plain frames, no red target).
const backend = args.backend && args.backend !== 'auto' ? args.backend :
  (execFileSync(join(bin, 'naoxcs-server'), ['--help']).toString().match(/^\s*sim\b/m) ? 'sim' : 'mock');
if (shots) mkdirSync(shots, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'naoxcs-console-e2e-'));

// Whether the image on `p`'s screen is, pixel for pixel, the newest frame the console serves.
async function shownIsCurrent(p) {
  return p.evaluate(async () => {
    const img = document.getElementById('camera');
    if (!img.naturalWidth) return 'no image on screen';
    const res = await fetch('api/frame.jpg', { cache: 'no-store' });
    if (!res.ok) return `frame.jpg answered ${res.status}`;
    const newest = await createImageBitmap(await res.blob());
    const pixels = (source) => {
      const c = document.createElement('canvas');
      c.width = newest.width; c.height = newest.height;
      const g = c.getContext('2d');
      g.drawImage(source, 0, 0, c.width, c.height);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const a = pixels(img), b = pixels(newest);
    let differ = 0;
    for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) ++differ;
    return differ === 0 ? true : `${differ} of ${a.length} values differ`;
  });
}

// Whether the overlay shows the 9 bits of the newest frame, as /api/state encodes it.
async function overlayIsCurrent(p) {
  return p.evaluate(async () => {
    const s = await (await fetch('api/state', { cache: 'no-store' })).json();
    const drawn = document.getElementById('grid').dataset.bits;
    if (!s.frame || !/^[01]{9}$/.test(s.frame.bits || '')) return `the state has no frame bits`;
    return drawn === s.frame.bits ? true : `overlay ${drawn}, frame ${s.frame.seq} is ${s.frame.bits}`;
  });
}

async function main() {
  const env = {
    NAOXCS_DDS_TAG: `console-e2e-${process.pid}`,
    NAOXCS_DOMAIN: String(100 + (process.pid % 100)),
  };
  // The console first, the robot later: it comes up at once, "waiting for the robot", outlives
  // its connect timeout (2 s here) and connects when a server appears.
  const connectTimeoutMs = 2000 * scale;
  const client = start('naoxcs-client', [join(bin, 'naoxcs-client'), 'console', '--port', '0', '--json',
                                         '--seed', '7', '--step-delay-ms', '15',
                                         '--connect-timeout-ms', String(connectTimeoutMs),
                                         '--population-dir', join(work, 'populations')], env);
  const url = await consoleUrl(client);  // with no server running
  log('console at', url);

  const context = await launchBrowser(work);
  const page = await context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  const text = async (id) => (await page.textContent('#' + id)).trim();
  const number = async (id) => Number(await text(id));

  const waiting = await waitFor('the page to say it waits for the robot', async () =>
    (await page.$eval('#connection', (b) => b.classList.contains('waiting'))) &&
    (await text('server-state')) === 'waiting for the robot', 10000).catch((e) => e.message);
  check(waiting === true, `with no server the badge says so (${waiting}: ${await text('server-state')})`);
  const stateWaiting = await page.evaluate(async () => (await (await fetch('api/state', { cache: 'no-store' })).json()).connection.server);
  check(stateWaiting === 'waiting', `/api/state says waiting (${stateWaiting})`);
  // One connect timeout passes without a server: the console says so in its log and stays up.
  const retried = await waitFor('the console to give up its first attempt', () => {
    if (client.exited) throw new Error(`naoxcs-client exited ${JSON.stringify(client.exited)}`);
    return client.output.includes('waiting for the robot:');
  }, connectTimeoutMs + 10000).catch((e) => e.message);
  check(retried === true && !client.exited, `the console outlives its connect timeout (${retried})`);
  check((await text('server-state')) === 'waiting for the robot', `still waiting (${await text('server-state')})`);

  const server = start('naoxcs-server', [join(bin, 'naoxcs-server'), '--backend', backend, '--seed', '7',
                                         ...(backend === 'sim' ? ['--scenario', 'two-left'] : [])], env);

  // Connected to the server, and the backend named.
  await waitFor('the page to show the server connected', async () => {
    if (server.exited) throw new Error(`naoxcs-server exited ${JSON.stringify(server.exited)}:\n${server.output}`);
    return (await text('server-state')) === 'connected';
  }, 30000);
  check((await text('backend')) === backend, `the page names the backend (${await text('backend')})`);

  // The world the server runs: its scenario on the page and in /api/state, and the scenario
  // dropdown starts at it (the mock has no scenario: the page claims none).
  const scenarioNow = backend === 'sim' ? 'two-left' : '';
  const worldShown = await waitFor('the world on the page', async () =>
    (await text('world')) === (scenarioNow || 'unknown'), 10000).catch((e) => e.message);
  check(worldShown === true, `the page shows the world (${worldShown}: ${await text('world')})`);
  const worldState = await page.evaluate(async () => (await (await fetch('api/state', { cache: 'no-store' })).json()).world);
  check(worldState && worldState.scenario === scenarioNow && worldState.photo === false,
        `/api/state names the world (${JSON.stringify(worldState)})`);
  if (backend === 'sim') {
    check((await page.$eval('#scenario', (s) => s.value)) === scenarioNow,
          `the scenario dropdown starts at the current one (${await page.$eval('#scenario', (s) => s.value)})`);
  }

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

  // The live view is current: after each manual move the image on screen is the newest frame
  // (pixel for pixel the JPEG /api/frame.jpg serves) before the next move is sent, and the 3x3
  // overlay is that frame's encoding. Nothing else moves the head while paused (a lockstep sim
  // makes a frame only when commanded), so each wait ends only when the page caught up.
  for (const direction of ['left', 'up', 'right']) {
    const answer = await page.evaluate(async (d) => (await fetch('api/command/head-step', {
      method: 'POST', body: JSON.stringify({ direction: d }),
      headers: { 'Content-Type': 'application/json',
                 'X-Naoxcs-Token': (document.querySelector('meta[name="naoxcs-token"]')?.content ?? '') },
    })).status, direction);
    check(answer === 200, `the manual move ${direction} is answered (${answer})`);
    const shown = await waitForTrue(`the frame answering the move ${direction} on screen`,
      () => shownIsCurrent(page), 5000);
    check(shown === true, `the image on screen is the newest frame after the move ${direction} (${shown})`);
    const overlay = await waitForTrue(`the overlay to be the encoding of the frame after ${direction}`,
      () => overlayIsCurrent(page), 5000);
    check(overlay === true, `the overlay is the shown frame's encoding after ${direction} (${overlay})`);
  }
  // A page opened while paused shows the current frame at once (not black until the next one).
  const second = await context.newPage();
  const opened = performance.now();
  await second.goto(url, { waitUntil: 'domcontentloaded' });
  const current = await waitForTrue('a page opened while paused to show the current frame',
    () => shownIsCurrent(second), 5000);
  check(current === true, `a page opened while paused shows the current frame (${current}; ` +
        `src ${await second.$eval('#camera', (i) => i.src).catch((e) => e.message)}; ` +
        `${Math.round(performance.now() - opened)} ms after opening, the issue asks for 500)`);
  await second.close();
  // Frames stop while paused: the page says how old the one on screen is.
  const stale = await waitFor('the stale-frame indicator', async () =>
    page.$eval('#frame-age-box', (b) => b.classList.contains('stale')), 5000).catch((e) => e.message);
  check(stale === true, `the frame age is shown as stale while no frame comes (${stale}: ` +
        `${await page.textContent('#frame-age').catch(() => 'no #frame-age')})`);

  // Learning: the trial counter and the plots move.
  await page.click('#start');
  await waitFor('three trials to finish', async () =>
    page.evaluate(() => window.naoxcsPlots.steps.data[0].length >= 3), 60000);
  const trial = await number('trial-number');
  check(trial >= 3, `the trial counter moved (${trial})`);
  // Running, unless the robot has learned already and the run waits for its change request.
  const runState = await text('run-state');
  const askedForChange = await page.evaluate(async () =>
    (await (await fetch('api/state', { cache: 'no-store' })).json()).paused_for_change);
  check(runState === 'running' || (runState === 'paused' && askedForChange === true),
        `the run state says running, or paused for the robot's change request (${runState})`);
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
    const worldAfter = await waitFor('the new world on the page', async () => (await text('world')) === 'three-right', 10000)
      .catch((e) => e.message);
    check(worldAfter === true, `the page shows the new world (${worldAfter}: ${await text('world')})`);
    // The run goes on in the new world: a few trials after the change's line.
    if (shots) {
      const changedAt = await number('trial-number');
      await waitFor('trials after the change', async () => (await number('trial-number')) >= changedAt + 3 ||
        (await text('run-state')) !== 'running', 30000).catch(() => {});
      await page.screenshot({ path: join(shots, 'console-change.png'), fullPage: true });
    }
  } else {
    const answer = await page.evaluate(async () => (await fetch('api/command/change', {
      method: 'POST', headers: { 'Content-Type': 'application/json',
                                 'X-Naoxcs-Token': (document.querySelector('meta[name="naoxcs-token"]')?.content ?? '') },
      body: JSON.stringify({ kind: 'rotate-body', yaw_rad: 0.5 }) })).status);
    await waitFor('the change outcome on the page', async () => (await page.getAttribute('#env-last', 'data-outcome')), 10000);
    check([200, 422].includes(answer), `the mock answers the change (${answer}): ${await text('env-last')}`);
  }

  // Save the population, then load it back.
  await page.click('#pause');
  await waitFor('paused', async () => (await text('run-state')) === 'paused', 10000);

  // The session's trials as CSV: the button downloads a header and one row per trial run.
  const trialsRun = await page.evaluate(async () => (await (await fetch('api/trials', { cache: 'no-store' })).json()));
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 10000 * scale }),
                                        page.click('#download-trials')]);
  const csvPath = await download.path();
  const csv = csvPath ? readFileSync(csvPath, 'utf8').trimEnd().split('\n') : [];
  check(csv[0] === 'trial,exploit,reached_goal,steps,payoff,macro_population,micro_population,robot_seconds,framework_state',
        `the CSV starts with its header (${csv[0]})`);
  const rows = csv.slice(1).map((l) => l.split(','));
  check(rows.length === trialsRun.length && rows.length >= 3,
        `the CSV has a row per trial run (${rows.length} rows, ${trialsRun.length} trials)`);
  check(rows.every((r, i) => trialsRun[i] && Number(r[0]) === trialsRun[i].trial && Number(r[3]) === trialsRun[i].steps &&
                              Number(r[4]) === trialsRun[i].payoff),
        'each CSV row is its trial (number, steps, payoff)');

  // The plots: explore and exploit trials apart, the moving average over the chosen window, the
  // macro and micro population sizes; on the sim also the optimum of the world (three-right:
  // three steps) and a vertical line where the scenario changed.
  await page.fill('#avg-window', '3');
  const plotted = await waitForTrue('the plots to show the trials', () => page.evaluate(async (sim) => {
    const trials = await (await fetch('api/trials', { cache: 'no-store' })).json();
    const s = await (await fetch('api/state', { cache: 'no-store' })).json();
    const p = window.naoxcsPlots;
    const labels = p.steps.series.map((x) => x.label).join('|');
    if (labels !== 'trial|steps, explore|steps, exploit|moving average|optimum') return `steps series ${labels}`;
    const [n, explore, exploit, average, optimum] = p.steps.data;
    const [, payExplore, payExploit, payAverage] = p.payoff.data;
    const [, macro, micro] = p.population.data;
    if (n.length !== trials.length) return `${n.length} points for ${trials.length} trials`;
    if (!trials.some((t) => t.exploit) || !trials.some((t) => !t.exploit)) return 'no explore and exploit trials both';
    for (let i = 0; i < trials.length; ++i) {
      const t = trials[i];
      const [mine, other] = t.exploit ? [exploit, explore] : [explore, exploit];
      const [payMine, payOther] = t.exploit ? [payExploit, payExplore] : [payExplore, payExploit];
      if (n[i] !== t.trial || mine[i] !== t.steps || other[i] !== null) return `steps of trial ${t.trial}`;
      if (payMine[i] !== t.payoff || payOther[i] !== null) return `payoff of trial ${t.trial}`;
      const last3 = trials.slice(Math.max(0, i - 2), i + 1);
      const mean = (k) => last3.reduce((a, x) => a + x[k], 0) / last3.length;
      if (Math.abs(average[i] - mean('steps')) > 1e-9) return `steps average ${average[i]} at trial ${t.trial}, not ${mean('steps')}`;
      if (Math.abs(payAverage[i] - mean('payoff')) > 1e-9) return `payoff average at trial ${t.trial}`;
      if (macro[i] !== t.macro_population || micro[i] !== t.micro_population) return `population of trial ${t.trial}`;
      if (sim && optimum[i] !== 3) return `optimum ${optimum[i]} at trial ${t.trial} (world ${JSON.stringify(s.world)})`;
    }
    if (sim) {
      const change = (s.markers || []).find((m) => m.kind === 'change' && m.text.includes('three-right'));
      if (!change) return `no change marker in the state (${JSON.stringify(s.markers)})`;
      const drawn = (p.steps.drawnMarkers || []).find((m) => m.after_trial === change.after_trial);
      if (!drawn) return `the change after trial ${change.after_trial} is not drawn`;
    }
    return true;
  }, backend === 'sim'), 5000);
  check(plotted === true, `the plots show explore and exploit, the average, the optimum and the change (${plotted})`);
  if (shots) await page.screenshot({ path: join(shots, 'console-plots.png'), fullPage: true });
  await page.fill('#save-name', 'e2e.xcs');
  await page.click('#save');
  await waitFor('the save message', async () => (await text('msg-population')).startsWith('saved'), 10000);
  const saved = Number((await text('msg-population')).match(/saved (\d+)/)[1]);
  check(saved > 0, `saved ${saved} classifiers`);
  await waitFor('the file in the load list', async () =>
    (await page.$$eval('#load-name option', (o) => o.map((x) => x.value))).includes('e2e.xcs'), 5000);
  await page.selectOption('#load-name', 'e2e.xcs');
  await page.click('#load');
  await waitFor('the load message', async () => (await text('msg-population')).startsWith('loaded'), 10000);
  check((await text('msg-population')).includes(`loaded ${saved} classifiers`), `loaded back: ${await text('msg-population')}`);
  if (shots) {
    await (await page.$('section.population')).screenshot({ path: join(shots, 'console-population.png') });
  }
  await page.fill('#save-name', 'e2e.xcs');
  await page.click('#save');
  await waitFor('the refusal to overwrite', async () => (await text('msg-population')).includes('exists'), 5000);
  check(await page.$eval('#msg-population', (m) => m.classList.contains('error')), 'a refused save is shown as an error');

  // Emergency stop while running: halted at once, nothing moves until released. In the paper's
  // framework a robot that has learned again pauses the run at its change request, so this part
  // runs Wilson's alternation, which never asks.
  await page.selectOption('#mode', 'alternate');
  await waitFor('the alternation in the state', async () =>
    page.evaluate(async () => (await (await fetch('api/state', { cache: 'no-store' })).json()).mode === 'alternate'), 5000);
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
  await waitFor('the refusal to start while halted', async () => (await text('msg-learning')).includes('emergency stop'), 5000);
  await page.click('#release');
  await waitFor('paused after release', async () => (await text('run-state')) === 'paused', 5000);

  // The emergency stop at 400 px: no horizontal scrolling, the button on screen at the bottom of
  // the page, Esc engages it, and a banner says "halted" until it is released.
  await page.setViewportSize({ width: 400, height: 700 });
  const widths = await waitForTrue('the page to lay out at 400 px', () => page.evaluate(() => {
    const w = document.documentElement.scrollWidth;
    if (w <= window.innerWidth) return true;
    const wide = [...document.querySelectorAll('body *')].filter((e) => e.getBoundingClientRect().right > window.innerWidth + 1)
      .map((e) => e.id || e.className || e.tagName).slice(0, 5);
    return `scrollWidth ${w} > ${window.innerWidth}: ${wide.join(', ')}`;
  }), 5000);
  check(widths === true, `no horizontal scrolling at 400 px (${widths})`);
  await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
  const reachable = await waitForTrue('the emergency stop on screen at the bottom of the page', () => page.$eval('#estop', (b) => {
    const r = b.getBoundingClientRect();
    return r.top >= 0 && r.bottom <= window.innerHeight && r.left >= 0 && r.right <= window.innerWidth
      ? true : `at ${Math.round(r.left)},${Math.round(r.top)}..${Math.round(r.right)},${Math.round(r.bottom)}`;
  }), 5000);
  check(reachable === true, `the emergency stop stays on screen when scrolled (${reachable})`);
  check((await text('estop')).includes('Esc'), `the button shows its key (${await text('estop')})`);
  await page.keyboard.press('Escape');
  const haltedByKey = await waitFor('Esc to halt', async () => (await text('run-state')) === 'halted', 5000)
    .catch((e) => e.message);
  check(haltedByKey === true, `Esc engages the emergency stop (${haltedByKey})`);
  const banner = await waitFor('the halted banner', () => page.isVisible('#halted-banner'), 5000).catch((e) => e.message);
  check(banner === true, `a banner says halted (${banner})`);
  await page.click('#release');
  const bannerGone = await waitFor('the banner to go on release', async () => !(await page.isVisible('#halted-banner')), 5000)
    .catch((e) => e.message);
  check(bannerGone === true, `the banner goes when released (${bannerGone})`);
  await page.setViewportSize({ width: 1500, height: 1000 });
  await page.evaluate(() => window.scrollTo(0, 0));

  // The red-mask view.
  await page.check('#mask-toggle');
  await page.click('#step');
  await waitFor('the mask image to decode', () => page.$eval('#camera', (img) => img.naturalWidth > 0 && img.src.includes('mask=1')), 10000);
  // One grid on the red-mask view: the debug image draws its own, the page none over it.
  const oneGrid = await waitFor('the page to draw no grid over the mask view', () => page.$eval('#grid', (c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width || 1, c.height || 1).data;
    for (let i = 3; i < d.length; i += 4) if (d[i] !== 0) return false;
    return true;
  }), 5000).catch((e) => e.message);
  check(oneGrid === true, `one grid on the red-mask view (${oneGrid})`);
  if (shots) await page.screenshot({ path: join(shots, 'console-mask.png'), clip: { x: 0, y: 0, width: 1500, height: 560 } });

  check(pageErrors.length === 0, `no script errors on the page (${pageErrors.join('; ')})`);
  await context.close();
}

await run(main, () => rmSync(work, { recursive: true, force: true }));
