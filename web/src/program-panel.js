// The program editor: the saved programs, one program's steps with every field editable (nested
// repeats too), reordered, duplicated and deleted, the arm's present pose inserted as a step
// (teach by jogging), saved, checked by the server (its time, its peak current against the budget,
// each step's time, the grip point's path and a ghost arm playing it in the 3D view, the step
// that fails and why), run (optionally a step at a time) and steered, the running step marked;
// and a program imported from or exported to a file in the same shape.
import { $, el, fmt, clockTime } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { commandWithReason } from './command.js';
import { refreshControls } from './controls.js';
import { showError, showInfo } from './notices.js';
import { loadKeepOut } from './keep-out-panel.js';
import {
  JOINTS, JOINT_LABELS, STEP_KINDS, stepKind, readProgramSummaries, readProgram, readProgramCheck,
  readProgramRun, readProgramRuns, RUN_STATES, ACTIVE_RUN,
} from './contract.js';

const ARM_JOINTS = JOINTS.filter((name) => name !== 'gripper');

const KIND_LABELS = {
  move_joints: 'Move the joints',
  move_pose: 'Move the grip point',
  gripper: 'Gripper',
  wait: 'Wait',
  wait_ir: 'Wait for the IR sensor',
  repeat: 'Repeat',
  sort_cycle: 'Sort one object',
  speed: 'Speed',
};

// What a duration the server could not know exactly stands for.
const INEXACT = { wait_ir: 'at most: its timeout', sort_cycle: 'at least: only its move to the measuring pose' };

let program = { name: '', description: '', steps: [], version: null, saved_at: null };
let dirty = false;
let check = null;
// A run refused for a step: {step, code, message}, marked like a failing check.
let refusal = null;

const round1 = (value) => Math.round(value * 10) / 10;

// A zone the server named that this page has not seen (added elsewhere): fetched, so the 3D view
// and the Keep-out panel show what the program ran into.
function knowZone(zone) {
  if (zone && !store.get('keepOut')?.zones.some((known) => known.name === zone)) loadKeepOut();
}

function presentPose() {
  const byName = new Map((store.get('joints') ?? []).map((joint) => [joint.name, joint.angle_deg]));
  const angles = ARM_JOINTS.map((name) => byName.get(name) ?? null);
  if (angles.includes(null)) return null;
  const opening = store.get('gripper')?.opening_mm ?? null;
  return { angles_deg: angles.map(round1), ...(opening === null ? {} : { gripper_mm: round1(opening) }) };
}

function newStep(kind) {
  const pose = store.get('pose');
  switch (kind) {
    case 'move_joints': return { move_joints: presentPose() ?? { angles_deg: [0, 90, -90, 0, 0] } };
    case 'move_pose': return { move_pose: { x_mm: round1(pose?.x_mm ?? 200), y_mm: round1(pose?.y_mm ?? 0), z_mm: round1(pose?.z_mm ?? 120), pitch_deg: round1(pose?.pitch_deg ?? -90), path: 'joint' } };
    case 'gripper': return { gripper: { action: 'open' } };
    case 'wait': return { wait: { duration_s: 1 } };
    case 'wait_ir': return { wait_ir: { below_mm: 100, timeout_s: 10 } };
    case 'repeat': return { repeat: { times: 2, steps: [{ wait: { duration_s: 0.5 } }] } };
    case 'sort_cycle': return { sort_cycle: { mode: 2 } };
    default: return { speed: { percent: 50 } };
  }
}

// Any change to the document: the last check and a refusal were for the document as it was.
function edited() {
  dirty = true;
  check = null;
  refusal = null;
  store.set('programPreview', null);
  clearInvalid();
  showCheck();
  showStatus();
}

function restructured() {
  edited();
  showSteps();
}

function numberInput(body, key, field, { label, optional = false, min, max, step = 'any' }) {
  const input = el('input', { type: 'number', step, min, max, value: body[key] ?? '', 'aria-label': label, dataset: { field: `${field}.${key}` } });
  input.addEventListener('input', () => {
    const text = input.value.trim();
    // An empty required field is sent as null, for the server to name it.
    if (text === '' && optional) delete body[key];
    else body[key] = text === '' ? null : Number(text);
    edited();
  });
  return input;
}

function labelled(text, control) {
  return el('label', { class: 'step-field' }, el('span', { text }), control);
}

function numberField(text, body, key, field, options = {}) {
  return labelled(text, numberInput(body, key, field, { label: text, ...options }));
}

