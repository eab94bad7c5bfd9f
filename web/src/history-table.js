// The sorted-objects table: the store's rows for the current filters, a page at a time, with the
// total, and the CSV link carrying the same filters.
import { $, el, fmt } from './dom.js';
import * as api from './api-client.js';
import { readPage, readObject } from './contract.js';
import { currentFilters, onFiltersChanged } from './history-filters.js';
import { showError } from './notices.js';
import { onTopic } from './ws-stream.js';
import { loadStats } from './stats-panel.js';
import * as store from './store.js';

const REFRESH_AFTER_OBJECT_MS = 800;
let offset = 0;
let total = 0;
let refreshTimer = null;

function pageSize() {
  return Number($('#page-size').value);
}

function formatTime(value) {
  if (value === null) return '—';
  const date = new Date(typeof value === 'number' && value < 1e12 ? value * 1000 : value);
  return Number.isNaN(date.getTime()) ? String(value) : date.toLocaleString([], { hour12: false });
}

function row(raw, i) {
  const object = readObject(raw, `GET /api/objects.rows[${i}]`);
  return el('tr', {},
    el('td', { text: formatTime(object.time) }),
    el('td', { class: 'num', text: object.job ?? '—' }),
    el('td', { class: 'num', text: object.mode ?? '—' }),
    el('td', { text: object.class }),
    el('td', { class: 'num', text: fmt(object.height_mm, 1) }),
    el('td', { class: 'num', text: fmt(object.distance_mm, 1) }),
    el('td', { text: object.destination }),
    el('td', { class: 'num', text: object.cycle_ms === null ? '—' : fmt(object.cycle_ms / 1000, 1) }),
    el('td', { text: object.outcome }),
  );
}

function showPage(page) {
  total = page.total;
  const rows = page.rows.map(row);
  $('#history-rows').replaceChildren(...(rows.length ? rows : [el('tr', {}, el('td', { colspan: 9, class: 'muted', text: 'No sorted objects match these filters.' }))]));
  const first = page.rows.length ? offset + 1 : 0;
  $('#history-total').textContent = `${first}–${offset + page.rows.length} of ${total}`;
  $('#history-prev').disabled = offset === 0;
  $('#history-next').disabled = offset + pageSize() >= total;
  $('#history-csv').href = `/api/objects.csv${api.queryString(currentFilters())}`;
}

export async function loadHistory() {
  const query = { ...currentFilters(), limit: pageSize(), offset };
  try {
    showPage(readPage(await api.get('/api/objects', query)));
  } catch (error) {
    if (error.status !== 0) showError('Load history', error);
  }
  loadStats();
}

// The CSV route needs the token header, which a plain link cannot send, so the link's click
// fetches the file and hands it to the browser as a download.
async function downloadCsv(event) {
  event.preventDefault();
  try {
    const blob = await api.download('/api/objects.csv', currentFilters());
    const link = el('a', { href: URL.createObjectURL(blob), download: `armd-objects-${new Date().toISOString().slice(0, 19).replace(/:/g, '')}.csv` });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
  } catch (error) {
    showError('Download CSV', error);
  }
}

function turnPage(delta) {
  offset = Math.max(0, offset + delta * pageSize());
  loadHistory();
}

// New objects arrive one by one while sorting; refresh once they settle, and only on the first
// page so an operator reading older rows is not moved.
function onNewObject() {
  if (offset !== 0) return;
  clearTimeout(refreshTimer);
  refreshTimer = setTimeout(loadHistory, REFRESH_AFTER_OBJECT_MS);
}

// Without the stream, a job's transition (seen by the status poll) is the cue that rows changed.
function watchJobTransitions() {
  let last = null;
  store.on('job', (job) => {
    const now = job ? `${job.id}:${job.status}:${JSON.stringify(job.counts)}` : null;
    if (now !== last && last !== null) onNewObject();
    last = now;
  });
}

export function mountHistoryTable() {
  onFiltersChanged(() => {
    offset = 0;
    loadHistory();
  });
  $('#page-size').addEventListener('change', () => turnPage(0));
  $('#history-prev').addEventListener('click', () => turnPage(-1));
  $('#history-next').addEventListener('click', () => turnPage(1));
  $('#history-csv').addEventListener('click', downloadCsv);
  onTopic('object', onNewObject);
  watchJobTransitions();
  loadHistory();
}
