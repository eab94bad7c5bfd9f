// Every error the server or the network gives the operator appears here, in one place under the
// header, with the action that caused it.
import { $, el, clockTime } from './dom.js';

const MAX_SHOWN = 4;

export function showError(action, error) {
  const code = error?.code ? ` (${error.code})` : '';
  const message = error?.message ?? String(error);
  push('error', `${action}: ${message}${code}`);
}

export function showInfo(message) {
  push('info', message);
}

function push(kind, text) {
  const list = $('#notices');
  const close = el('button', { type: 'button', class: 'notice-close', 'aria-label': 'Dismiss message', text: '×' });
  const item = el('li', { class: `notice notice-${kind}` }, el('span', { class: 'notice-time', text: clockTime() }), el('span', { class: 'notice-text', text }), close);
  close.addEventListener('click', () => item.remove());
  list.prepend(item);
  while (list.children.length > MAX_SHOWN) list.lastElementChild.remove();
  if (kind === 'info') setTimeout(() => item.remove(), 6000);
}