function selectInput(label, options, value, field, onChange) {
  const select = el('select', { 'aria-label': label, dataset: field ? { field } : null },
    ...options.map(([optionValue, text]) => el('option', { value: optionValue, text, selected: optionValue === value })));
  select.addEventListener('change', () => onChange(select.value));
  return select;
}

function jointFields(body, field) {
  const angles = body.angles_deg;
  return [
    ...ARM_JOINTS.map((name, i) => {
      const input = el('input', { type: 'number', step: 'any', value: angles[i] ?? '', 'aria-label': `${JOINT_LABELS[name]} (°)`, dataset: { field: `${field}.angles_deg[${i}]` } });
      input.addEventListener('input', () => {
        angles[i] = input.value.trim() === '' ? null : Number(input.value);
        edited();
      });
      return labelled(`${JOINT_LABELS[name]} °`, input);
    }),
    numberField('Gripper mm (optional)', body, 'gripper_mm', field, { optional: true }),
  ];
}

function poseFields(body, field) {
  return [
    numberField('x mm', body, 'x_mm', field),
    numberField('y mm', body, 'y_mm', field),
    numberField('z mm', body, 'z_mm', field),
    numberField('pitch °', body, 'pitch_deg', field),
    numberField('roll ° (optional)', body, 'roll_deg', field, { optional: true }),
    labelled('path', selectInput('Path', [['joint', 'joint (each joint straight)'], ['line', 'line (the grip point straight)']], body.path ?? 'joint', `${field}.path`, (value) => {
      body.path = value;
      edited();
    })),
  ];
}

function gripperFields(body, field) {
  const how = 'opening_mm' in body ? 'opening' : body.action ?? 'open';
  const fields = [labelled('the gripper', selectInput('Gripper action', [['open', 'open'], ['close', 'close'], ['opening', 'to an opening']], how, `${field}.action`, (value) => {
    delete body.action;
    delete body.opening_mm;
    if (value === 'opening') body.opening_mm = 20;
    else body.action = value;
    restructured();
  }))];
  if (how === 'opening') fields.push(numberField('opening mm', body, 'opening_mm', field, { min: 0 }));
  return fields;
}

function waitIrFields(body, field) {
  const side = 'above_mm' in body ? 'above_mm' : 'below_mm';
  const distance = numberInput(body, side, field, { label: 'distance (mm)', min: 0 });
  return [
    labelled('until the distance is', selectInput('Below or above', [['below_mm', 'below'], ['above_mm', 'above']], side, null, (value) => {
      // Renamed in place, so an exported file keeps its order of fields.
      const renamed = Object.entries(body).map(([key, mm]) => [key === side ? value : key, mm]);
      for (const key of Object.keys(body)) delete body[key];
      Object.assign(body, Object.fromEntries(renamed));
      restructured();
    })),
    labelled('mm', distance),
    numberField('timeout s', body, 'timeout_s', field, { min: 0 }),
  ];
}

function kindFields(kind, body, field) {
  switch (kind) {
    case 'move_joints': return jointFields(body, field);
    case 'move_pose': return poseFields(body, field);
    case 'gripper': return gripperFields(body, field);
    case 'wait': return [numberField('seconds', body, 'duration_s', field, { min: 0 })];
    case 'wait_ir': return waitIrFields(body, field);
    case 'repeat': return [numberField('times', body, 'times', field, { min: 1, max: 1000, step: 1 })];
    case 'sort_cycle': return [
      labelled('mode', selectInput('Sort mode', [['1', '1'], ['2', '2'], ['3', '3']], String(body.mode), `${field}.mode`, (value) => {
        body.mode = Number(value);
        edited();
      })),
      numberField('none once the area is empty for s (optional)', body, 'until_empty_s', field, { optional: true, min: 0.1 }),
    ];
    default: return [numberField('per cent of full speed, for the moves after it', body, 'percent', field, { min: 1, max: 100 })];
  }
}

function kindOptions() {
  return Object.keys(STEP_KINDS).map((kind) => el('option', { value: kind, text: KIND_LABELS[kind] }));
}

function stepButton(text, label, onclick) {
  return el('button', { type: 'button', class: 'small', 'aria-label': label, text, onclick, disabled: !onclick });
}

