// The naoxcs console page: everything comes from the client's JSON API and its two streams
// (/api/events for state and finished trials, /api/stream.mjpg for the camera).
'use strict';

const $ = (id) => document.getElementById(id);
const state = { last: null, placing: false, sort: 'fitness', order: 'desc', populationVersion: -1,
                trials: { n: [], steps: [], payoff: [], macro: [], micro: [], exploit: [] }, lastEventAt: 0 };

function showMessage(text, isError) {
  const box = $('message');
  box.textContent = text;
  box.classList.toggle('error', !!isError);
  box.classList.remove('hidden');
  clearTimeout(showMessage.timer);
  showMessage.timer = setTimeout(() => box.classList.add('hidden'), isError ? 10000 : 4000);
}

// The console puts this start's token into the page; every command carries it.
const token = document.querySelector('meta[name="naoxcs-token"]').content;

// POSTs one console command; returns the answer, or null after showing the error.
async function command(name, args = {}) {
  try {
    const res = await fetch('api/command/' + name, {
      method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Naoxcs-Token': token },
      body: JSON.stringify(args) });
    const body = await res.json();
    if (!res.ok) { showMessage(`${name}: ${body.error}`, true); return null; }
    return body;
  } catch (e) {
    showMessage(`${name}: the console is unreachable (${e.message})`, true);
    return null;
  }
}

function fmt(x, digits = 2) { return typeof x === 'number' ? x.toFixed(digits) : '—'; }

// --- plots -------------------------------------------------------------------------------------
// Per finished trial: steps and payoff, explore and exploit trials as points of two colours, a
// moving average over the chosen window (all trials), the optimum as a dashed line while the
// world's is known, and vertical lines where the environment changed (solid) and where the robot
// asked for a change (dashed); the population plot has the macro and micro sizes.
const colours = { explore: '#2457c5', exploit: '#e65100', average: '#222', optimum: '#2e7d32',
                  change: 'rgba(198, 40, 40, 0.8)', request: 'rgba(142, 36, 170, 0.8)' };
const points = (stroke) => ({ stroke, width: 0, paths: () => null, points: { show: true, size: 6, fill: stroke } });
function drawMarkers(u) {
  const markers = state.last ? state.last.markers || [] : [];
  const g = u.ctx;
  u.drawnMarkers = [];
  g.save();
  g.lineWidth = 1.5 * devicePixelRatio;
  for (const m of markers) {
    const x = Math.round(u.valToPos(m.after_trial + 0.5, 'x', true));
    if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
    g.strokeStyle = m.kind === 'request' ? colours.request : colours.change;
    g.setLineDash(m.kind === 'request' ? [5 * devicePixelRatio, 4 * devicePixelRatio] : []);
    u.drawnMarkers.push({ ...m, x });
    g.beginPath(); g.moveTo(x, u.bbox.top); g.lineTo(x, u.bbox.top + u.bbox.height); g.stroke();
  }
  g.restore();
}
function makePlot(id, title, label, series) {
  const el = $(id);
  const opts = {
    title, width: Math.max(240, el.clientWidth || 600), height: 170,
    // The trial axis reaches the newest marker, so a change after the last trial shows too.
    scales: { x: { time: false, range: (u, min, max) => {
      const markers = state.last ? state.last.markers || [] : [];
      const lo = min ?? 0;
      const hi = Math.max(max ?? 0, ...markers.map((m) => m.after_trial + 1));
      return hi > lo ? [lo, hi] : [lo - 0.5, lo + 0.5];
    } } },
    axes: [{ label: 'trial' }, { label }],
    series: [{ label: 'trial' }, ...series],
    hooks: { draw: [drawMarkers] },
  };
  return new uPlot(opts, [[], ...series.map(() => [])], el);
}
const trialSeries = (label) => [
  { label: `${label}, explore`, ...points(colours.explore) },
  { label: `${label}, exploit`, ...points(colours.exploit) },
  { label: 'moving average', stroke: colours.average, width: 1.5, points: { show: false } },
];
const plots = {
  steps: makePlot('plot-steps', 'Steps per trial', 'steps',
                  [...trialSeries('steps'), { label: 'optimum', stroke: colours.optimum, width: 1.5, dash: [6, 4],
                                              points: { show: false } }]),
  payoff: makePlot('plot-payoff', 'Payoff per trial', 'payoff', trialSeries('payoff')),
  population: makePlot('plot-population', 'Population size', 'classifiers', [
    { label: 'macro', stroke: '#8e24aa', width: 2, points: { show: true, size: 4 } },
    { label: 'micro', stroke: '#00838f', width: 2, points: { show: true, size: 4 } }]),
};
window.naoxcsPlots = plots;

