// Browser test of the console page's messages, legend and bounded plot history, against one
// naoxcs-client console with its robot in-process (the sim, stepping as fast as it answers).
//
//   node console_page_e2e.mjs --bin DIR [--web-root DIR] [--plot-limits off]
//
// --plot-limits off leaves out --plot-trials and --plot-buckets, to run it against a console
// that has neither (an older build, to see which checks fail there).
// Every wait is bounded and says what it waited for; exit code 0 passes, 1 fails.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { args, check, consoleUrl, launchBrowser, log, run, start, waitFor, waitForTrue } from './e2e_lib.mjs';

const work = mkdtempSync(join(tmpdir(), 'naoxcs-console-page-e2e-'));
// Small limits, so a short fast run already folds most trials into buckets.
const plotTrials = 40, plotBuckets = 12;
const slots = ['message', 'msg-learning', 'msg-rates', 'msg-head', 'msg-environment', 'msg-population'];

async function main() {
  const client = start('naoxcs-client', [join(args.bin, 'naoxcs-client'), 'console', '--link', 'inprocess',
    '--port', '0', '--json', '--seed', '7', '--step-delay-ms', '0', '--mode', 'alternate',
    ...(args['plot-limits'] === 'off' ? [] : ['--plot-trials', String(plotTrials), '--plot-buckets', String(plotBuckets)]),
    '--population-dir', join(work, 'populations'), ...(args['web-root'] ? ['--web-root', args['web-root']] : [])], {});
  const url = await consoleUrl(client);
  log('console at', url);
  const context = await launchBrowser(work);
  const page = await context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  const sent = [];
  page.on('request', (r) => { if (r.url().includes('/api/command/')) sent.push(r.url().replace(/.*\/api\/command\//, '')); });
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  const text = async (id) => (await page.textContent('#' + id)).trim();
  await waitFor('the page to show the robot connected', async () => (await text('server-state')) === 'connected', 20000);
  const api = (path) => page.evaluate(async (p) => (await fetch(p, { cache: 'no-store' })).json(), path);
  // Which message slots show something, as {id: text} (an error's text starts with "!").
  const shown = () => page.evaluate((ids) => Object.fromEntries(ids.map((id) => [id, document.getElementById(id)])
    .filter(([, el]) => el && !el.classList.contains('hidden') && el.textContent.trim())
    .map(([id, el]) => [id, (el.classList.contains('error') ? '!' : '') + el.textContent.trim()])), slots);
  // Whether slot `id` shows `what` and no other slot shows an error.
  const only = async (id, what) => {
    const s = await shown();
    const elsewhere = Object.keys(s).filter((k) => k !== id && s[k].startsWith('!'));
    return s[id] && what.test(s[id]) && elsewhere.length === 0 ? true : JSON.stringify(s);
  };
  const gone = async (id) => (!(await shown())[id] ? true : JSON.stringify(await shown()));

  // The legend names the series and shows no "trial: --" while nothing is hovered.
  const legends = await page.$$eval('.u-legend', (ls) => ls.map((l) => l.innerText.replace(/\s+/g, ' ').trim()));
  check(legends.length === 3 && legends.every((l) => !l.includes('--') && !/\btrial\b/.test(l)),
        `the plots' legends show no "trial: --" clutter (${JSON.stringify(legends)})`);

  // An empty number is "required", said next to it, and nothing is sent.
  await page.fill('#beta_p', '');
  let before = sent.length;
  await page.click('#apply-rates');
  const required = await waitForTrue('"β_p is required" next to the rates', () => only('msg-rates', /^!β_p is required$/), 5000);
  check(required === true, `an empty β_p says so in the rates' slot (${required})`);
  check(sent.length === before, `nothing was sent for the empty β_p (${sent.slice(before).join(', ')})`);
  await page.fill('#beta_p', '0.4');
  const filled = await waitForTrue('the message to clear once β_p is filled in', () => gone('msg-rates'), 5000);
  check(filled === true, `the required message clears when β_p has a value (${filled})`);
  await page.fill('#head-yaw', '');
  before = sent.length;
  await page.click('#head-go');
  const yaw = await waitForTrue('"yaw is required" next to the head controls', () => only('msg-head', /^!yaw is required$/), 5000);
  check(yaw === true && sent.length === before, `an empty yaw says so by the head controls, nothing sent (${yaw})`);
  await page.fill('#head-yaw', '0');

  // A bad value is refused in the page's words: the control's label, not the API's argument.
  await page.fill('#beta_p', '1.5');
  await page.click('#apply-rates');
  const bad = await waitForTrue('the refused rate next to the rates', () => only('msg-rates', /β_p/), 5000);
  const badText = (await shown())['msg-rates'] || '';
  check(badText.startsWith('!'), 'the refused rate is shown as an error');
  check(bad === true && !badText.includes('beta_p'), `a refused β_p names the field, not beta_p (${bad}: ${badText})`);
  await page.fill('#beta_p', '0.3');
  await page.click('#apply-rates');
  const applied = await waitForTrue('the rates applied', () => only('msg-rates', /^learning rates changed$/), 5000);
  check(applied === true, `a good apply replaces the refusal (${applied})`);

  // Save: a bad file name is refused in the population panel, a good save clears it; saving the
  // same name again is refused until "overwrite" is ticked.
  await page.fill('#save-name', '../outside.xcs');
  await page.click('#save');
  const badName = await waitForTrue('the bad file name in the population panel', () => only('msg-population', /^!save: file name: /), 5000);
  check(badName === true, `a bad file name is said in the population panel only (${badName})`);
  await page.fill('#save-name', 'page.xcs');
  await page.click('#save');
  const saved = await waitForTrue('the save to replace the refusal', () => only('msg-population', /^saved \d+ classifiers to .*page\.xcs$/), 5000);
  check(saved === true, `a good save replaces the refusal (${saved})`);
  await page.click('#save');
  const exists = await waitForTrue('the refused overwrite', () => only('msg-population', /exists/), 5000);
  const existsText = (await shown())['msg-population'] || '';
  check(exists === true && existsText.includes('“overwrite” ticked') && !existsText.includes('overwrite=true'),
        `a refused overwrite names the checkbox (${exists}: ${existsText})`);
  await page.check('#save-overwrite');
  const ticked = await waitForTrue('the refusal to clear once overwrite is ticked', () => gone('msg-population'), 5000);
  check(ticked === true, `ticking overwrite clears the refusal (${ticked})`);

  // A refusal because of the state clears when the state does: start while halted.
  await page.click('#estop');
  await waitFor('halted', async () => (await text('run-state')) === 'halted', 5000);
  await page.click('#start');
  const refused = await waitForTrue('the refused start in the learning panel', async () => {
    const s = await shown();
    return /^!start: .*emergency stop/.test(s['msg-learning'] || '') && !s['msg-population'] ? true : JSON.stringify(s);
  }, 5000);
  check(refused === true, `a start while halted is refused in the learning panel (${refused})`);
  await page.click('#release');
  const released = await waitForTrue('the refusal to clear on release', async () => {
    const s = await shown();
    return !s['msg-learning'] && !s.message ? true : JSON.stringify(s);
  }, 5000);
  check(released === true, `the refusal and the stop's message clear when the stop is released (${released})`);

  // Bounded history: a fast run (no pause between steps) for thousands of trials; the page
  // never holds more than twice the full trials plus the buckets and one batch of events.
  await page.click('#start');
  const count = () => page.evaluate(() => window.naoxcsPlots.steps.data[0].length);
  let most = 0;
  const target = 5000;
  await waitFor(`${target} trials`, async () => {
    most = Math.max(most, await count());
    return (await api('api/state')).trials_finished >= target;
  }, 120000);
  await page.click('#pause');
  await waitFor('paused', async () => (await text('run-state')) === 'paused', 10000);
  const state = await api('api/state');
  log(`${state.trials_finished} trials; the page held at most ${most} points`);
  check(most <= 2 * plotTrials + plotBuckets + 400, `the page's points stay bounded while running (at most ${most})`);
  // Once the page has caught up: exactly the newest trials in full plus the buckets.
  const settled = await waitForTrue('the page to show the whole history, bounded', () => page.evaluate(async ([n, full, most]) => {
    await window.naoxcsLoadHistory();
    const h = window.naoxcsHistory;
    const [x, explore, exploit] = window.naoxcsPlots.steps.data;
    if (h.recent.length !== full || h.buckets.length > most) return `${h.recent.length} recent, ${h.buckets.length} buckets`;
    if (x.length !== h.recent.length + h.buckets.length) return `${x.length} points`;
    if (h.buckets[0].first_trial !== 1) return `the first bucket starts at trial ${h.buckets[0].first_trial}`;
    if (x[x.length - 1] !== n) return `the last point is trial ${x[x.length - 1]}, not ${n}`;
    const nb = h.buckets.length;
    if (!explore.slice(0, nb).every((v) => v !== null) || !exploit.slice(0, nb).every((v) => v !== null)) {
      return 'a bucket lacks its explore or exploit mean';
    }
    return true;
  }, [state.trials_finished, plotTrials, plotBuckets]), 10000);
  check(settled === true, `the plots hold ${plotTrials} trials plus at most ${plotBuckets} buckets from trial 1 (${settled})`);
  // The moving average runs on across the fold: at the first full trials its window reaches back
  // into the buckets, each folded trial counted as its bucket's mean (it used to start again
  // from the first full trial alone).
  const avgWindow = 10;
  await page.fill('#avg-window', String(avgWindow));
  const across = await waitForTrue('the moving average to reach into the buckets', () => page.evaluate((w) => {
    const h = window.naoxcsHistory;
    const [, , , average] = window.naoxcsPlots.steps.data;
    const nb = h.buckets.length;
    const part = (k) => (k.count ? k.steps.mean * k.count : 0);
    const mean = (b) => (part(b.explore) + part(b.exploit)) / (b.explore.count + b.exploit.count);
    const lead = [];
    for (let k = nb - 1; k >= 0 && lead.length < w - 1; --k) {
      for (let j = 0; j < h.buckets[k].explore.count + h.buckets[k].exploit.count && lead.length < w - 1; ++j) {
        lead.unshift(mean(h.buckets[k]));
      }
    }
    for (let i = 0; i < 3; ++i) {
      const values = lead.slice(i).concat(h.recent.slice(0, i + 1).map((t) => t.steps));
      const want = values.reduce((a, v) => a + v, 0) / values.length;
      if (Math.abs(average[nb + i] - want) > 1e-9) return `the average at the full trial ${h.recent[i].trial} is ${average[nb + i]}, not ${want}`;
    }
    return true;
  }, avgWindow), 10000);
  check(across === true, `the moving average (window ${avgWindow}) runs on from the buckets into the full trials (${across})`);
  const csv = await page.evaluate(async () => (await (await fetch('api/trials.csv', { cache: 'no-store' })).text()).trimEnd().split('\n').length - 1);
  check(csv === state.trials_finished, `the CSV still has every trial (${csv} rows, ${state.trials_finished} trials)`);

  // Hovering a plot shows the trial and its values in the legend.
  const box = await page.$eval('#plot-steps .u-over', (o) => { const r = o.getBoundingClientRect(); return [r.x + r.width * 0.9, r.y + r.height / 2]; });
  await page.mouse.move(box[0], box[1]);
  const hovered = await waitFor('the legend to show the hovered trial', () => page.$eval('#plot-steps .u-legend',
    (l) => (/\btrial\s*\d/.test(l.innerText) ? l.innerText.replace(/\s+/g, ' ') : null)), 5000).catch((e) => e.message);
  check(/trial/.test(hovered), `hovering shows the trial in the legend (${hovered})`);

  check(pageErrors.length === 0, `no script errors on the page (${pageErrors.join('; ')})`);
  await context.close();
}

await run(main, () => rmSync(work, { recursive: true, force: true }));
