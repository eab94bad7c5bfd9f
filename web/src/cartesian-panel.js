// Moves the grip point in Cartesian space through the server's IK: small steps in x, y, z and
// pitch, or straight to a typed pose. When the arm cannot get there the server's reason is shown
// beside the controls, and the 3D view marks the target either way.
import { $, el, fmt } from './dom.js';
import * as store from './store.js';
import * as api from './api-client.js';
import { commandWithReason } from './command.js';
import { refreshControls } from './controls.js';
import { readProgramCheck } from './contract.js';

// The typed pose is planned (never moved to) as the operator types, for the supply's figure of
// the next move: a one-step program's check is the server's plan of exactly that move.
const PLAN_AFTER_MS = 300;
let planTimer = null;

const AXES = [
  { key: 'x', label: 'x', field: 'dx_mm', unit: 'mm', pose: 'x_mm' },
  { key: 'y', label: 'y', field: 'dy_mm', unit: 'mm', pose: 'y_mm' },
  { key: 'z', label: 'z', field: 'dz_mm', unit: 'mm', pose: 'z_mm' },
  { key: 'pitch', label: 'pitch', field: 'dpitch_deg', unit: '°', pose: 'pitch_deg' },
];

function showReason(error) {
  const reason = $('#cartesian-reason');
  reason.textContent = error ? `Not moved: ${error.message}${error.code ? ` (${error.code})` : ''}` : '';
  reason.hidden = !error;
}

// reachable: null while the server is asked; a target refused for a keep-out zone is within
// reach but blocked, and names the zone.
function markTarget(target, reachable, error = null) {
  store.set('target', { ...target, reachable, blockedBy: error?.refused?.zone ?? null });
}

async function jogAxis(axis, direction) {
  const step = Number($(axis.unit === 'mm' ? '#cart-step-mm' : '#cart-step-deg').value) * direction;
  const body = { dx_mm: 0, dy_mm: 0, dz_mm: 0, dpitch_deg: 0, [axis.field]: step };
  const pose = store.get('pose') ?? {};
  const target = { x_mm: pose.x_mm, y_mm: pose.y_mm, z_mm: pose.z_mm, pitch_deg: pose.pitch_deg };
  target[axis.pose] = (target[axis.pose] ?? 0) + step;
  const { error } = await commandWithReason('Cartesian jog', 'POST', '/api/jog/cartesian', body);
  showReason(error);
  markTarget(target, !error, error);
}

async function moveToPose(event) {
  event.preventDefault();
  const target = {
    x_mm: Number($('#pose-x').value),
    y_mm: Number($('#pose-y').value),
    z_mm: Number($('#pose-z').value),
    pitch_deg: Number($('#pose-pitch').value),
  };
  markTarget(target, null);
  const { error } = await commandWithReason('Move to pose', 'POST', '/api/move/pose', target);
  showReason(error);
  markTarget(target, !error, error);
}

function axisRow(axis) {
  const button = (direction) => el('button', {
    type: 'button',
    class: 'jog-button',
    id: `cart-${axis.key}-${direction > 0 ? 'plus' : 'minus'}`,
    'aria-label': `${axis.label} ${direction > 0 ? '+' : '−'}`,
    dataset: { needs: 'arm' },
    onclick: () => jogAxis(axis, direction),
  }, direction > 0 ? '+' : '−');
  return el('tr', {},
    el('th', { scope: 'row', text: axis.label }),
    el('td', { class: 'jog-pair' }, button(-1), button(1)),
    el('td', { class: 'num', id: `pose-now-${axis.key}`, text: '—' }),
    el('td', { class: 'unit', text: axis.unit }),
  );
}

function showPose(pose) {
  for (const axis of AXES) $(`#pose-now-${axis.key}`).textContent = fmt(pose?.[axis.pose], 1);
}

function typedPose() {
  const pose = {
    x_mm: Number($('#pose-x').value),
    y_mm: Number($('#pose-y').value),
    z_mm: Number($('#pose-z').value),
    pitch_deg: Number($('#pose-pitch').value),
  };
  const filled = ['#pose-x', '#pose-y', '#pose-z', '#pose-pitch'].every((id) => $(id).value !== '');
  return filled && Object.values(pose).every(Number.isFinite) ? pose : null;
}

async function planTypedPose() {
  const pose = typedPose();
  if (!pose) {
    store.set('nextMove', null);
    return;
  }
  try {
    const check = readProgramCheck(await api.post('/api/programs/check', { steps: [{ move_pose: pose }] }));
    store.set('nextMove', { pose, check });
  } catch (error) {
    // Not planned (the link or the token away): no figure rather than a stale one.
    store.set('nextMove', null);
    if (error.status !== 0 && error.status !== 401) throw error;
  }
}

function schedulePlan() {
  clearTimeout(planTimer);
  planTimer = setTimeout(() => planTypedPose().catch(() => {}), PLAN_AFTER_MS);
}

function fillFromCurrent() {
  const pose = store.get('pose') ?? {};
  $('#pose-x').value = fmt(pose.x_mm, 1).replace('—', '');
  $('#pose-y').value = fmt(pose.y_mm, 1).replace('—', '');
  $('#pose-z').value = fmt(pose.z_mm, 1).replace('—', '');
  $('#pose-pitch').value = fmt(pose.pitch_deg, 1).replace('—', '');
}

export function mountCartesianPanel() {
  $('#cartesian-rows').replaceChildren(...AXES.map(axisRow));
  $('#pose-form').addEventListener('submit', moveToPose);
  $('#pose-fill').addEventListener('click', () => {
    fillFromCurrent();
    schedulePlan();
  });
  $('#pose-form').addEventListener('input', schedulePlan);
  store.on('pose', showPose);
  refreshControls();
}
