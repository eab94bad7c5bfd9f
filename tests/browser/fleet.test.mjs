// The plant view (`armd fleet serve`, docs/fleet.md "Plant view") in Chromium: two `armd serve
// --sim` cells publish to a real mosquitto, the view reads them as a read-only broker user, and
// its page lists both online, raises a cell's counts as that cell's job sorts, links each cell's
// name to the cell's own page, and shows a cell that stopped as offline. Every answer and
// WebSocket message the page receives is checked against the fleet server's own document.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { join } from 'node:path';
import { ApiContract } from './api-contract.mjs';
import { startArmd, stopArmd, api, config, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';
import { startBroker } from './mqtt-broker.mjs';

const JOB_OBJECTS = 2;
// A job of two objects on the simulator at real time, on a host shared with compilers.
const JOB_DEADLINE_MS = 180000;
const CLASSES = ['short', 'tall', 'flagged', 'dropped'];

let broker;
const cells = {};
let fleet;
let browser;
let view;

function freePort() {
  return new Promise((resolvePort, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolvePort(port));
    });
  });
}

function startCell(name) {
  return startArmd({ args: ['--mqtt', broker.url, '--mqtt-user', 'cell', '--mqtt-password-file', broker.passwordFile('cell'), '--cell', name] });
}

// `armd fleet serve` as the read-only `viewer`, on the page's own build (web/dist/fleet).
async function startFleet() {
  const port = await freePort();
  const args = ['fleet', 'serve', '--listen', `127.0.0.1:${port}`, '--mqtt', broker.url, '--mqtt-user', 'viewer',
    '--mqtt-password-file', broker.passwordFile('viewer'), '--web-root', join(config.webRoot(), 'fleet')];
  const child = spawn(config.armd(), args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (chunk) => { output += chunk; });
  child.stderr.on('data', (chunk) => { output += chunk; });
  const exited = new Promise((r) => child.once('exit', r));
  const server = { child, exited, url: `http://127.0.0.1:${port}`, token: null, output: () => output };
  await until('armd fleet serve to answer /api/fleet', async () => {
    if (child.exitCode !== null) throw new Error(`armd fleet serve exited with ${child.exitCode}:\n${output}`);
    return (await fetch(`${server.url}/api/fleet`)).ok;
  }, 30000, 200);
  server.contract = await ApiContract.load(server.url);
  return server;
}

async function stopFleet() {
  if (fleet?.child.exitCode === null) {
    fleet.child.kill('SIGTERM');
    await fleet.exited;
  }
}

const row = (name) => view.page.locator(`#cell-rows tr[data-cell="${name}"]`);
const figure = (name, field) => row(name).locator(`td[data-field="${field}"]`);
const number = async (name, field) => Number.parseInt(await figure(name, field).textContent(), 10);

async function classTotal(name) {
  let total = 0;
  for (const field of CLASSES) total += await number(name, field);
  return total;
}

before(async () => {
  broker = await startBroker();
  cells.a = await startCell('cell-a');
  cells.b = await startCell('cell-b');
  fleet = await startFleet();
  browser = await launchBrowser();
  view = await openPage(browser, fleet, { token: null });
});

after(async () => {
  await browser?.close();
  await stopFleet();
  await stopArmd(cells.a);
  await stopArmd(cells.b);
  await broker?.stop();
});

test('both cells are listed online, with their link, counts and a link to their own page', async () => {
  await view.page.locator('#broker-state', { hasText: 'connected' }).waitFor();
  await view.page.locator('#stream-state', { hasText: 'live' }).waitFor();
  for (const [name, cell] of [['cell-a', cells.a], ['cell-b', cells.b]]) {
    await figure(name, 'online').locator('.badge', { hasText: 'online' }).waitFor();
    await figure(name, 'link').filter({ hasText: 'ready' }).waitFor();
    await figure(name, 'sorted').filter({ hasText: /^\d+$/ }).waitFor();
    const { json: status } = await api(cell, 'GET', '/api/status');
    const link = figure(name, 'cell').locator('a');
    assert.equal(await link.getAttribute('href'), status.mqtt.page_url, `${name}'s link is the page_url it publishes`);
    assert.equal(status.mqtt.page_url, `${cell.url}/`, `${name} links to the address it serves`);
    const page = await fetch(await link.getAttribute('href'));
    assert.match(await page.text(), /<title>armd — sorting arm<\/title>/, `${name}'s link opens its operator page`);
  }
  assert.equal(await view.page.locator('#no-cells').isHidden(), true);
  await screenshot(view.page, 'fleet-two-cells');
});

test("a job's objects raise its cell's counts and rate, and only its", async () => {
  const before = { a: await classTotal('cell-a'), b: await classTotal('cell-b') };
  const { json: lease } = await api(cells.a, 'POST', '/api/lease', { body: { holder: 'fleet test' } });
  const started = await api(cells.a, 'POST', '/api/jobs', { body: { mode: 2, count: JOB_OBJECTS }, lease: lease.lease_id });
  assert.equal(started.status, 201, started.text);
  await figure('cell-a', 'job').filter({ hasText: `#${started.json.id} ` }).waitFor();
  await until(`cell-a's counts to rise by ${JOB_OBJECTS}`, async () => (await classTotal('cell-a')) >= before.a + JOB_OBJECTS, JOB_DEADLINE_MS, 250);
  const { json: recorded } = await api(cells.a, 'GET', '/api/objects?limit=0');
  assert.equal(await classTotal('cell-a'), recorded.total, "the page's counts are the cell's history");
  assert.ok(await number('cell-a', 'objects_per_minute') >= 1, 'the objects count in the rate');
  assert.equal(await classTotal('cell-b'), before.b, "the other cell's counts stay");
  assert.equal(await number('cell-b', 'objects_per_minute'), 0);
  await figure('cell-a', 'job').filter({ hasText: 'completed' }).waitFor({ timeout: JOB_DEADLINE_MS });
  await screenshot(view.page, 'fleet-after-job');
});

test('a cell that stops is shown offline', async () => {
  await stopArmd(cells.b);
  cells.b = null;
  await figure('cell-b', 'online').locator('.badge', { hasText: 'offline' }).waitFor();
  await figure('cell-a', 'online').locator('.badge', { hasText: 'online' }).waitFor();
});

test('the page met its contract and every answer and message met the document', async () => {
  assert.equal(await pageContractViolations(view.page), 0);
  assert.deepEqual(view.problems, []);
  assert.deepEqual(fleet.contract.violations, []);
  assert.ok(fleet.contract.checked.responses > 0 && fleet.contract.checked.frames > 0, 'the page fetched and streamed');
});
