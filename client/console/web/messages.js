// The console page's commands and their messages. Each panel has its own message slot (an
// element with class "message"), next to the controls that caused it; a message names the page's
// controls (their data-label), never the API's arguments.
'use strict';

const $ = (id) => document.getElementById(id);

// The console puts this start's token into the page; every command carries it.
const token = document.querySelector('meta[name="naoxcs-token"]').content;

// The page's control for each argument of a command: an error about that argument (the answer's
// "field", or the argument named in its text) is told with the control's label.
const argumentControls = {
  rates: { beta_p: 'beta_p', beta_eps: 'beta_eps', beta_f: 'beta_f' },
  head: { yaw_rad: 'head-yaw', pitch_rad: 'head-pitch' },
  change: { yaw_rad: 'rotate-yaw', scenario: 'scenario-name' },
  save: { name: 'save-name', overwrite: 'save-overwrite' },
  load: { name: 'load-name' },
  mode: { mode: 'mode' },
  strategy: { strategy: 'strategy' },
};
// What each command is called on the page (its button or control).
const commandLabels = { rates: 'apply rates', head: 'move head', 'head-step': 'head step',
                        'head-reset': 'reset head', change: 'environment change', step: 'single step',
                        'confirm-change': 'confirm the change', 'emergency-stop': 'emergency stop' };

function labelOf(id) {
  const el = $(id);
  return el && el.dataset.label ? el.dataset.label : id;
}

// The server's message with the API's argument names replaced by the page's labels: 'beta_p'
// and beta_p=1.5 become “β_p”, overwrite=true “overwrite” ticked. A bad value (400) of an
// argument the text does not name is prefixed with its control's label.
function pageText(name, text, field, status) {
  const controls = argumentControls[name] || {};
  let out = text;
  for (const [arg, id] of Object.entries(controls)) {
    const label = `“${labelOf(id)}”`;
    const checkbox = $(id) && $(id).type === 'checkbox';
    out = out.replace(new RegExp(`\\b${arg}=(true|false)\\b`, 'g'),
                      (m, v) => (checkbox ? `${label} ${v === 'true' ? 'ticked' : 'unticked'}` : `${label}=${v}`));
    out = out.replace(new RegExp(`'${arg}'`, 'g'), label);
    // Names with an underscore are never words of the text.
    if (arg.includes('_')) out = out.replace(new RegExp(`\\b${arg}\\b`, 'g'), label);
  }
  if (status === 400 && field && controls[field] && !out.includes(labelOf(controls[field]))) {
    out = `${labelOf(controls[field])}: ${out}`;
  }
  return out;
}

// A slot shows one message; `clearWhen(state)` (optional) says when its condition has cleared.
const slots = {};
function slotOf(id) {
  if (!slots[id]) slots[id] = { el: $(id), clearWhen: null };
  return slots[id];
}
// An error stays until its condition clears or the panel's next command succeeds; other news
// (a success) goes after a few seconds, unless `clearWhen` says when.
function say(slotId, text, { error = false, clearWhen = null } = {}) {
  const s = slotOf(slotId);
  s.el.textContent = text;
  s.el.classList.toggle('error', error);
  s.el.classList.remove('hidden');
  s.clearWhen = clearWhen;
  clearTimeout(s.timer);
  if (!error && !clearWhen) s.timer = setTimeout(() => unsay(slotId), 4000);
}
function unsay(slotId) {
  const s = slotOf(slotId);
  clearTimeout(s.timer);
  s.el.textContent = '';
  s.el.classList.add('hidden');
  s.el.classList.remove('error');
  s.clearWhen = null;
}
// Clears every message whose condition has cleared (called with each state, and on input).
function clearSettled(s) {
  for (const [id, slot] of Object.entries(slots)) {
    if (slot.clearWhen && slot.clearWhen(s)) unsay(id);
  }
}
document.addEventListener('input', () => clearSettled(window.naoxcsState ? window.naoxcsState.last : null));
document.addEventListener('change', () => clearSettled(window.naoxcsState ? window.naoxcsState.last : null));

// The numbers in the controls `ids` ({id: number}), or null after saying in `slotId` that one is
// empty ("β_p is required") or not a number; nothing is sent then.
function numbers(slotId, ids) {
  const out = {};
  for (const id of ids) {
    const el = $(id);
    const label = labelOf(id);
    if (el.validity.badInput || (el.value.trim() !== '' && !Number.isFinite(Number(el.value)))) {
      say(slotId, `${label} must be a number`, { error: true, clearWhen: () => !el.validity.badInput && el.value.trim() !== '' });
      return null;
    }
    if (el.value.trim() === '') {
      say(slotId, `${label} is required`, { error: true, clearWhen: () => el.value.trim() !== '' });
      return null;
    }
    out[id] = Number(el.value);
  }
  return out;
}

// The values of `name`'s argument controls, to see whether the operator changed them.
function controlValues(name) {
  return Object.values(argumentControls[name] || {}).map((id) => ($(id) ? `${$(id).value}|${$(id).checked}` : ''));
}

async function fetchState() {
  try { return await (await fetch('api/state', { cache: 'no-store' })).json(); } catch (e) { return null; }
}

// POSTs one console command; returns the answer, or null after saying why in `slotId`. A
// success clears the slot. A refusal because of the run's state (409) clears when that state
// changes (released, paused, ...) or, when it is about an argument (a file that exists), when
// that command's controls change.
async function command(name, args = {}, slotId = 'message') {
  const title = commandLabels[name] || name;
  try {
    const res = await fetch('api/command/' + name, {
      method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Naoxcs-Token': token },
      body: JSON.stringify(args) });
    const body = await res.json();
    if (!res.ok) {
      let clearWhen = null;
      // The state the refusal was made in, as the console has it now (the page's may lag).
      const now = res.status === 409 && !body.field ? await fetchState() : null;
      if (res.status === 409 && body.field) {
        const before = JSON.stringify(controlValues(name));
        clearWhen = () => JSON.stringify(controlValues(name)) !== before;
      } else if (res.status === 409 && now) {
        clearWhen = (s) => !!s && (s.halted !== now.halted || s.run_state !== now.run_state);
      }
      say(slotId, `${title}: ${pageText(name, body.error, body.field, res.status)}`, { error: true, clearWhen });
      return null;
    }
    unsay(slotId);
    return body;
  } catch (e) {
    say(slotId, `${title}: the console is unreachable (${e.message})`, { error: true });
    return null;
  }
}
