// Press-and-hold jogging with a dead-man: a short press moves one step; holding starts a
// continuous jog that lives only while keepalives arrive (the server stops it ~300 ms after the
// last one), and any release, focus loss or cancelled pointer stops it at once.
import * as api from './api-client.js';
import * as stream from './ws-stream.js';
import { command } from './command.js';

const HOLD_AFTER_MS = 300;
const KEEPALIVE_EVERY_MS = 100;

let held = null;

function stepBody(joint, direction, step) {
  return joint === 'gripper' ? { joint, step_mm: direction * step } : { joint, step_deg: direction * step };
}

function sendKeepalive() {
  const leaseId = api.getLeaseId();
  if (!stream.send({ type: 'jog_keepalive', lease_id: leaseId })) {
    api.post('/api/jog/keepalive').catch(() => {});
  }
}

async function startContinuous(press) {
  press.continuous = true;
  const body = { joint: press.joint, direction: press.direction, speed_deg_s: press.speed };
  const answer = await command('Continuous jog', 'POST', '/api/jog/continuous', body);
  if (answer === null || held !== press) return;
  press.keepalive = setInterval(sendKeepalive, KEEPALIVE_EVERY_MS);
}

// options: {step, speed} read when the press begins, so changing the selector mid-press is harmless.
export function pressJog(joint, direction, options) {
  if (held) releaseJog();
  const press = { joint, direction, step: options.step, speed: options.speed, continuous: false, keepalive: null };
  press.timer = setTimeout(() => startContinuous(press), HOLD_AFTER_MS);
  held = press;
  options.onPress?.(joint, direction);
}

export function releaseJog() {
  const press = held;
  if (!press) return;
  held = null;
  clearTimeout(press.timer);
  clearInterval(press.keepalive);
  if (press.continuous) command('Stop jog', 'POST', '/api/jog/stop');
  else command('Jog', 'POST', '/api/jog', stepBody(press.joint, press.direction, press.step));
}

export function isHolding(joint, direction) {
  return held !== null && held.joint === joint && (direction === undefined || held.direction === direction);
}

export function installJogSafety() {
  window.addEventListener('blur', releaseJog);
  document.addEventListener('visibilitychange', () => {
    if (document.hidden) releaseJog();
  });
}
