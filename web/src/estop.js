// The emergency stop: always on screen, on the Escape key from anywhere on the page, and allowed
// for any authenticated client whether or not it holds the lease.
import { $ } from './dom.js';
import * as store from './store.js';
import { command } from './command.js';
import { showInfo } from './notices.js';

export const ESTOP_KEY = 'Escape';

async function emergencyStop() {
  const answer = await command('Emergency stop', 'POST', '/api/estop');
  if (answer !== null) showInfo('Emergency stop sent: motion stopped, the job aborts.');
}

async function resetStop() {
  const answer = await command('Reset emergency stop', 'POST', '/api/estop/reset');
  if (answer !== null) showInfo('Emergency stop cleared.');
}

export function mountEstop() {
  $('#estop').addEventListener('click', emergencyStop);
  $('#estop-reset').addEventListener('click', resetStop);
  document.addEventListener('keydown', (event) => {
    if (event.key === ESTOP_KEY && !event.repeat) {
      event.preventDefault();
      emergencyStop();
    }
  });
  store.on('device', (device) => {
    $('#estop-banner').hidden = !device.estop;
  });
}
