// Every error the server or the network gives the operator appears here, in one place under the
// header, with the action that caused it. A refused or missing API token is not one error per
// request: it is one prompt, kept at the top until a token is accepted (showTokenPrompt).
import { $, el, clockTime } from './dom.js';

const MAX_SHOWN = 4;
const PROMPT_ID = 'token-prompt';

export function showError(action, error) {
  if (error?.status === 401) return;
  const code = error?.code ? ` (${error.code}${error.field ? `, field ${error.field}` : ''}${error.step ? `, step ${error.step}` : ''})` : '';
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
  const prompt = document.getElementById(PROMPT_ID);
  if (prompt) prompt.after(item);
  else list.prepend(item);
  const notices = [...list.children].filter((child) => child.id !== PROMPT_ID);
  for (const old of notices.slice(MAX_SHOWN)) old.remove();
  if (kind === 'info') setTimeout(() => item.remove(), 6000);
}

// text: what to do about the token, or null once the server accepts it.
export function showTokenPrompt(text) {
  let prompt = document.getElementById(PROMPT_ID);
  if (!text) {
    prompt?.remove();
    return;
  }
  if (!prompt) {
    const enter = el('a', { class: 'button', href: '#token', text: 'Enter the token' });
    enter.addEventListener('click', (event) => {
      event.preventDefault();
      $('#token').scrollIntoView({ block: 'center' });
      $('#token').focus();
    });
    prompt = el('li', { id: PROMPT_ID, class: 'notice notice-prompt', role: 'alert' }, el('span', { class: 'notice-text' }), enter);
    $('#notices').prepend(prompt);
  }
  $('.notice-text', prompt).textContent = text;
}