// One step: its address ("3.2"), kind, label and fields, the buttons that move, duplicate and
// delete it within `siblings`, and, for a repeat, its own steps. `field` is its path in the
// document as the server names a field at fault ("steps[2].repeat.steps[1]").
function stepItem(step, index, siblings, address, field) {
  const kind = stepKind(step);
  const move = (delta) => {
    siblings.splice(index + delta, 0, siblings.splice(index, 1)[0]);
    restructured();
  };
  const label = el('input', { type: 'text', value: step.label ?? '', placeholder: 'label (optional)', 'aria-label': `Label of step ${address}`, dataset: { field: `${field}.label` } });
  label.addEventListener('input', () => {
    if (label.value === '') delete step.label;
    else step.label = label.value;
    edited();
  });
  const body = step[kind];
  const inner = kind === 'repeat' ? [
    stepList(body.steps, `${address}.`, `${field}.repeat.steps`),
    addRow(`Add a step inside step ${address}`, (newKind) => {
      body.steps.push(newStep(newKind));
      restructured();
    }),
  ] : [];
  return el('li', { class: 'program-step', dataset: { step: address, field, kind } },
    el('div', { class: 'step-head' },
      el('span', { class: 'step-number', text: address }),
      el('strong', { text: KIND_LABELS[kind] }),
      label,
      el('span', { class: 'step-buttons' },
        stepButton('↑', `Move step ${address} up`, index > 0 ? () => move(-1) : null),
        stepButton('↓', `Move step ${address} down`, index < siblings.length - 1 ? () => move(1) : null),
        stepButton('Duplicate', `Duplicate step ${address}`, () => {
          siblings.splice(index + 1, 0, structuredClone(step));
          restructured();
        }),
        stepButton('Delete', `Delete step ${address}`, () => {
          siblings.splice(index, 1);
          restructured();
        }))),
    el('div', { class: 'step-fields' }, ...kindFields(kind, body, `${field}.${kind}`)),
    ...inner,
    el('p', { class: 'step-check' }),
    el('p', { class: 'step-failure' }));
}

function stepList(steps, prefix, field) {
  return el('ol', { class: 'program-steps' }, ...steps.map((step, i) => stepItem(step, i, steps, `${prefix}${i + 1}`, `${field}[${i}]`)));
}

function addRow(label, onAdd) {
  const kind = el('select', { 'aria-label': `${label}: kind` }, ...kindOptions());
  return el('div', { class: 'row' }, kind, el('button', { type: 'button', class: 'small', text: 'Add', 'aria-label': label, onclick: () => onAdd(kind.value) }));
}

function showSteps() {
  const list = stepList(program.steps, '', 'steps');
  list.id = 'program-steps';
  list.dataset.field = 'steps';
  if (!program.steps.length) list.append(el('li', { class: 'muted', text: 'No steps yet: jog the arm and insert its pose, or add a step.' }));
  $('#program-steps').replaceWith(list);
  markSteps();
  refreshControls($('#program-panel'));
}

function showStatus() {
  const saved = program.version === null ? 'not saved yet' : `version ${program.version}, saved ${clockTime(Date.parse(program.saved_at))}`;
  $('#program-status').textContent = `${program.name ? `“${program.name}”` : 'New program'}: ${saved}${dirty && program.version !== null ? '; changed since: save to run the changes' : ''}`;
  showRun(store.get('programRun'));
}

function showProgram(loaded) {
  program = loaded;
  dirty = loaded.version === null;
  check = null;
  refusal = null;
  store.set('programPreview', null);
  $('#program-name').value = program.name;
  $('#program-description').value = program.description;
  clearInvalid();
  showSteps();
  showCheck();
  showStatus();
}

function showList(summaries) {
  const rows = summaries.map((summary) => el('li', { dataset: { program: summary.name } },
    el('button', { type: 'button', class: 'small', text: 'Open', 'aria-label': `Open program ${summary.name}`, onclick: () => openProgram(summary.name) }),
    el('strong', { text: summary.name }),
    el('span', { class: 'muted', text: ` ${summary.description ? `${summary.description} · ` : ''}${summary.step_count} steps · version ${summary.version}` })));
  $('#program-list').replaceChildren(...(rows.length ? rows : [el('li', { class: 'muted', text: 'No programs saved yet.' })]));
}

export async function loadPrograms() {
  try {
    showList(readProgramSummaries(await api.get('/api/programs')));
    const { runs } = readProgramRuns(await api.get('/api/program-runs', { limit: 1 }));
    if (!store.get('programRun') && runs.length) store.set('programRun', runs[0]);
  } catch (error) {
    if (error.status !== 0) showError('Load the programs', error);
  }
}

