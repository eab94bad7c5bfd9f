// Enables each control only when it can work: [data-needs="server"] while the server answers,
// [data-needs="lease"] while this page also holds the control lease. A disabled control says why
// in its title.
import * as store from './store.js';

function reasonFor(need) {
  const reachable = store.get('server')?.reachable !== false;
  if (!reachable) return 'The server cannot be reached';
  if (store.get('auth')?.refused) return 'The API token was refused';
  if (need === 'lease' && !store.get('myLease')?.id) return 'Take control (the lease) first';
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
  for (const key of ['server', 'auth', 'myLease']) store.on(key, () => refreshControls());
}
