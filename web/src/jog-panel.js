// One row per joint: a −/+ pair (tap for a step, hold for continuous jog), its keyboard keys as
// in the paper's manual mode, and the joint's angle, servo pulse and limits.
import { $, el, fmt, isTyping } from './dom.js';
import * as store from './store.js';
import { JOINTS, JOINT_LABELS } from './contract.js';
import { pressJog, releaseJog, isHolding, installJogSafety } from './jog-hold.js';
import { command } from './command.js';
import { refreshControls, armPositionKnown } from './controls.js';

// The paper drove each servo from the keyboard; the upper key moves a joint +, the one below −.
export const JOG_KEYS = {
  base: ['q', 'a'],
  shoulder: ['w', 's'],
  elbow: ['e', 'd'],
  wrist: ['r', 'f'],
  wrist_rotate: ['t', 'g'],
  gripper: ['y', 'h'],
};

const KEY_TO_JOG = Object.fromEntries(
  Object.entries(JOG_KEYS).flatMap(([joint, [plus, minus]]) => [[plus, [joint, 1]], [minus, [joint, -1]]]),
);

function jogOptions() {
  return {
    step: Number($('#jog-step').value),
    speed: Number($('#jog-speed').value),
    onPress: markHeld,
  };
}

function markHeld() {
  for (const button of document.querySelectorAll('.jog-button[data-joint]')) {
    button.classList.toggle('held', isHolding(button.dataset.joint, Number(button.dataset.direction)));
  }
}

function release() {
  releaseJog();
  markHeld();
}

function jogButton(joint, direction) {
  const key = JOG_KEYS[joint][direction > 0 ? 0 : 1].toUpperCase();
  const sign = direction > 0 ? '+' : '−';
  const button = el('button', {
    type: 'button',
    class: 'jog-button',
    id: `jog-${joint}-${direction > 0 ? 'plus' : 'minus'}`,
    'aria-label': `${JOINT_LABELS[joint]} ${sign} (key ${key})`,
    'aria-keyshortcuts': key,
    dataset: { joint, direction: String(direction), needs: 'arm' },
  }, sign, el('kbd', { text: key }));
  button.addEventListener('pointerdown', (event) => {
    if (event.button !== 0) return;
    button.setPointerCapture(event.pointerId);
    pressJog(joint, direction, jogOptions());
  });
  button.addEventListener('pointerup', release);
  button.addEventListener('pointercancel', release);
  button.addEventListener('lostpointercapture', release);
  button.addEventListener('contextmenu', (event) => event.preventDefault());
  // Enter or Space on a focused button arrives as a click without a pointer: one step.
  button.addEventListener('click', (event) => {
    if (event.detail !== 0) return;
    pressJog(joint, direction, jogOptions());
    release();
  });
  return button;
}

function jointRow(joint) {
  return el('tr', { id: `joint-${joint}`, dataset: { joint } },
    el('th', { scope: 'row', text: JOINT_LABELS[joint] }),
    el('td', { class: 'jog-pair' }, jogButton(joint, -1), jogButton(joint, 1)),
    el('td', { class: 'num joint-angle', 'aria-live': 'off', dataset: { label: 'angle' }, text: '—' }),
    el('td', { class: 'num joint-pulse', dataset: { label: 'pulse' }, text: '—' }),
    el('td', { class: 'num joint-limits', dataset: { label: 'limits' }, text: '—' }),
    el('td', { class: 'joint-meter-cell' }, el('meter', { class: 'joint-meter', min: 0, max: 1, value: 0.5, 'aria-label': `${JOINT_LABELS[joint]} position within its limits` })),
  );
}

function limitsFor(joint, live) {
  const fromModel = (store.get('model')?.limits ?? []).find((limit) => limit.name === joint);
  if (joint === 'gripper') {
    const gripper = store.get('model')?.gripper;
    return { min: live?.min_mm ?? gripper?.min_mm, max: live?.max_mm ?? gripper?.max_mm };
  }
  return { min: live?.min_deg ?? fromModel?.min_deg, max: live?.max_deg ?? fromModel?.max_deg };
}

function showJoint(joint, value, pulse, live) {
  const row = $(`#joint-${joint}`);
  const { min, max } = limitsFor(joint, live);
  const unit = joint === 'gripper' ? ' mm' : '°';
  $('.joint-angle', row).textContent = value === null || value === undefined ? '—' : `${fmt(value, 1)}${unit}`;
  $('.joint-pulse', row).textContent = pulse === null || pulse === undefined ? '—' : `${Math.round(pulse)} µs`;
  $('.joint-limits', row).textContent = min === null || min === undefined ? '—' : `${fmt(min, 0)} … ${fmt(max, 0)}`;
  const meter = $('.joint-meter', row);
  meter.value = min !== null && min !== undefined && max > min && value !== null ? (value - min) / (max - min) : 0.5;
}

function showJoints() {
  for (const joint of store.get('joints') ?? []) {
    if (JOINTS.includes(joint.name) && joint.name !== 'gripper') showJoint(joint.name, joint.angle_deg, joint.pulse_us, joint);
  }
  const gripper = store.get('gripper');
  const gripperJoint = (store.get('joints') ?? []).find((joint) => joint.name === 'gripper');
  if (gripper?.opening_mm !== null && gripper?.opening_mm !== undefined) showJoint('gripper', gripper.opening_mm, gripper.pulse_us ?? gripperJoint?.pulse_us, gripper);
  else if (gripperJoint) showJoint('gripper', gripperJoint.angle_deg, gripperJoint.pulse_us, gripperJoint);
}

function onKeyDown(event) {
  if (isTyping(event) || event.ctrlKey || event.metaKey || event.altKey) return;
  const jog = KEY_TO_JOG[event.key.toLowerCase()];
  if (!jog) return;
  event.preventDefault();
  if (event.repeat || document.body.dataset.control !== 'granted' || armPositionKnown() !== true) return;
  pressJog(jog[0], jog[1], jogOptions());
}

function onKeyUp(event) {
  const jog = KEY_TO_JOG[event.key.toLowerCase()];
  if (jog && isHolding(jog[0], jog[1])) release();
}

export function mountJogPanel() {
  $('#joint-rows').replaceChildren(...JOINTS.map(jointRow));
  $('#gripper-open').addEventListener('click', () => command('Open gripper', 'POST', '/api/gripper', { action: 'open' }));
  $('#gripper-close').addEventListener('click', () => command('Close gripper', 'POST', '/api/gripper', { action: 'close' }));
  $('#jog-stop').addEventListener('click', () => command('Stop jog', 'POST', '/api/jog/stop'));
  document.addEventListener('keydown', onKeyDown);
  document.addEventListener('keyup', onKeyUp);
  installJogSafety();
  window.addEventListener('blur', markHeld);
  for (const key of ['joints', 'gripper', 'model']) store.on(key, showJoints);
  refreshControls();
}
