// Soak of the console page: an in-process console stepping as fast as the sim answers
// (--step-delay-ms 0, Wilson's alternation, so the run never pauses), the page open in headless
// Chromium, sampled every few seconds: the page's slowest update (a state rendered, the plots
// redrawn) since the last sample, its points and JS heap, and the client's resident memory.
// Not a test: scripts/console-soak.sh runs it and it prints a table and a verdict.
//
//   node console_soak.mjs --bin DIR --minutes M [--every S]
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { args, check, consoleUrl, launchBrowser, log, run, start, waitFor } from './e2e_lib.mjs';

const minutes = Number(args.minutes || '30');
const every = Number(args.every || '10');
const work = mkdtempSync(join(tmpdir(), 'naoxcs-console-soak-'));

function rssKb(pid) {
  const m = readFileSync(`/proc/${pid}/status`, 'utf8').match(/^VmRSS:\s+(\d+) kB/m);
  return m ? Number(m[1]) : NaN;
}

async function main() {
  const client = start('naoxcs-client', [join(args.bin, 'naoxcs-client'), 'console', '--link', 'inprocess',
    '--port', '0', '--json', '--seed', '1', '--step-delay-ms', '0', '--mode', 'alternate', '--start',
    '--population-dir', join(work, 'populations')], {});
  const url = await consoleUrl(client);
  const context = await launchBrowser(work);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  await waitFor('the page to show the robot connected', async () =>
    (await page.textContent('#server-state')).trim() === 'connected', 20000);
  // Fresh pages, as an operator opening the console would: when the camera image and the first
  // state are on screen (issue goal: the frame within 0.5 s), at the start and again after the
  // whole soak's history. Timed inside the page from its navigation start, the frame checked at
  // every animation frame; five pages, one after the other, with the soak's page still open.
  const freshPages = async (count) => {
    const times = [];
    for (let i = 0; i < count; ++i) {
      const fresh = await context.newPage();
      await fresh.addInitScript(() => {
        const seen = window.naoxcsFirstSeen = {};
        const tick = () => {
          const img = document.getElementById('camera');
          if (img && img.naturalWidth > 0 && seen.frame === undefined) seen.frame = performance.now();
          const badge = document.getElementById('server-state');
          if (badge && badge.textContent.trim() === 'connected' && seen.state === undefined)
            seen.state = performance.now();
          if (seen.frame === undefined || seen.state === undefined) requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      });
      await fresh.goto(url, { waitUntil: 'domcontentloaded' });
      const seen = await waitFor('a fresh page to show a camera frame and the state', () =>
        fresh.evaluate(() => {
          const s = window.naoxcsFirstSeen;
          return s.frame !== undefined && s.state !== undefined ? s : null;
        }), 30000);
      times.push({ frameMs: seen.frame, stateMs: seen.state });
      await fresh.close();
    }
    const frames = times.map((t) => t.frameMs).sort((a, b) => a - b);
    return { times, median: frames[Math.floor(frames.length / 2)], max: frames[frames.length - 1] };
  };
  const describe = (f) => `camera frame after ${f.times.map((t) => t.frameMs.toFixed(0)).join(', ')} ms ` +
    `(median ${f.median.toFixed(0)}), state after ${f.times.map((t) => t.stateMs.toFixed(0)).join(', ')} ms`;
  const first = await freshPages(5);
  log(`fresh pages at the start: ${describe(first)}`);
  log(`soak: ${minutes} min, a sample every ${every} s; console at ${url}`);
  const rows = [];
  const began = performance.now();
  console.log('   t_s   trials  trials/s  render_max_ms  redraw_max_ms  points  heap_MB  client_RSS_MB');
  while (performance.now() - began < minutes * 60000) {
    await new Promise((r) => setTimeout(r, every * 1000));
    const p = await page.evaluate(async () => {
      const t = window.naoxcsTiming;
      const out = { render: t.render.max, redraw: t.redraw.max, renders: t.render.count, redraws: t.redraw.count,
                    points: window.naoxcsPlots.steps.data[0].length,
                    heap: performance.memory ? performance.memory.usedJSHeapSize : NaN,
                    trials: (await (await fetch('api/state', { cache: 'no-store' })).json()).trials_finished };
      t.render.max = 0; t.redraw.max = 0;
      return out;
    });
    const row = { t: (performance.now() - began) / 1000, ...p, rss: rssKb(client.pid) };
    const prev = rows[rows.length - 1];
    row.rate = prev ? (row.trials - prev.trials) / (row.t - prev.t) : row.trials / row.t;
    rows.push(row);
    console.log(`${row.t.toFixed(0).padStart(6)} ${String(row.trials).padStart(8)} ${row.rate.toFixed(0).padStart(9)} ` +
                `${row.render.toFixed(1).padStart(14)} ${row.redraw.toFixed(1).padStart(14)} ${String(row.points).padStart(7)} ` +
                `${(row.heap / 1048576).toFixed(1).padStart(8)} ${(row.rss / 1024).toFixed(1).padStart(14)}`);
  }
  // The verdict: the slowest update, and the memory growth over the second half of the run
  // (the first fills the server's trial list and the population).
  const worst = Math.max(...rows.map((r) => Math.max(r.render, r.redraw)));
  const half = rows[Math.floor(rows.length / 2)], last = rows[rows.length - 1];
  const rssGrowth = (last.rss - half.rss) / 1024, heapGrowth = (last.heap - half.heap) / 1048576;
  log(`verdict: ${last.trials} trials in ${(last.t / 60).toFixed(1)} min; slowest page update ${worst.toFixed(1)} ms ` +
      `(limit 200); client RSS ${(rows[0].rss / 1024).toFixed(1)} -> ${(half.rss / 1024).toFixed(1)} -> ` +
      `${(last.rss / 1024).toFixed(1)} MB (second half ${rssGrowth >= 0 ? '+' : ''}${rssGrowth.toFixed(1)} MB); page heap ` +
      `${(half.heap / 1048576).toFixed(1)} -> ${(last.heap / 1048576).toFixed(1)} MB; at most ` +
      `${Math.max(...rows.map((r) => r.points))} points`);
  const end = await freshPages(5);
  log(`fresh pages at the end: ${describe(end)}`);
  check(worst < 200, `every page update took under 200 ms (slowest ${worst.toFixed(1)} ms)`);
  const slowestFrame = Math.max(first.max, end.max);
  check(slowestFrame < 500, `every fresh page showed its camera frame within 500 ms (slowest ${slowestFrame.toFixed(0)} ms)`);
  check(errors.length === 0, `no script errors on the page (${errors.join('; ')})`);
  await context.close();
}

await run(main, () => rmSync(work, { recursive: true, force: true }));
