// Every HTTP answer and WebSocket message the integration tests (tests/app) received, recorded by
// their client into ARMD_CONTRACT_LOG, validated against the document a real `armd serve --sim`
// serves: an undeclared route or status, an error code the route does not list, or a body its
// schema refuses fails the test, and so does a log with nothing in it.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';

import { startArmd, stopArmd } from '../browser/harness.mjs';
import { contract } from './contract.mjs';

const logPath = process.env.ARMD_CONTRACT_LOG;
if (!logPath) throw new Error('ARMD_CONTRACT_LOG is not set: run this through ctest (label contract)');

const server = await startArmd();
after(() => stopArmd(server));
const c = contract(await (await fetch(`${server.url}/api/openapi.json`)).json());
const lines = (await readFile(logPath, 'utf8').catch(() => '')).split('\n').filter(Boolean);
const exchanges = lines.map((line) => JSON.parse(line));

function checkError(where, answer, body) {
  const problems = c.check('/components/schemas/Error', body);
  const codes = answer['x-armd-codes'] ?? [];
  if (body?.error?.code && !codes.includes(body.error.code)) problems.push(`code ${body.error.code} is not among ${codes.join(', ')}`);
  return problems.map((p) => `${where}: ${p}`);
}

function checkHttp(x) {
  const path = x.target.split('?')[0];
  const where = `${x.method} ${x.target} → ${x.status}`;
  if (!path.startsWith('/api/') && path !== '/metrics') return [];  // the page's static files
  const route = c.route(path);
  if (!route) {
    // No such route: the server's 404 is the one answer the document allows.
    return x.status === 404 ? checkError(where, { 'x-armd-codes': ['not_found'] }, x.body) : [`${where}: no route in the document`];
  }
  const method = x.method === 'HEAD' ? 'get' : x.method.toLowerCase();
  const operation = route.operations[method];
  if (!operation) {
    return x.status === 405 ? checkError(where, { 'x-armd-codes': ['method_not_allowed'] }, x.body) : [`${where}: ${route.pattern} declares no ${method}`];
  }
  const answer = operation.responses[String(x.status)];
  if (!answer) return [`${where}: ${route.pattern} declares no status ${x.status}`];
  if (x.status >= 400) return checkError(where, answer, x.body);
  const declared = Object.keys(answer.content ?? {});
  if (declared.length === 0) return x.content_type ? [`${where}: a body (${x.content_type}) where none is declared`] : [];
  const type = declared.find((t) => x.content_type.startsWith(t));
  if (!type) return [`${where}: content type ${x.content_type}, declared ${declared.join(', ')}`];
  if (x.method === 'HEAD' || type !== 'application/json') return [];
  return c.check(c.responsePointer(route.pattern, method, x.status, type), x.body).map((p) => `${where}: ${p}`);
}

function checkWs(message, direction) {
  const name = direction === 'sent' ? `ws.client.${message.type}`
    : message.topic !== undefined ? `ws.${message.topic}` : `ws.reply.${message.type}`;
  const where = `ws ${direction} ${JSON.stringify(message).slice(0, 120)}`;
  if (!c.has(name)) return [`${where}: no schema ${name}`];
  return c.check(c.schemaPointer(name), message).map((p) => `${where}: ${p}`);
}

test('the integration tests recorded their exchanges', () => {
  assert.ok(exchanges.some((x) => x.method), `no HTTP exchange in ${logPath}`);
  assert.ok(exchanges.some((x) => x.ws_received?.topic), `no WebSocket topic message in ${logPath}`);
});

test('every recorded answer and message matches the document', () => {
  const problems = [];
  const seen = new Set();
  for (const x of exchanges) {
    let found;
    if (x.method) found = checkHttp(x);
    else if (x.ws_received) found = checkWs(x.ws_received, 'received');
    else found = checkWs(x.ws_sent, 'sent');
    // One line per distinct problem: a polling loop would repeat it hundreds of times.
    for (const p of found) seen.has(p) || (seen.add(p), problems.push(p));
  }
  assert.deepEqual(problems, [], `${problems.length} problems in ${exchanges.length} exchanges`);
});
