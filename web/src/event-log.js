// The live event log: every job transition and every sorted object as the stream reports them,
// newest first, capped so a long shift does not grow the page without bound.
import { $, el, clockTime, fmt } from './dom.js';
import { onTopic } from './ws-stream.js';
import { readJob } from './contract.js';

const MAX_ENTRIES = 200;

function log(kind, text) {
  const list = $('#event-log');
  list.prepend(el('li', { class: `log-${kind}` }, el('time', { text: clockTime() }), ' ', text));
  while (list.children.length > MAX_ENTRIES) list.lastElementChild.remove();
}

function describeJob(raw) {
  const job = readJob(raw);
  const step = job.step ? ` — ${job.step}` : '';
  const message = job.message ? ` (${job.message})` : '';
  return `job ${job.id ?? '?'} (mode ${job.mode ?? '?'}): ${job.status}${step}${message}`;
}

function describeObject(object) {
  const height = fmt(object?.height_mm, 1, 'mm');
  const where = object?.destination ? ` → ${object.destination}` : '';
  const outcome = object?.outcome && object.outcome !== 'sorted' ? ` [${object.outcome}]` : '';
  return `object ${object?.class ?? '?'} ${height}${where}${outcome}`;
}

export function mountEventLog() {
  onTopic('job', (data) => log('job', describeJob(data)));
  onTopic('object', (data) => log('object', describeObject(data?.object ?? data)));
  onTopic('link', (data) => log('link', `link ${data?.state ?? data?.link?.state ?? data}`));
  onTopic('lease', (data) => log('lease', data?.held || data?.holder ? `control taken by ${data.holder ?? 'an operator'}` : 'control released'));
}