// Leaving unsaved changes asks first; nothing else does.
function mayDiscard() {
  return !dirty || !program.steps.length || window.confirm(`Discard the unsaved changes to ${program.name ? `“${program.name}”` : 'this program'}?`);
}

async function openProgram(name) {
  if (!mayDiscard()) return;
  try {
    showProgram(readProgram(await api.get(`/api/programs/${encodeURIComponent(name)}`)));
  } catch (error) {
    showError(`Open program “${name}”`, error);
  }
}

function programDocument() {
  return { name: program.name, description: program.description, steps: program.steps };
}

const LAST_PART = /(\.[^.[\]]+|\[\d+\])$/;

// A refused document's field ("steps[2].move_pose.x_mm") marked where the editor shows it, or at
// the nearest part of it that is shown (its step, the list).
function showInvalid(error) {
  $('#program-error').textContent = error ? `${error.message} (${error.code}${error.field ? `, field ${error.field}` : ''}${error.step ? `, step ${error.step}` : ''})` : '';
  let field = error?.field;
  while (field) {
    const found = [...$('#program-panel').querySelectorAll('[data-field]')].find((node) => node.dataset.field === field);
    if (found) {
      found.classList.add('invalid');
      if (found.matches('input, select')) found.focus();
      return;
    }
    field = LAST_PART.test(field) ? field.replace(LAST_PART, '') : null;
  }
}

function clearInvalid() {
  $('#program-error').textContent = '';
  for (const node of $('#program-panel').querySelectorAll('.invalid')) node.classList.remove('invalid');
}

function nameIsValid() {
  return $('#program-name').reportValidity();
}

async function save() {
  if (!nameIsValid()) return;
  clearInvalid();
  const { name } = program;
  const { answer, error } = await commandWithReason(`Save program “${name}”`, 'PUT', `/api/programs/${encodeURIComponent(name)}`, programDocument());
  showInvalid(error);
  if (!answer) return;
  const saved = readProgram(answer, 'PUT /api/programs/{name}');
  showProgram(saved);
  showInfo(`Saved “${saved.name}” as version ${saved.version}.`);
  loadPrograms();
}

// The frames the 3D view's ghost plays: from the arm's present pose, each checked step (the check
// lists a repeat's steps once per pass) holding the pose before it until it starts and reaching its
// end pose when it ends.
function previewOf(checked) {
  const steps = checked.steps.filter((step) => step.end_angles_deg);
  const start = presentPose();
  let before = start ? { angles: start.angles_deg, gripper_mm: start.gripper_mm ?? null } : null;
  const frames = [];
  for (const step of steps) {
    if (before) frames.push({ t_s: step.start_s, ...before });
    before = { angles: step.end_angles_deg, gripper_mm: step.end_gripper_mm };
    frames.push({ t_s: step.start_s + step.duration_s, ...before });
  }
  return { points: steps.flatMap((step) => step.path_mm), frames };
}

async function runCheck() {
  clearInvalid();
  const body = programDocument();
  if (!body.name) delete body.name;
  const { answer, error } = await commandWithReason('Check the program', 'POST', '/api/programs/check', body);
  showInvalid(error);
  if (!answer) return;
  check = readProgramCheck(answer);
  refusal = null;
  knowZone(check.failure?.zone);
  store.set('programPreview', previewOf(check));
  showCheck();
}

const passText = (pass) => (pass?.length ? ` (pass ${pass.join('.')})` : '');

function showCheck() {
  const summary = $('#program-check-summary');
  const meter = $('#program-peak');
  meter.hidden = !check;
  $('#program-replay').hidden = !check?.steps.length;
  if (!check) {
    summary.textContent = '';
    delete summary.dataset.ok;
    markSteps();
    return;
  }
  meter.max = check.budget_ma;
  meter.high = check.budget_ma * 0.9;
  meter.value = Math.min(check.peak_ma, check.budget_ma);
  const peak = `peak ${fmt(check.peak_ma, 0, 'mA')} of the ${fmt(check.budget_ma, 0, 'mA')} budget (${fmt((check.peak_ma / check.budget_ma) * 100, 0)} %), ${torqueText(check)}`;
  const failure = check.failure;
  summary.dataset.ok = String(check.ok);
  summary.textContent = check.ok
    ? `Checked: ${fmt(check.duration_s, 1, 's')} in all; ${peak}.`
    : `Fails at step ${failure?.step ?? '?'}${passText(failure?.pass)}: ${failure?.message ?? 'no reason given'} (${failure?.code ?? '?'}). Up to there: ${fmt(check.duration_s, 1, 's')}; ${peak}.`;
  markSteps();
}

