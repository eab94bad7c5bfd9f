// Calibrating the servos, joint by joint: the reference pose drawn as a ghost in the 3D view, a
// button that moves the arm to it through the present calibration, the operator's jogs (the Jog
// panel) until the real arm matches, Record, and Save once both poses are recorded. Then each of
// the joint's end stops: jogged onto until it stops following, and marked.
import { $, el, fmt } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { refreshControls } from './controls.js';
import { JOINTS, JOINT_LABELS, readServoCalibration, readCalibratedJoint, readCalibrationSaved, readEndMarked } from './contract.js';
import { showError } from './notices.js';

const CALIBRATED = JOINTS.filter((name) => name !== 'gripper');
let joints = [];
let shownReference = 0;

function chosen() {
  return joints.find((joint) => joint.name === $('#calibration-joint').value) ?? null;
}

function describe(joint) {
  const c = joint.calibration;
  if (!c) return '';
  const source = joint.measured ? 'measured on this arm' : "the config's nominal";
  const reach = joint.reach_deg?.length === 2 ? ` · reaches ${fmt(joint.reach_deg[0], 1)}…${fmt(joint.reach_deg[1], 1)}°` : '';
  return `${fmt(c.us_per_deg, 2)} µs/° ${c.direction > 0 ? '' : 'reversed '}· neutral ${fmt(c.neutral_us, 1)} µs at ${fmt(c.neutral_deg, 0)}° (${source})${reach}`;
}

function describeRange(joint) {
  if (!joint?.calibration) return '';
  const { min_us: low, max_us: high } = joint.calibration;
  const source = joint.range ? 'from its end stops' : "the config's: no end marked yet";
  return `pulses ${fmt(low, 0)}…${fmt(high, 0)} µs (${source})`;
}

function showGhost(joint, index) {
  shownReference = index;
  store.set('referencePose', joint?.references[index]?.pose_deg ?? null);
  document.querySelectorAll('#calibration-references li').forEach((li, i) => li.classList.toggle('current', i === index));
}

function referenceItem(joint, reference, index) {
  const number = index + 1;
  const recorded = reference.recorded_us === null ? 'not recorded' : `recorded at ${fmt(reference.recorded_us, 0)} µs`;
  const go = el('button', { type: 'button', 'data-needs': 'arm', id: `calibration-go-${number}`, text: 'Move to this pose' });
  go.addEventListener('click', () => moveToReference(joint, index));
  const record = el('button', { type: 'button', 'data-needs': 'arm', id: `calibration-record-${number}`, text: 'Record' });
  record.addEventListener('click', () => recordReference(joint, number));
  const item = el('li', { 'data-recorded': String(reference.recorded_us !== null) },
    el('span', { text: `${fmt(reference.angle_deg, 0)}°: ${reference.looks_like}` }),
    el('div', { class: 'row' }, go, record, el('span', { class: 'muted', id: `calibration-recorded-${number}`, text: recorded })));
  item.addEventListener('focusin', () => showGhost(joint, index));
  item.addEventListener('pointerenter', () => showGhost(joint, index));
  return item;
}

function showJoint() {
  const joint = chosen();
  $('#calibration-status').textContent = joint ? describe(joint) : '';
  $('#calibration-range').textContent = describeRange(joint);
  $('#calibration-references').replaceChildren(...(joint?.references ?? []).map((ref, i) => referenceItem(joint, ref, i)));
  showGhost(joint, shownReference);
  refreshControls($('#calibration-panel'));
}

function replaceJoint(joint) {
  joints = joints.map((old) => (old.name === joint.name ? joint : old));
  showJoint();
}

export async function loadCalibration() {
  try {
    const all = readServoCalibration(await api.get('/api/calibration/servos'));
    joints = all.joints;
    $('#calibration-result').textContent = all.version ? `calibration version ${all.version}, saved ${all.history.at(-1)?.at ?? ''}` : 'no servo calibrated on this arm yet';
    showJoint();
  } catch (error) {
    if (error.status !== 0) showError('Load the servo calibration', error);
  }
}

async function moveToReference(joint, index) {
  showGhost(joint, index);
  await command('Move to the reference pose', 'POST', '/api/move/joints',
    { angles_deg: joint.references[index].pose_deg, gripper_mm: store.get('gripper')?.opening_mm ?? undefined });
}

async function recordReference(joint, number) {
  const answer = await command(`Record reference ${number}`, 'POST', `/api/calibration/servos/${joint.name}/references/${number}`);
  if (answer) replaceJoint(readCalibratedJoint(answer, `POST /api/calibration/servos/${joint.name}/references/${number}`));
}

async function save() {
  const joint = chosen();
  if (!joint) return;
  const answer = await command(`Save the ${JOINT_LABELS[joint.name]} calibration`, 'POST', `/api/calibration/servos/${joint.name}`);
  if (!answer) return;
  const saved = readCalibrationSaved(answer);
  if (saved.joint) replaceJoint(saved.joint);
  if (saved.record) {
    const after = saved.record.after;
    $('#calibration-result').textContent = `saved as version ${saved.record.version}: ${JOINT_LABELS[joint.name]} ${fmt(after.us_per_deg, 2)} µs/°, neutral ${fmt(after.neutral_us, 1)} µs`;
  }
}

async function markEnd() {
  const joint = chosen();
  if (!joint) return;
  const answer = await command(`Mark the ${JOINT_LABELS[joint.name]}'s end`, 'POST', `/api/calibration/servos/${joint.name}/ends`);
  if (!answer) return;
  const marked = readEndMarked(answer);
  if (marked.joint) replaceJoint(marked.joint);
  if (marked.record) {
    const { record } = marked;
    // The bound the stop moved; the other is as it was.
    const bound = record.after.min_us !== record.before.min_us ? record.after.min_us : record.after.max_us;
    const board = marked.eeprom === 'written' ? 'the board holds it' : `the board gets it at the next connect (${marked.eeprom})`;
    $('#calibration-result').textContent = `version ${record.version}: ${JOINT_LABELS[joint.name]} ${record.end} end at ${fmt(record.stop_us, 0)} µs, backed off to ${fmt(bound, 0)} µs; ${board}`;
  }
}

async function forget() {
  const joint = chosen();
  if (!joint) return;
  const answer = await command('Forget the recorded poses', 'DELETE', `/api/calibration/servos/${joint.name}/references`);
  if (answer) replaceJoint(readCalibratedJoint(answer, `DELETE /api/calibration/servos/${joint.name}/references`));
}

export function mountCalibrationPanel() {
  $('#calibration-joint').replaceChildren(...CALIBRATED.map((name) => el('option', { value: name, text: JOINT_LABELS[name] })));
  $('#calibration-joint').addEventListener('change', () => {
    shownReference = 0;
    showJoint();
  });
  $('#calibration-save').addEventListener('click', save);
  $('#calibration-forget').addEventListener('click', forget);
  $('#calibration-mark-end').addEventListener('click', markEnd);
}
