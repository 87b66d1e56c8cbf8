// The console page's per-trial plots (uPlot). The history is bounded however long the run: the
// server's GET /api/plot gives the newest trials in full and every older one folded into buckets
// (min, mean and max of steps and payoff, explore and exploit apart); finished trials stream in
// after it (/api/events), and once the page holds twice the server's number of full trials it
// fetches /api/plot again. Every trial stays in /api/trials.csv.
'use strict';

const history = { buckets: [], recent: [], recentLimit: 1000, loading: null };
// Set by the page with each state: the markers and the world's optimum.
const plotView = { markers: [], optimum: null };

// Per finished trial: steps and payoff, explore and exploit trials as points of two colours
// (an older bucket as its mean, with a vertical bar from its least to its greatest), a moving
// average over the chosen window, the optimum as a dashed line while the world's is known, and
// vertical lines where the environment changed (solid) and where the robot asked for a change
// (dashed); the population plot has the macro and micro sizes.
const colours = { explore: '#2457c5', exploit: '#e65100', average: '#222', optimum: '#2e7d32',
                  change: 'rgba(198, 40, 40, 0.8)', request: 'rgba(142, 36, 170, 0.8)' };
const legendValue = (u, v, si, idx) => (idx == null || v == null ? '' : Number.isInteger(v) ? v : v.toFixed(2));
const points = (stroke) => ({ stroke, width: 0, paths: () => null, points: { show: true, size: 6, fill: stroke },
                              value: legendValue });
function drawMarkers(u) {
  const g = u.ctx;
  u.drawnMarkers = [];
  g.save();
  g.lineWidth = 1.5 * devicePixelRatio;
  for (const m of plotView.markers) {
    const x = Math.round(u.valToPos(m.after_trial + 0.5, 'x', true));
    if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
    g.strokeStyle = m.kind === 'request' ? colours.request : colours.change;
    g.setLineDash(m.kind === 'request' ? [5 * devicePixelRatio, 4 * devicePixelRatio] : []);
    u.drawnMarkers.push({ ...m, x });
    g.beginPath(); g.moveTo(x, u.bbox.top); g.lineTo(x, u.bbox.top + u.bbox.height); g.stroke();
  }
  g.restore();
}
// Each bucket's range (least to greatest) of explore and exploit trials, as a vertical bar.
function drawRanges(key) {
  return (u) => {
    const g = u.ctx;
    g.save();
    g.lineWidth = 1 * devicePixelRatio;
    for (const b of history.buckets) {
      const x = Math.round(u.valToPos((b.first_trial + b.last_trial) / 2, 'x', true));
      for (const kind of ['explore', 'exploit']) {
        const r = b[kind][key];
        if (!r) continue;
        g.strokeStyle = colours[kind];
        g.beginPath();
        g.moveTo(x, u.valToPos(r.min, 'y', true));
        g.lineTo(x, u.valToPos(r.max, 'y', true));
        g.stroke();
      }
    }
    g.restore();
  };
}
// The legend shows values only while the pointer is over a plot (no "trial: --" otherwise);
// a bucket's trial is its span.
function idleLegend(u) {
  const legend = u.root.querySelector('.u-legend');
  if (legend) legend.classList.toggle('idle', u.legend.idx == null);
}
function trialValue(u, v, si, idx) {
  if (idx == null) return '';
  const b = history.buckets[idx];
  return b ? `${b.first_trial}–${b.last_trial}` : v;
}
// The trial axis reaches the newest marker, so a change after the last trial shows too.
const baseScales = { x: { time: false, range: (u, min, max) => {
  const lo = min ?? 0;
  const hi = Math.max(max ?? 0, ...plotView.markers.map((m) => m.after_trial + 1));
  return hi > lo ? [lo, hi] : [lo - 0.5, lo + 0.5];
} } };
function yRange(key, min, max) {
  let lo = min ?? Infinity, hi = max ?? -Infinity;
  for (const b of history.buckets) {
    for (const kind of ['explore', 'exploit']) {
      const r = b[kind][key];
      if (r) { lo = Math.min(lo, r.min); hi = Math.max(hi, r.max); }
    }
  }
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
  return uPlot.rangeNum(lo, hi, 0.1, true);
}
function makePlot(id, title, label, series, ranges) {
  const el = $(id);
  const opts = {
    title, width: Math.max(240, el.clientWidth || 600), height: 170,
    scales: baseScales,
    axes: [{ label: 'trial' }, { label }],
    // The value axis reaches the buckets' least and greatest values too, not only their means.
    ...(ranges ? { scales: { ...baseScales, y: { range: (u, min, max) => yRange(ranges, min, max) } } } : {}),
    series: [{ label: 'trial', value: trialValue }, ...series],
    hooks: { draw: [drawMarkers, ...(ranges ? [drawRanges(ranges)] : [])], setLegend: [idleLegend], ready: [idleLegend] },
  };
  return new uPlot(opts, [[], ...series.map(() => [])], el);
}
const trialSeries = (label) => [
  { label: `${label}, explore`, ...points(colours.explore) },
  { label: `${label}, exploit`, ...points(colours.exploit) },
  { label: 'moving average', stroke: colours.average, width: 1.5, points: { show: false }, value: legendValue },
];
const plots = {
  steps: makePlot('plot-steps', 'Steps per trial', 'steps',
                  [...trialSeries('steps'), { label: 'optimum', stroke: colours.optimum, width: 1.5, dash: [6, 4],
                                              points: { show: false }, value: legendValue }], 'steps'),
  payoff: makePlot('plot-payoff', 'Payoff per trial', 'payoff', trialSeries('payoff'), 'payoff'),
  population: makePlot('plot-population', 'Population size', 'classifiers', [
    { label: 'macro', stroke: '#8e24aa', width: 2, points: { show: true, size: 4 }, value: legendValue },
    { label: 'micro', stroke: '#00838f', width: 2, points: { show: true, size: 4 }, value: legendValue }]),
};
window.naoxcsPlots = plots;
window.naoxcsHistory = history;
window.naoxcsLoadHistory = () => loadHistory();
// How long the page took to redraw the plots (the soak script reads it).
const timing = window.naoxcsTiming = { redraw: { count: 0, max: 0, last: 0 }, render: { count: 0, max: 0, last: 0 } };
function timed(kind, work) {
  const t0 = performance.now();
  try { return work(); } finally {
    const ms = performance.now() - t0;
    const t = timing[kind];
    t.count++; t.last = ms; t.max = Math.max(t.max, ms);
  }
}

