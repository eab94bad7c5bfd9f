// Keep-out zones from the page: a shelf drawn under the hand with the panel's form (prefilled
// around the grip point), listed, drawn in the 3D view and saved; a move down into it refused
// with the zone named and marked, the simulated arm not stirring; removed, the same move runs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { startArmd, stopArmd, api, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';

// A refused move is answered 422, which Chromium logs as a failed load.
const PROVOKED = /Failed to load resource: the server responded with a status of 422/;
let server;
let browser;

before(async () => {
  server = await startArmd();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopArmd(server);
});

async function gripZ() {
  return (await api(server, 'GET', '/api/sim')).json.grip_point_mm[2];
}

async function settled() {
  await until('the arm to stop', async () => (await api(server, 'GET', '/api/sim')).json.servos.every((servo) => !servo.moving), 20000);
}

async function moveTo(page, z) {
  await page.locator('#pose-x').fill('200');
  await page.locator('#pose-y').fill('0');
  await page.locator('#pose-z').fill(String(z));
  await page.locator('#pose-pitch').fill('-90');
  await page.locator('#pose-move').click();
}

test('a zone drawn from the Keep-out panel refuses a move into it, is marked, and once removed lets it run', async () => {
  const visitor = await openPage(browser, server);
  const { page } = visitor;
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#keepout-zones', { hasText: 'No zones: only the table is kept clear.' }).waitFor();
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
  await page.locator('#wake-arm').click();
  await page.locator('#wake').waitFor({ state: 'hidden', timeout: 60000 });
  await moveTo(page, 120);
  await until('the grip point at z 120', async () => Math.abs(await gripZ() - 120) < 1.5, 30000);
  await settled();

  // A shelf 50..90 mm under the grip point, the panel's box around it as the starting point.
  await page.locator('#keepout-name').fill('shelf');
  await page.locator('#keepout-around-grip').click();
  assert.equal(await page.locator('#keepout-min-z').inputValue(), '90');
  await page.locator('#keepout-min-z').fill('30');
  await page.locator('#keepout-max-z').fill('70');
  await page.locator('#keepout-save').click();
  await page.locator('#keepout-zones li[data-zone="shelf"]', { hasText: 'from (170, -30, 30) to (230, 30, 70) mm' }).waitFor();
  await page.locator('#arm-legend', { hasText: 'keep-out zone' }).waitFor();
  const saved = JSON.parse(await readFile(join(server.dir, 'al5d.json'), 'utf8')).keep_out.zones;
  assert.deepEqual(saved, [{ name: 'shelf', min_mm: [170, -30, 30], max_mm: [230, 30, 70] }]);

  // Down to 80 mm would bring the hand's body within its margin of the shelf: refused, unmoved.
  const before = await gripZ();
  await moveTo(page, 80);
  await page.locator('#keepout-refusal', { hasText: /^Last refused: .*the hand would enter keep-out zone "shelf"/ }).waitFor();
  await page.locator('#keepout-zones li.refused[data-zone="shelf"]').waitFor();
  await page.locator('#notices', { hasText: 'keep_out' }).waitFor();
  await page.locator('#arm-target', { hasText: 'refused: keep-out zone “shelf”' }).waitFor();
  assert.ok(Math.abs(await gripZ() - before) < 0.5, 'the arm did not move');
  await page.locator('#arm-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'keep-out-refused');

  await page.locator('#keepout-zones li[data-zone="shelf"] button').click();
  await page.locator('#keepout-zones', { hasText: 'No zones' }).waitFor();
  assert.equal(await page.locator('#keepout-refusal').textContent(), '');
  await moveTo(page, 80);
  await until('the grip point at z 80', async () => Math.abs(await gripZ() - 80) < 1.5, 30000);
  assert.deepEqual((await api(server, 'GET', '/api/keep-out')).json.zones, []);
  assert.equal(await pageContractViolations(page), 0);
  assert.deepEqual(visitor.problems.filter((p) => !PROVOKED.test(p)), []);
  await visitor.context.close();
});
