// Waking the arm: after power-up every servo is limp, so nothing knows where a joint is and the
// server refuses a jog (position_unknown). The one first action is a move to the taught start
// pose, which the server makes one servo at a time for limp servos, as a job's first move does.
import { $ } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { readPoses } from './contract.js';
import { showError } from './notices.js';
import { refreshControls, armPositionKnown } from './controls.js';

const START_POSE = 'start';
let waking = false;

async function startPose() {
  try {
    const { poses } = readPoses(await api.get('/api/poses'));
    const pose = poses.find((candidate) => candidate.name === START_POSE);
    if (!pose?.joints_deg) showError('Wake the arm', { message: 'the server has no taught start pose' });
    return pose?.joints_deg ? pose : null;
  } catch (error) {
    showError('Wake the arm', error);
    return null;
  }
}

function showWaking(busy) {
  waking = busy;
  $('#wake-arm').dataset.idle = String(busy);
  $('#wake-arm').textContent = busy ? 'Waking: one servo at a time…' : 'Wake the arm';
  refreshControls();
}

async function wake() {
  showWaking(true);
  const pose = await startPose();
  if (pose) await command('Wake the arm', 'POST', '/api/move/joints', { angles_deg: pose.joints_deg, gripper_mm: pose.gripper_mm });
  showWaking(false);
}

function showNeed() {
  $('#wake').hidden = armPositionKnown() !== false && !waking;
}

export function mountWakeArm() {
  $('#wake-arm').addEventListener('click', wake);
  for (const key of ['joints', 'gripper']) store.on(key, showNeed);
  showNeed();
}
