// The naoxcs console page: everything comes from the client's JSON API and its two streams
// (/api/events for state and finished trials, /api/stream.mjpg for the camera). messages.js
// (commands and their messages) and plots.js (the per-trial plots) are loaded before it.
'use strict';

const state = { last: null, placing: false, sort: 'fitness', order: 'desc', populationVersion: -1, lastEventAt: 0 };
window.naoxcsState = state;

function fmt(x, digits = 2) { return typeof x === 'number' ? x.toFixed(digits) : '—'; }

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
function render(s) { timed('render', () => renderState(s)); }
function renderState(s) {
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
  if (plotKey !== state.plotKey) {
    state.plotKey = plotKey;
    plotView.markers = s.markers || [];
    plotView.optimum = s.world.optimal_steps;
    scheduleRedraw();
  }
  clearSettled(s);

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
// Each command's answer or refusal shows in its panel's message slot.
const simple = { start: ['start', 'msg-learning'], pause: ['pause', 'msg-learning'], step: ['step', 'msg-learning'],
                 stop: ['stop', 'msg-learning'], 'head-reset': ['head-reset', 'msg-head'],
                 release: ['release', 'message'], 'confirm-change': ['confirm-change', 'msg-environment'] };
for (const [id, [name, slot]] of Object.entries(simple)) $(id).addEventListener('click', () => command(name, {}, slot));
$('estop').addEventListener('click', async () => {
  const r = await command('emergency-stop');
  // Said until the stop is released.
  if (r) say('message', r.halt_answered ? 'emergency stop: the head is halted' :
             'emergency stop engaged, but the robot did not confirm the halt',
             { error: !r.halt_answered, clearWhen: (s) => !!s && !s.halted });
});
// Esc is the emergency stop wherever the focus is (the button says so).
document.addEventListener('keydown', (ev) => {
  if (ev.key === 'Escape') { ev.preventDefault(); $('estop').click(); }
});
$('mode').addEventListener('change', () => command('mode', { mode: $('mode').value }, 'msg-learning'));
$('strategy').addEventListener('change', () => command('strategy', { strategy: $('strategy').value }, 'msg-learning'));
$('apply-rates').addEventListener('click', async () => {
  const rates = numbers('msg-rates', ['beta_p', 'beta_eps', 'beta_f']);
  if (rates && await command('rates', rates, 'msg-rates')) say('msg-rates', 'learning rates changed');
});
for (const b of document.querySelectorAll('button[data-dir]')) {
  b.addEventListener('click', () => command('head-step', { direction: b.dataset.dir }, 'msg-head'));
}
$('head-go').addEventListener('click', () => {
  const n = numbers('msg-head', ['head-yaw', 'head-pitch']);
  if (n) command('head', { yaw_rad: n['head-yaw'], pitch_rad: n['head-pitch'] }, 'msg-head');
});

async function change(args) {
  const r = await command('change', args, 'msg-environment');
  if (r) say('msg-environment', `environment change ${r.outcome}${r.detail ? ': ' + r.detail : ''}`);
}
$('apply-scenario').addEventListener('click', () =>
  change({ kind: 'scenario', scenario: $('scenario-name').value.trim() || $('scenario').value }));
$('apply-rotate').addEventListener('click', () => {
  const n = numbers('msg-environment', ['rotate-yaw']);
  if (n) change({ kind: 'rotate-body', yaw_rad: n['rotate-yaw'] });
});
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
  const name = $('save-name').value.trim();
  if (!name) { say('msg-population', `${labelOf('save-name')} is required`, { error: true, clearWhen: () => $('save-name').value.trim() !== '' }); return; }
  const r = await command('save', { name, overwrite: $('save-overwrite').checked }, 'msg-population');
  if (r) { say('msg-population', `saved ${r.classifiers} classifiers to ${r.file}`); refreshFiles(); }
});
$('load').addEventListener('click', async () => {
  if (!$('load-name').value) { say('msg-population', 'no population file to load (save one first)', { error: true }); return; }
  const r = await command('load', { name: $('load-name').value }, 'msg-population');
  if (r) say('msg-population', `loaded ${r.classifiers} classifiers from ${r.file}`);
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
  const events = new EventSource('api/events?since=' + lastTrialNumber());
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
  // The console served the page with the camera stream started (index.html's src). A browser
  // that restored a checked red-mask box (a reload) needs the mask stream instead, and a stream
  // that failed before the error handler above was there (or a page without one) starts now.
  const camera = $('camera');
  if ($('mask-toggle').checked || (camera.complete && camera.naturalWidth === 0)) camera.src = streamUrl();
  // The state at once, while the plot history loads; the event stream follows the history so
  // that it sends only the trials after it.
  fetch('api/state', { cache: 'no-store' }).then((r) => r.ok ? r.json() : null)
    .then((s) => { if (s && !state.last) render(s); }).catch(() => {});
  try {
    await loadHistory();
  } catch (e) { /* the stream catches up */ }
  refreshFiles();
  connect();
}
// At DOMContentLoaded: the scripts are the body's last elements, so the page is parsed and they
// have run; the load event waits for the first camera frame as well.
document.addEventListener('DOMContentLoaded', boot);