function lastTrialNumber() {
  const r = history.recent;
  if (r.length) return r[r.length - 1].trial;
  const b = history.buckets;
  return b.length ? b[b.length - 1].last_trial : 0;
}
// The server's bounded history, and the trials streamed since it was read.
async function loadHistory() {
  if (history.loading) return history.loading;
  history.loading = (async () => {
    try {
      const res = await fetch('api/plot', { cache: 'no-store' });
      const plot = await res.json();
      const newest = plot.recent.length ? plot.recent[plot.recent.length - 1].trial :
        plot.buckets.length ? plot.buckets[plot.buckets.length - 1].last_trial : 0;
      history.recent = plot.recent.concat(history.recent.filter((t) => t.trial > newest));
      history.buckets = plot.buckets;
      history.recentLimit = plot.recent_limit;
      scheduleRedraw();
    } finally {
      history.loading = null;
    }
  })();
  return history.loading;
}
function addTrial(t) {
  if (t.trial <= lastTrialNumber()) return;
  history.recent.push(t);
  if (history.recent.length > 2 * history.recentLimit) loadHistory().catch(() => {});
  scheduleRedraw();
}

// The mean of each value and the window - 1 before it: from `lead` (the values before the first,
// oldest first) where the window reaches back past the first value, fewer at the very start.
function movingAverage(values, window, lead = []) {
  const all = lead.slice(Math.max(0, lead.length - (window - 1))).concat(values);
  const skip = all.length - values.length;
  const out = [];
  let sum = 0;
  for (let i = 0; i < all.length; ++i) {
    sum += all[i];
    if (i >= window) sum -= all[i - window];
    if (i >= skip) out.push(sum / Math.min(i + 1, window));
  }
  return out;
}
// The window - 1 trials before the first full one, as far as the buckets tell: each folded trial
// counts as its bucket's mean (oldest first), so the average runs on across the fold instead of
// starting again at the first full trial.
function bucketLead(buckets, key, window) {
  const lead = [];
  for (let k = buckets.length - 1; k >= 0 && lead.length < window - 1; --k) {
    const b = buckets[k];
    const mean = bucketMean(b, key);
    if (mean === null) continue;
    const n = Math.min(b.explore.count + b.exploit.count, window - 1 - lead.length);
    for (let j = 0; j < n; ++j) lead.push(mean);
  }
  return lead.reverse();
}
function averageWindow() {
  const w = Math.floor(Number($('avg-window').value));
  return Number.isFinite(w) && w >= 1 ? w : 1;
}
// A bucket's mean of both kinds.
function bucketMean(b, key) {
  const n = b.explore.count + b.exploit.count;
  const sum = (k) => (b[k][key] ? b[k][key].mean * b[k].count : 0);
  return n ? (sum('explore') + sum('exploit')) / n : null;
}
// The plots' columns: one per bucket (at the middle of its trials), then one per recent trial.
// The moving average runs over the recent trials (reaching into the buckets before them); a
// bucket's is its mean.
function plotColumns() {
  const b = history.buckets, r = history.recent;
  const w = averageWindow();
  const kindOf = (key, exploit) => [...b.map((x) => (x[exploit ? 'exploit' : 'explore'][key] || {}).mean ?? null),
                                    ...r.map((t) => (t.exploit === exploit ? t[key] : null))];
  const average = (key) => [...b.map((x) => bucketMean(x, key)),
                             ...movingAverage(r.map((t) => t[key]), w, bucketLead(b, key, w))];
  const x = [...b.map((x) => (x.first_trial + x.last_trial) / 2), ...r.map((t) => t.trial)];
  const optimum = typeof plotView.optimum === 'number' ? plotView.optimum : null;
  return {
    steps: [x, kindOf('steps', false), kindOf('steps', true), average('steps'), x.map(() => optimum)],
    payoff: [x, kindOf('payoff', false), kindOf('payoff', true), average('payoff')],
    population: [x, [...b.map((x) => x.macro_population), ...r.map((t) => t.macro_population)],
                 [...b.map((x) => x.micro_population), ...r.map((t) => t.micro_population)]],
  };
}
function scheduleRedraw() {
  if (scheduleRedraw.pending) return;
  scheduleRedraw.pending = true;
  requestAnimationFrame(() => {
    scheduleRedraw.pending = false;
    timed('redraw', () => {
      const columns = plotColumns();
      for (const [key, p] of Object.entries(plots)) p.setData(columns[key]);
    });
  });
}
$('avg-window').addEventListener('input', scheduleRedraw);
// The plots follow their panel's width (a plot wider than its panel would scroll the page).
function fitPlots() {
  for (const [key, p] of Object.entries(plots)) {
    const el = $('plot-' + key);
    if (Math.abs(p.width - el.clientWidth) > 1) p.setSize({ width: Math.max(240, el.clientWidth), height: 170 });
  }
}
window.addEventListener('resize', fitPlots);
new ResizeObserver(fitPlots).observe($('plot-steps').parentElement);
