// Starting and steering a sorting job: the paper's three modes with a count or "until the area
// stays empty", pause / resume / stop / abort, and the progress of the running job.
import { $, el } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { readJob, readModes, ACTIVE_JOB } from './contract.js';
import { showError } from './notices.js';
import { refreshControls } from './controls.js';

// The mode pickers of the job form and the history filter, from the server's table: a mode added
// there appears here without a change to the page.
function showModes(modes) {
  const picker = $('#job-mode');
  const chosen = picker.value || '2';
  picker.replaceChildren(...modes.map((mode) => el('option', { value: String(mode.number), text: `${mode.number} — ${mode.summary}` })));
  if (modes.some((mode) => String(mode.number) === chosen)) picker.value = chosen;
  const filter = $('#filter-mode');
  const filtered = filter.value;
  filter.replaceChildren(el('option', { value: '', text: 'any' }), ...modes.map((mode) => el('option', { value: String(mode.number), text: `${mode.number} ${mode.name.replace(/_/g, ' ')}` })));
  filter.value = filtered;
}

export async function loadModes() {
  try {
    showModes(readModes(await api.get('/api/modes')));
  } catch (error) {
    if (error.status !== 0) showError('Load the sort modes', error);
  }
}

function jobBody() {
  const body = { mode: Number($('#job-mode').value) };
  if ($('#job-until-empty').checked) body.until_empty_s = Number($('#job-empty-s').value);
  else body.count = Number($('#job-count').value);
  return body;
}

async function startJob(event) {
  event.preventDefault();
  const answer = await command('Start sorting', 'POST', '/api/jobs', jobBody());
  if (answer) store.set('job', readJob(answer, 'POST /api/jobs'));
}

async function steer(action, label) {
  const job = store.get('job');
  if (!job?.id) return;
  const answer = await command(label, 'POST', `/api/jobs/${encodeURIComponent(job.id)}/${action}`);
  if (answer) store.set('job', readJob(answer, `POST /api/jobs/{id}/${action}`));
}

function showJob(job) {
  const active = job && ACTIVE_JOB.has(job.status);
  $('#job-summary').textContent = job ? `Job ${job.id ?? ''} · mode ${job.mode ?? '?'} · ${job.status}` : 'No job yet';
  $('#job-summary').dataset.tone = !job ? 'idle' : active ? 'ok' : job.status === 'completed' ? 'idle' : 'warn';
  $('#job-step').textContent = job?.step ?? (active ? 'working' : '—');
  $('#job-message').textContent = job?.message ?? '';
  const counts = Object.entries(job?.counts ?? {});
  $('#job-counts').replaceChildren(...(counts.length ? counts : [['sorted', 0]]).map(([name, value]) => el('div', { class: 'count' }, el('dt', { text: name }), el('dd', { text: String(value) }))));
  const total = counts.reduce((sum, [name, value]) => (['total', 'dropped', 'failed'].includes(name) ? sum : sum + Number(value || 0)), 0);
  const progress = $('#job-progress');
  progress.max = job?.count || 1;
  progress.value = job?.count ? Math.min(total, job.count) : 0;
  $('#job-pause').hidden = job?.status === 'paused';
  $('#job-resume').hidden = job?.status !== 'paused';
  for (const id of ['#job-pause', '#job-resume', '#job-stop', '#job-abort']) $(id).dataset.idle = String(!active);
  refreshControls();
}

function toggleEnd() {
  const untilEmpty = $('#job-until-empty').checked;
  $('#job-count').disabled = untilEmpty;
  $('#job-empty-s').disabled = !untilEmpty;
}

export function mountSortControls() {
  $('#job-form').addEventListener('submit', startJob);
  $('#job-pause').addEventListener('click', () => steer('pause', 'Pause the job'));
  $('#job-resume').addEventListener('click', () => steer('resume', 'Resume the job'));
  $('#job-stop').addEventListener('click', () => steer('stop', 'Stop after this object'));
  $('#job-abort').addEventListener('click', () => steer('abort', 'Abort the job'));
  for (const radio of document.querySelectorAll('input[name="job-end"]')) radio.addEventListener('change', toggleEnd);
  toggleEnd();
  store.on('job', showJob);
}
