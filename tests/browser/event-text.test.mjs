// The event log's wording, without a browser: the page's pure modules run as they are in Node.
// The carried_object line for every phase and fate the server names, and an unknown fate counted
// as a contract violation rather than shown as if it were known.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { describeCarriedObject } from '../../web/src/event-text.js';
import { readCarriedObject, VIOLATION_PREFIX } from '../../web/src/contract.js';

const PHASES = ['picked', 'carrying', 'releasing'];
const FATES = ['forget', 'lost', 'put_back', 'place', 'release_here', 'moved'];

function violations() {
  return globalThis.armdContract?.violations ?? 0;
}

test('an object carried to its release: the line says what the job does with it', () => {
  const line = describeCarriedObject(readCarriedObject({ phase: 'carrying', fate: 'place', height_mm: 31.2 }));
  assert.equal(line, "Found an object in the jaws (carrying, 31 mm): placing it as this job's class");
});

test('every phase and fate reads as words, never as the wire name', () => {
  const before = violations();
  const lines = new Set();
  for (const phase of PHASES) {
    for (const fate of FATES) {
      const line = describeCarriedObject(readCarriedObject({ phase, fate, object_id: 7, height_mm: 40 }));
      assert.match(line, /^Found an object in the jaws \(.+, 40 mm\): .+ \(object 7\)$/);
      assert.doesNotMatch(line, /_/, `${phase}, ${fate} is in words`);
      lines.add(line);
    }
  }
  assert.equal(lines.size, PHASES.length * FATES.length, 'each pair reads differently');
  assert.equal(violations(), before);
});

test('without a height or a row the line leaves them out', () => {
  assert.equal(describeCarriedObject(readCarriedObject({ phase: 'picked', fate: 'put_back' })),
    'Found an object in the jaws (just picked): setting it down on the sorting area again');
});

test('an unknown fate or a missing field is a contract violation', (t) => {
  const reported = [];
  t.mock.method(console, 'error', (text) => reported.push(text));
  const before = violations();
  describeCarriedObject(readCarriedObject({ phase: 'carrying', fate: 'teleport' }));
  readCarriedObject({ phase: 'carrying' });
  assert.equal(violations(), before + 2);
  assert.ok(reported.every((text) => text.startsWith(VIOLATION_PREFIX)), reported.join('\n'));
  assert.match(reported.join('\n'), /carried_object\.fate: unknown value "teleport"/);
  assert.match(reported.join('\n'), /carried_object\.fate: missing/);
});