function addTrial(t) {
  const d = state.trials;
  if (d.n.length && t.trial <= d.n[d.n.length - 1]) return;
  d.n.push(t.trial); d.steps.push(t.steps); d.payoff.push(t.payoff); d.macro.push(t.macro_population);
  d.micro.push(t.micro_population); d.exploit.push(t.exploit);
  scheduleRedraw();
}
// The mean of each value and the window - 1 before it (fewer at the start).
function movingAverage(values, window) {
  const out = [];
  let sum = 0;
  for (let i = 0; i < values.length; ++i) {
    sum += values[i];
    if (i >= window) sum -= values[i - window];
    out.push(sum / Math.min(i + 1, window));
  }
  return out;
}
function averageWindow() {
  const w = Math.floor(Number($('avg-window').value));
  return Number.isFinite(w) && w >= 1 ? w : 1;
}
function byKind(values, exploit) { return values.map((v, i) => (state.trials.exploit[i] === exploit ? v : null)); }
function scheduleRedraw() {
  if (scheduleRedraw.pending) return;
  scheduleRedraw.pending = true;
  requestAnimationFrame(() => {
    scheduleRedraw.pending = false;
    const d = state.trials;
    const w = averageWindow();
    const optimum = state.last && state.last.world ? state.last.world.optimal_steps : null;
    plots.steps.setData([d.n, byKind(d.steps, false), byKind(d.steps, true), movingAverage(d.steps, w),
                         d.n.map(() => (typeof optimum === 'number' ? optimum : null))]);
    plots.payoff.setData([d.n, byKind(d.payoff, false), byKind(d.payoff, true), movingAverage(d.payoff, w)]);
    plots.population.setData([d.n, d.macro, d.micro]);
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

// --- camera overlay ----------------------------------------------------------------------------
// The overlay is the encoding of the frame on screen (the state's "frame"), never the last
// learning step's; the red-mask view draws its own grid, so the page draws none over it.
function drawGrid(bits) {
  const canvas = $('grid');
  const w = canvas.clientWidth, h = canvas.clientHeight;
  canvas.width = w; canvas.height = h;
  canvas.dataset.bits = bits || '';
  const g = canvas.getContext('2d');
  g.clearRect(0, 0, w, h);
  if (!$('grid-toggle').checked || $('mask-toggle').checked) return;
  for (let i = 0; i < 9; ++i) {
    const x = (i % 3) * w / 3, y = Math.floor(i / 3) * h / 3;
    if (bits && bits[i] === '1') {
      g.fillStyle = i === 4 ? 'rgba(255, 235, 59, 0.30)' : 'rgba(76, 175, 80, 0.25)';
      g.fillRect(x, y, w / 3, h / 3);
    }
    g.fillStyle = 'rgba(255,255,255,0.9)';
    g.font = '12px monospace';
    g.fillText(bits ? bits[i] : '·', x + 4, y + 14);
  }
  g.strokeStyle = 'rgba(255,255,255,0.7)';
  g.lineWidth = 1;
  for (let k = 1; k < 3; ++k) {
    g.beginPath(); g.moveTo(k * w / 3, 0); g.lineTo(k * w / 3, h); g.stroke();
    g.beginPath(); g.moveTo(0, k * h / 3); g.lineTo(w, k * h / 3); g.stroke();
  }
}

// A URL of its own for every stream: Chromium's HTTP cache makes a second request for a URL
// already being fetched (another tab's never-ending stream) wait for the first to finish.
function streamUrl() {
  return `api/stream.mjpg?${$('mask-toggle').checked ? 'mask=1&' : ''}t=${Date.now()}${Math.random().toString(36).slice(2, 8)}`;
}
function frameBits(s) { return s && s.frame && s.frame.bits ? s.frame.bits : null; }
$('mask-toggle').addEventListener('change', () => {
  $('camera').src = streamUrl();
  drawGrid(frameBits(state.last));
});
$('grid-toggle').addEventListener('change', () => drawGrid(frameBits(state.last)));

// The age of the frame on screen: the state's age, plus the time since that state came. Frames
// stop when the robot streams nothing and nothing steps; the figure says so instead of the page
// looking live.
function showFrameAge() {
  const s = state.last;
  const box = $('frame-age-box');
  if (!s || !s.frame || typeof s.frame.age_ms !== 'number') {
    $('frame-age').textContent = '—';
    box.classList.remove('stale');
    return;
  }
  const ms = s.frame.age_ms + (performance.now() - state.lastEventAt);
  $('frame-age').textContent = ms < 1000 ? `${Math.round(ms)} ms` : `${(ms / 1000).toFixed(1)} s`;
  box.classList.toggle('stale', ms > 1500);
}
setInterval(showFrameAge, 250);
$('camera').addEventListener('error', () => {
  // The stream ends when the console restarts or the server goes away; try again shortly.
  setTimeout(() => { $('camera').src = streamUrl(); }, 1000);
});

// --- state -------------------------------------------------------------------------------------
function render(s) {
  state.last = s;
  state.lastEventAt = performance.now();
  $('run-state').textContent = s.run_state;
  const c = s.connection;
  $('backend').textContent = (c.backend || 'no backend') + (c.driver ? ' (driver ' + c.driver + ')' : '');
  // Before any server answered, the console waits for the robot (and connects when one comes).
  $('server-state').textContent = c.server === 'waiting' ? 'waiting for the robot' : c.server;
  $('connection').className = 'badge ' + (c.server === 'connected' ? 'ok' : c.server === 'lost' ? 'lost' : 'waiting');
  $('fps').textContent = fmt(c.fps, 1);
  $('latency').textContent = c.commands ? fmt(c.latency_ms, 1) : '—';
  $('frames-seen').textContent = c.frames_seen;
  const warn = $('warnings');
  warn.textContent = c.warnings.join(' · ');
  warn.classList.toggle('hidden', c.warnings.length === 0);

  const step = s.last_step;
  $('bits').textContent = step ? step.bits + ' → ' + step.next_bits : '—';
  $('action').textContent = step ? step.action : '—';
  $('reward').textContent = step ? step.reward : '—';
  const pose = s.head ? s.head.pose : null;
  $('pose').textContent = pose ? `${fmt(pose.yaw_rad)}, ${fmt(pose.pitch_rad)}` : '—';
  drawGrid(frameBits(s));
  showFrameAge();

  $('trial-number').textContent = s.trial.number;
  $('trial-kind').textContent = s.trial.number ? (s.trial.exploit ? 'exploit' : 'explore') : '—';
  $('trial-steps').textContent = s.trial.steps;
  $('steps-total').textContent = s.steps_total;
  $('framework-state').textContent = s.framework.state || '—';
  const gm = s.framework.goal_memory;
  $('goal-memory').textContent = gm ? `${gm.goal_bits} in ${gm.steps} steps` : 'empty';
  $('population-size').textContent = `${s.population.macro} macro / ${s.population.micro} micro`;
  $('rates-now').textContent = `(${s.rates.beta_p}, ${s.rates.beta_eps}, ${s.rates.beta_f})`;
  for (const k of ['beta_p', 'beta_eps', 'beta_f']) {
    if (document.activeElement !== $(k)) $(k).value = s.rates[k];
  }
  if (document.activeElement !== $('mode')) $('mode').value = s.mode;
  if (document.activeElement !== $('strategy')) $('strategy').value = s.strategy;
  $('limits').textContent = `yaw ${s.limits.yaw[0]}..${s.limits.yaw[1]}, pitch ${s.limits.pitch[0]}..${s.limits.pitch[1]}`;

  $('estop').classList.toggle('engaged', s.halted);
  $('halted-banner').classList.toggle('hidden', !s.halted);
  $('release').classList.toggle('hidden', !s.halted);

  const env = s.environment;
  $('env-last').textContent = env.requests ?
      `last change: ${env.last_request} — ${env.outcome}${env.detail ? ' (' + env.detail + ')' : ''}` :
      'no change yet';
  $('env-last').dataset.outcome = env.outcome;
  $('sim-controls').classList.toggle('hidden', !c.applies_changes);
  // The world now: the scenario's name or the photograph; the dropdown starts at it (and
  // follows it when it changes, unless the operator is choosing).
  const world = s.world;
  $('world').textContent = world.label;
  $('world').dataset.scenario = world.scenario;
  const select = $('scenario');
  const names = [...env.scenarios];
  if (world.scenario && !names.includes(world.scenario)) names.push(world.scenario);
  if (select.options.length !== names.length) {
    select.innerHTML = '';
    for (const name of names) select.add(new Option(name === world.scenario && world.photo ? `${name} (photo)` : name, name));
    state.shownWorld = null;
  }
  if (world.scenario && world.scenario !== state.shownWorld && document.activeElement !== select) {
    select.value = world.scenario;
    state.shownWorld = world.scenario;
  }
  const request = s.framework.change_request;
  const banner = $('change-banner');
  if (env.awaiting_confirmation) {
    banner.textContent = `The robot cannot make this change itself: ${env.last_request}. Make it, then confirm.`;
  } else if (request) {
    banner.textContent = s.paused_for_change
      ? `The robot asks: “${request}”. The run is paused until you make the change (Environment) and press Start.`
      : `The robot asks: “${request}”`;
  }
  banner.classList.toggle('hidden', !(env.awaiting_confirmation || request));
  $('confirm-change').classList.toggle('hidden', !(env.awaiting_confirmation || (request && !c.applies_changes)));

  // New markers or another optimum redraw the plots.
  const plotKey = JSON.stringify([s.markers, s.world.optimal_steps]);
  if (plotKey !== state.plotKey) { state.plotKey = plotKey; scheduleRedraw(); }

  if (s.version !== state.populationVersion && !refreshPopulation.busy) refreshPopulation();
}

async function refreshPopulation() {
  const now = performance.now();
  if (now - (refreshPopulation.at ?? -Infinity) < 700) {
    clearTimeout(refreshPopulation.timer);
    refreshPopulation.timer = setTimeout(refreshPopulation, 700);
    return;
  }
  refreshPopulation.at = now;
  refreshPopulation.busy = true;
  try {
    const q = new URLSearchParams({ sort: state.sort, order: state.order });
    const cond = $('filter-condition').value.trim();
    if (cond) q.set('condition', cond);
    if ($('filter-action').value) q.set('action', $('filter-action').value);
    if ($('filter-set').value) q.set('set', $('filter-set').value);
    const res = await fetch('api/population?' + q);
    const body = await res.json();
    if (!res.ok) { $('population-count').textContent = body.error; return; }
    state.populationVersion = state.last ? state.last.version : -1;
    const rows = body.classifiers.map((c) =>
      `<tr class="${c.in_action_set ? 'in-a' : c.in_match_set ? 'in-m' : ''}">` +
      `<td>${c.condition}</td><td>${c.action_bits} ${c.action}</td><td>${fmt(c.prediction, 1)}</td>` +
      `<td>${fmt(c.error, 1)}</td><td>${fmt(c.fitness, 2)}</td><td>${c.experience}</td>` +
      `<td>${c.numerosity}</td></tr>`);
    document.querySelector('#population-table tbody').innerHTML = rows.join('');
    $('population-count').textContent = `${body.matched} of ${body.total} shown`;
  } catch (e) {
    $('population-count').textContent = 'population unavailable';
  } finally {
    refreshPopulation.busy = false;
  }
}

for (const th of document.querySelectorAll('#population-table th')) {
  th.addEventListener('click', () => {
    if (state.sort === th.dataset.sort) state.order = state.order === 'desc' ? 'asc' : 'desc';
    else { state.sort = th.dataset.sort; state.order = 'desc'; }
    for (const other of document.querySelectorAll('#population-table th')) other.className = '';
    th.className = 'sorted' + (state.order === 'asc' ? ' asc' : '');
    refreshPopulation.at = -Infinity;
    refreshPopulation();
  });
}
for (const id of ['filter-condition', 'filter-action', 'filter-set']) {
  $(id).addEventListener('input', () => { refreshPopulation.at = -Infinity; refreshPopulation(); });
}

async function refreshFiles() {
  try {
    const res = await fetch('api/population/files');
    const body = await res.json();
    const select = $('load-name');
    select.innerHTML = '';
    for (const f of body.files) select.add(new Option(`${f.name} (${f.bytes} B)`, f.name));
  } catch (e) { /* shown by the next command that fails */ }
}

// --- controls ----------------------------------------------------------------------------------
const simple = { start: 'start', pause: 'pause', step: 'step', stop: 'stop', 'head-reset': 'head-reset',
                 release: 'release', 'confirm-change': 'confirm-change' };
for (const [id, name] of Object.entries(simple)) $(id).addEventListener('click', () => command(name));
$('estop').addEventListener('click', async () => {
  const r = await command('emergency-stop');
  if (r) showMessage(r.halt_answered ? 'emergency stop: the head is halted' :
                     'emergency stop engaged, but the robot did not confirm the halt', !r.halt_answered);
});
// Esc is the emergency stop wherever the focus is (the button says so).
document.addEventListener('keydown', (ev) => {
  if (ev.key === 'Escape') { ev.preventDefault(); $('estop').click(); }
});
$('mode').addEventListener('change', () => command('mode', { mode: $('mode').value }));
$('strategy').addEventListener('change', () => command('strategy', { strategy: $('strategy').value }));
$('apply-rates').addEventListener('click', async () => {
  const args = {};
  for (const k of ['beta_p', 'beta_eps', 'beta_f']) args[k] = Number($(k).value);
  if (await command('rates', args)) showMessage('learning rates changed');
});
for (const b of document.querySelectorAll('button[data-dir]')) {
  b.addEventListener('click', () => command('head-step', { direction: b.dataset.dir }));
}
$('head-go').addEventListener('click', () =>
  command('head', { yaw_rad: Number($('head-yaw').value), pitch_rad: Number($('head-pitch').value) }));

async function change(args) {
  const r = await command('change', args);
  if (r) showMessage(`environment change ${r.outcome}${r.detail ? ': ' + r.detail : ''}`);
}
$('apply-scenario').addEventListener('click', () =>
  change({ kind: 'scenario', scenario: $('scenario-name').value.trim() || $('scenario').value }));
$('apply-rotate').addEventListener('click', () =>
  change({ kind: 'rotate-body', yaw_rad: Number($('rotate-yaw').value) }));
$('randomize').addEventListener('click', () =>
  change({ kind: 'randomize', seed: Math.floor(Math.random() * 1e9) }));
$('place-target').addEventListener('click', () => {
  state.placing = !state.placing;
  $('camera-wrap').classList.toggle('placing', state.placing);
  $('place-target').textContent = state.placing ? 'click on the image… (cancel)' : 'click the image to place the target';
});
$('camera').addEventListener('click', (ev) => {
  if (!state.placing) return;
  const box = $('camera').getBoundingClientRect();
  const x = (ev.clientX - box.left) / box.width, y = (ev.clientY - box.top) / box.height;
  $('place-target').click();
  change({ kind: 'target-at-pixel', x: Math.min(1, Math.max(0, x)), y: Math.min(1, Math.max(0, y)) });
});
$('save').addEventListener('click', async () => {
  const r = await command('save', { name: $('save-name').value.trim(), overwrite: $('save-overwrite').checked });
  if (r) { showMessage(`saved ${r.classifiers} classifiers to ${r.file}`); refreshFiles(); }
});
$('load').addEventListener('click', async () => {
  const r = await command('load', { name: $('load-name').value });
  if (r) showMessage(`loaded ${r.classifiers} classifiers from ${r.file}`);
});

// Every trial of the session as CSV (the plots keep only the newest ones).
$('download-trials').addEventListener('click', () => {
  const a = document.createElement('a');
  a.href = 'api/trials.csv';
  a.download = 'naoxcs-trials.csv';
  document.body.append(a);
  a.click();
  a.remove();
});

// --- streams -----------------------------------------------------------------------------------
function connect() {
  const events = new EventSource('api/events?since=' + (state.trials.n.length ? state.trials.n[state.trials.n.length - 1] : 0));
  events.addEventListener('state', (e) => render(JSON.parse(e.data)));
  events.addEventListener('trial', (e) => addTrial(JSON.parse(e.data)));
  events.onerror = () => {
    // EventSource reconnects by itself; the banner says why nothing moves meanwhile.
    const warn = $('warnings');
    warn.textContent = 'the console does not answer: is naoxcs-client still running? (retrying)';
    warn.classList.remove('hidden');
  };
}

async function boot() {
  try {
    const res = await fetch('api/trials');
    for (const t of await res.json()) addTrial(t);
  } catch (e) { /* the stream catches up */ }
  refreshFiles();
  connect();
  // Set only now: a never-ending MJPEG response would otherwise hold the page's load event.
  $('camera').src = streamUrl();
}
window.addEventListener('load', boot);
