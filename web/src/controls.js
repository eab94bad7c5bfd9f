// Enables each control only when it can work: [data-needs="server"] while the server answers,
// [data-needs="lease"] while this page also holds the control lease, [data-needs="arm"] while it
// holds the lease and every servo has a known position (a limp one cannot be jogged). A disabled
// control says why in its title.
import * as store from './store.js';
import { loadToken } from './token-store.js';

export const LIMP_REASON = 'The servos are limp: wake the arm first';

// True when every joint and the gripper have a position, false when one is limp, null before
// the first status.
export function armPositionKnown() {
  const joints = store.get('joints');
  const gripper = store.get('gripper');
  if (!joints || !gripper) return null;
  return joints.every((joint) => joint.angle_deg !== null) && gripper.opening_mm !== null;
}

function reasonFor(need) {
  const reachable = store.get('server')?.reachable !== false;
  if (!reachable) return 'The server cannot be reached';
  if (!loadToken()) return 'Enter the API token first';
  if (store.get('auth')?.refused) return 'The API token was refused';
  if (need === 'server') return null;
  if (!store.get('myLease')?.id) return 'Take control (the lease) first';
  if (need === 'arm' && armPositionKnown() !== true) return armPositionKnown() === false ? LIMP_REASON : "The arm's position is not known yet";
  return null;
}

export function refreshControls(root = document) {
  for (const control of root.querySelectorAll('[data-needs]')) {
    const reason = reasonFor(control.dataset.needs);
    // data-idle marks a control with nothing to act on just now (e.g. pause with no job running).
    control.disabled = reason !== null || control.dataset.idle === 'true';
    if (reason) control.title = reason;
    else control.removeAttribute('title');
  }
  const summary = reasonFor('lease');
  document.body.dataset.control = summary ? 'locked' : 'granted';
  const hint = document.querySelector('#control-hint');
  if (hint) hint.textContent = summary ? `${summary} to move the arm.` : 'You have control of the arm.';
}

export function watchControls() {
  for (const key of ['server', 'auth', 'myLease', 'joints', 'gripper']) store.on(key, () => refreshControls());
}