// The paper's torque table along the way: the servo nearest its rating.
function torqueText(figures) {
  const joint = (JOINT_LABELS[figures.torque_joint] ?? figures.torque_joint).toLowerCase();
  return `${fmt(figures.torque_share * 100, 0)} % of the ${joint} servo's rating`;
}

// A repeat's time: its steps', every pass.
function repeatText(address) {
  const inside = (check?.steps ?? []).filter((entry) => entry.step.startsWith(`${address}.`));
  if (!inside.length) return '';
  const seconds = inside.reduce((sum, entry) => sum + entry.duration_s, 0);
  return `${fmt(seconds, 1, 's')} in all, every pass · peak ${fmt(Math.max(...inside.map((entry) => entry.peak_ma)), 0, 'mA')}`;
}

function timeText(entries) {
  const seconds = entries.reduce((sum, entry) => sum + entry.duration_s, 0);
  const peak = Math.max(...entries.map((entry) => entry.peak_ma));
  const heaviest = entries.reduce((most, entry) => (entry.torque_share > most.torque_share ? entry : most));
  const inexact = entries.some((entry) => !entry.exact) ? ` (${INEXACT[entries[0].kind] ?? 'estimated'})` : '';
  const time = entries.length === 1 ? fmt(seconds, 1, 's') : `${entries.length} passes, ${fmt(seconds, 1, 's')} in all`;
  return `${time}${inexact} · peak ${fmt(peak, 0, 'mA')} · ${torqueText(heaviest)}`;
}

// Each step's time from the check, the failing or refused step with its reason, the running step.
function markSteps() {
  const byStep = new Map();
  for (const entry of check?.steps ?? []) byStep.set(entry.step, [...(byStep.get(entry.step) ?? []), entry]);
  const failing = check?.failure ?? refusal;
  const run = store.get('programRun');
  const running = run && ACTIVE_RUN.has(run.state) && run.program === program.name ? run.step : null;
  for (const item of document.querySelectorAll('#program-steps li[data-step]')) {
    const address = item.dataset.step;
    const entries = byStep.get(address);
    $(':scope > .step-check', item).textContent = entries ? timeText(entries) : item.dataset.kind === 'repeat' ? repeatText(address) : '';
    const fails = failing?.step === address;
    item.classList.toggle('failing', fails);
    const zone = fails && failing.zone ? ` — keep-out zone “${failing.zone}”` : '';
    $(':scope > .step-failure', item).textContent = fails ? `Fails${passText(failing.pass)}: ${failing.message} (${failing.code})${zone}` : '';
    item.classList.toggle('running', running === address);
  }
}

async function run() {
  if (!nameIsValid()) return;
  const body = { version: program.version, step_mode: $('#program-step-mode').checked };
  const { answer, error } = await commandWithReason(`Run program “${program.name}”`, 'POST', `/api/programs/${encodeURIComponent(program.name)}/run`, body);
  showInvalid(error);
  if (error?.step) {
    refusal = { step: error.step, pass: [], code: error.code, message: error.message, zone: error.refused?.zone ?? null };
    knowZone(refusal.zone);
    markSteps();
  }
  if (answer) store.set('programRun', readProgramRun(answer, 'POST /api/programs/{name}/run'));
}

async function steer(action, label) {
  const { answer } = await commandWithReason(label, 'POST', `/api/program-runs/current/${action}`);
  if (answer) store.set('programRun', readProgramRun(answer, `POST /api/program-runs/current/${action}`));
}

function showRun(current) {
  const active = Boolean(current && ACTIVE_RUN.has(current.state));
  const line = $('#program-run-state');
  if (current) {
    const where = current.step ? ` at step ${current.step}${passText(current.pass)}` : '';
    const mode = current.step_mode ? ', step by step' : '';
    line.textContent = `Run ${current.id} of “${current.program}” version ${current.version}${mode}: ${RUN_STATES[current.state] ?? current.state}${where} · ${current.steps_done} of ${current.steps_total} steps done${current.message ? ` — ${current.message}` : ''}`;
    line.dataset.state = current.state;
  } else {
    line.textContent = 'No program has run yet.';
    delete line.dataset.state;
  }
  const paused = current?.state === 'paused';
  $('#program-run').dataset.idle = String(active || dirty || program.version === null);
  $('#program-pause').hidden = paused;
  $('#program-resume').hidden = !paused;
  $('#program-resume').textContent = current?.step_mode ? 'Run the next step' : 'Resume';
  $('#program-pause').dataset.idle = String(!active || current.state !== 'running');
  $('#program-resume').dataset.idle = String(!paused);
  $('#program-stop').dataset.idle = String(!active || current.state === 'stopping');
  $('#program-abort').dataset.idle = String(!active);
  markSteps();
  refreshControls($('#program-panel'));
}

