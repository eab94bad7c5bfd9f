// The live event log: every job transition, every sorted object, the link's changes and the
// object found in the jaws at a job's start, as the stream reports them, newest first, capped so
// a long shift does not grow the page without bound.
import { $, el, clockTime } from './dom.js';
import { onTopic } from './ws-stream.js';
import { readJob, readObject, readLink, readCarriedObject } from './contract.js';
import { describeJob, describeObject, describeLink, describeCarriedObject } from './event-text.js';

const MAX_ENTRIES = 200;

function log(kind, text) {
  const list = $('#event-log');
  list.prepend(el('li', { class: `log-${kind}` }, el('time', { text: clockTime() }), ' ', text));
  while (list.children.length > MAX_ENTRIES) list.lastElementChild.remove();
}

export function mountEventLog() {
  onTopic('job', (data) => log('job', describeJob(readJob(data, 'topic job'))));
  onTopic('object', (data) => log('object', describeObject(readObject(data, 'topic object'))));
  onTopic('link', (data) => log('link', describeLink(readLink(data, 'topic link'))));
  onTopic('carried_object', (data) => log('carried', describeCarriedObject(readCarriedObject(data, 'topic carried_object'))));
}
