// The event log's lines, one function per kind of event, from what contract.js read. Pure (no
// page, no server), so the wording of each event is in one place and testable on its own.
import { fmt } from './dom.js';
import { reportViolation } from './contract.js';

export function describeJob(job) {
  const step = job.step ? ` — ${job.step}` : '';
  const message = job.message ? ` (${job.message})` : '';
  return `job ${job.id ?? '?'} (mode ${job.mode ?? '?'}): ${job.status}${step}${message}`;
}

export function describeObject(object) {
  const height = fmt(object.height_mm, 1, 'mm');
  const where = object.destination ? ` → ${object.destination}` : '';
  const outcome = object.outcome && object.outcome !== 'sorted' ? ` [${object.outcome}]` : '';
  return `object ${object.class ?? '?'} ${height}${where}${outcome}`;
}

export function describeLink(link) {
  return `link ${link.state}${link.message ? ` (${link.message})` : ''}`;
}

// The carried object's phase (how far its last cycle got) and fate (what the job does with it),
// as the store and the sorting service name them.
const CARRIED_PHASES = {
  picked: 'just picked',
  carrying: 'carrying',
  releasing: 'at its release point',
};

const CARRIED_FATES = {
  forget: 'nothing to do: it was never grasped, or was already let go where it belongs',
  lost: 'it fell on the way: recorded as dropped',
  put_back: 'setting it down on the sorting area again',
  place: "placing it as this job's class",
  release_here: 'opening the jaws where it already belongs',
  moved: 'the arm was moved while holding it: take it out of the jaws by hand',
};

function wordsFor(table, value, where) {
  if (Object.hasOwn(table, value)) return table[value];
  if (value !== null) reportViolation(where, `unknown value ${JSON.stringify(value)}`);
  return value ?? '?';
}

export function describeCarriedObject(carried) {
  const phase = wordsFor(CARRIED_PHASES, carried.phase, 'carried_object.phase');
  const fate = wordsFor(CARRIED_FATES, carried.fate, 'carried_object.fate');
  const height = carried.height_mm === null ? '' : `, ${fmt(carried.height_mm, 0, 'mm')}`;
  const row = carried.object_id === null ? '' : ` (object ${carried.object_id})`;
  return `Found an object in the jaws (${phase}${height}): ${fate}${row}`;
}