function insertPresentPose() {
  const pose = presentPose();
  if (!pose) return showError('Insert the current pose', new Error("the arm's joints are not known: wake the arm first"));
  program.steps.push({ move_joints: pose });
  restructured();
}

// A file's steps must be ones the editor can show: each exactly one known kind (and an optional
// label), joint angles a list, a repeat's steps a list. Its values are the server's to judge.
function fileProblem(steps, where) {
  if (!Array.isArray(steps)) return `${where} is not a list of steps`;
  for (const [i, step] of steps.entries()) {
    const at = `${where}[${i}]`;
    const kinds = Object.keys(step ?? {}).filter((key) => key !== 'label');
    const kind = stepKind(step);
    if (kinds.length !== 1 || !kind) return `${at} must have exactly one of ${Object.keys(STEP_KINDS).join(', ')}`;
    if (step[kind] === null || typeof step[kind] !== 'object') return `${at}.${kind} is not an object`;
    if (kind === 'move_joints' && !Array.isArray(step[kind].angles_deg)) return `${at}.move_joints.angles_deg is not a list`;
    if (kind === 'repeat') {
      const inner = fileProblem(step[kind].steps, `${at}.repeat.steps`);
      if (inner) return inner;
    }
  }
  return null;
}

async function importFile() {
  const input = $('#program-import');
  const file = input.files[0];
  input.value = '';
  if (!file || !mayDiscard()) return;
  let parsed;
  try {
    parsed = JSON.parse(await file.text());
  } catch (error) {
    return showError(`Import ${file.name}`, new Error(`not JSON: ${error.message}`));
  }
  const problem = parsed && typeof parsed === 'object' ? fileProblem(parsed.steps, 'steps') : 'the file is not a program (an object with "steps")';
  if (problem) return showError(`Import ${file.name}`, new Error(problem));
  const name = typeof parsed.name === 'string' ? parsed.name : file.name.replace(/\.json$/i, '');
  showProgram({ name, description: typeof parsed.description === 'string' ? parsed.description : '', steps: parsed.steps, version: null, saved_at: null });
  showInfo(`Imported ${file.name}: ${parsed.steps.length} steps. Check it, and save it to keep it.`);
}

function exportFile() {
  const text = `${JSON.stringify(programDocument(), null, 2)}\n`;
  const link = el('a', { href: URL.createObjectURL(new Blob([text], { type: 'application/json' })), download: `${program.name || 'program'}.json` });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}

export function mountProgramPanel() {
  $('#program-add-kind').replaceChildren(...kindOptions());
  $('#program-add').addEventListener('click', () => {
    program.steps.push(newStep($('#program-add-kind').value));
    restructured();
  });
  $('#program-insert-pose').addEventListener('click', insertPresentPose);
  $('#program-name').addEventListener('input', () => {
    program.name = $('#program-name').value.trim();
    edited();
  });
  $('#program-description').addEventListener('input', () => {
    program.description = $('#program-description').value;
    edited();
  });
  $('#program-new').addEventListener('click', () => {
    if (mayDiscard()) showProgram({ name: '', description: '', steps: [], version: null, saved_at: null });
  });
  $('#program-import').addEventListener('change', importFile);
  $('#program-export').addEventListener('click', exportFile);
  $('#program-save').addEventListener('click', save);
  $('#program-check').addEventListener('click', runCheck);
  $('#program-replay').addEventListener('click', () => store.set('programPreview', store.get('programPreview')));
  $('#program-run').addEventListener('click', run);
  $('#program-pause').addEventListener('click', () => steer('pause', 'Pause the program'));
  $('#program-resume').addEventListener('click', () => steer('resume', 'Resume the program'));
  $('#program-stop').addEventListener('click', () => steer('stop', 'Stop the program after this step'));
  $('#program-abort').addEventListener('click', () => steer('abort', 'Abort the program'));
  store.on('programRun', showRun);
  showProgram(program);
}
