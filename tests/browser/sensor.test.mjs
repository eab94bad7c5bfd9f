// Calibrating the IR sensor from the page, on a simulated sensor unlike the datasheet's typical
// one (a unit file): the panel starts the sweep, shows each point as it is read with a progress
// bar, then the fitted curve, every point's error through it and the new baseline. The sensor
// then reads the empty area at its true distance.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFile, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { startArmd, stopArmd, api, launchBrowser, openPage, pageContractViolations, screenshot, until, repoPath } from './harness.mjs';

const UNIT = { sensor: { gain: 0.9, offset_v: 0.15 } };
const unitFile = join(tmpdir(), `armd-sensor-unit-${process.pid}.json`);
let server;
let browser;

before(async () => {
  await writeFile(unitFile, JSON.stringify(UNIT));
  server = await startArmd({ args: ['--unit', unitFile, '--scenario', repoPath('config/scenarios/empty-area.json')] });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopArmd(server);
  await rm(unitFile, { force: true });
});

test('the Sensor panel sweeps the sensor, draws each point as it comes and the fitted curve, and saves it', async () => {
  const visitor = await openPage(browser, server);
  const { page } = visitor;
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#sensor-summary', { hasText: "never swept: the datasheet's typical curve is in effect" }).waitFor();
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();

  await page.locator('#sweep-start').click();
  // Live: the progress bar and the count move while the arm sweeps.
  await page.locator('#sweep-state', { hasText: /^sweeping: [1-9]\d* of \d+ heights read$/ }).waitFor({ timeout: 60000 });
  assert.equal(await page.locator('#sweep-progress').isVisible(), true);
  assert.ok(Number(await page.locator('#sweep-progress').getAttribute('value')) >= 1);
  await screenshot(page, 'sensor-sweeping');
  await page.locator('#sweep-state', { hasText: /^fitted: gain 0\.(89|9[01])\d, offset 0\.1[4-6]\d V; error / }).waitFor({ timeout: 120000 })
    .catch(async (error) => {
      const sweep = (await api(server, 'GET', '/api/calibration/sensor')).json.sweep;
      throw new Error(`${error.message}\nthe page showed: ${await page.locator('#sweep-state').textContent()}\n` +
        `the server's sweep: ${sweep.state}, ${sweep.points.length} points, ${JSON.stringify(sweep.error)}\n` +
        `the page's problems: ${visitor.problems.join(' | ')}`);
    });
  assert.match(await page.locator('#sweep-state').textContent(), /baseline now 13[6-9]\.\d mm$/);
  assert.equal(await page.locator('#sweep-progress').isVisible(), false);
  await page.locator('#sensor-summary', { hasText: /^sweep 1 in effect: gain 0\.(89|9[01])\d, offset 0\.1[4-6]\d V$/ }).waitFor();
  await page.locator('#sweep-chart').scrollIntoViewIfNeeded();
  await screenshot(page, 'sensor-fitted');

  const calibration = (await api(server, 'GET', '/api/calibration/sensor')).json;
  assert.equal(calibration.version, 1);
  assert.ok(Math.abs(calibration.gain - UNIT.sensor.gain) < 0.02, `gain ${calibration.gain}`);
  // The area's reading through the new curve is its true distance from the measure pose.
  const { ir } = (await api(server, 'GET', '/api/status')).json;
  assert.ok(Math.abs(ir.distance_mm - 138) < 3, `the empty area reads ${ir.distance_mm} mm`);
  assert.equal(await pageContractViolations(page), 0);
  assert.deepEqual(visitor.problems, []);
  await visitor.context.close();
});

// The optional check: a 40 mm gauge block stood on the area (the scenario's only object, after
// the area has been empty for 3 s), measured from the panel as a sort would measure it.
test('the Sensor panel measures a gauge block and says how far off it reads', async () => {
  const gauged = await startArmd({ args: ['--scenario', repoPath('config/scenarios/gauge-block.json')] });
  try {
    const visitor = await openPage(browser, gauged);
    const { page } = visitor;
    await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
    await page.locator('#lease-take').click();
    await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
    await until('the block on the area', async () =>
      (await api(gauged, 'GET', '/api/sim')).json.objects.some((object) => object.place === 'sorting_area'), 30000);
    await page.locator('#gauge-height').fill('40');
    await page.locator('#gauge-check').click();
    await page.locator('#gauge-result', { hasText: /^40\.0 mm block measured \d+\.\d mm \([+−]\d\.\d mm\): within 2 mm$/ })
      .waitFor({ timeout: 60000 });
    await screenshot(page, 'sensor-gauge');
    const { checks } = (await api(gauged, 'GET', '/api/calibration/sensor')).json;
    assert.equal(checks.length, 1);
    assert.equal(checks[0].height_mm, 40);
    assert.ok(Math.abs(checks[0].error_mm) < 2, `the block reads ${checks[0].measured_mm} mm`);
    assert.equal(await pageContractViolations(page), 0);
    assert.deepEqual(visitor.problems, []);
    await visitor.context.close();
  } finally {
    await stopArmd(gauged);
  }
});
