// Flashing from the page: a simulated BotBoarduino as its own program (armsim running the
// Arduino bootloader Debian ships, with armd's firmware in its flash, in simavr), `armd serve
// --device` on its port, and the page's Firmware panel flashing the shipped image through real
// avrdude while it shows the progress. The board restarts into the image, the link comes back,
// and the board's checks pass.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startArmd, stopArmd, startArmsim, stopArmsim, api, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';

let sim;
let server;
let browser;

before(async () => {
  sim = await startArmsim(['--bootloader', process.env.ARDUINO_BOOTLOADER_HEX, '--firmware', process.env.ARMFW_ELF]);
  server = await startArmd({ device: sim.link });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopArmd(server);
  await stopArmsim(sim);
});

test('the Firmware panel flashes the board and shows each step until the board runs the image', async () => {
  const visitor = await openPage(browser, server);
  const { page } = visitor;
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#firmware-board', { hasText: '1.0.0' }).waitFor();
  await page.locator('#firmware-shipped', { hasText: /^1\.0\.0 \(\d+ bytes\)$/ }).waitFor();
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();

  // Every state the page is told about, as it shows it.
  await page.evaluate(() => {
    window.flashStates = [];
    new MutationObserver(() => window.flashStates.push(document.querySelector('#flash-state').textContent))
      .observe(document.querySelector('#flash-state'), { childList: true, characterData: true, subtree: true });
  });
  await page.locator('#flash-start').click();
  await page.locator('#flash-progress').waitFor({ state: 'visible' });
  // A flash takes ~5 s of avrdude; a failure says what the page and the server saw.
  await page.locator('#flash-state', { hasText: /^writing \d+ % at 57600 baud$/ }).waitFor({ timeout: 30000 }).catch(async (error) => {
    const states = await page.evaluate(() => window.flashStates.join(' | '));
    const firmware = await api(server, 'GET', '/api/firmware');
    throw new Error(`${error.message}\nthe page showed: ${states}\nGET /api/firmware: ${firmware.text}\narmd: ${server.output().slice(-6000)}\narmsim: ${sim.output().slice(-3000)}`);
  });
  await screenshot(page, 'firmware-flashing');
  await page.locator('#flash-state[data-state="succeeded"]').waitFor({ timeout: 60000 });
  assert.match(await page.locator('#flash-state').textContent(), /^flashed in \d+\.\d s; the board runs 1\.0\.0$/);
  assert.ok(await page.locator('#flash-progress').isHidden());
  const seen = await page.evaluate(() => window.flashStates);
  assert.ok(seen.some((text) => text.startsWith('verifying')), seen.join(' | '));
  await until('the link up again', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 30000);
  await screenshot(page, 'firmware-flashed');

  // The board's checks, after the flash: every board check passes, and the page lists them; the
  // servos were never calibrated on this arm, which the last one says.
  await page.locator('#doctor-run').click();
  await page.locator('#doctor-summary', { hasText: '1 of 7 checks failed' }).waitFor({ timeout: 30000 });
  const marks = await page.locator('#doctor-checks li').evaluateAll((items) => items.map((li) => `${li.dataset.name}:${li.dataset.ok}`));
  assert.deepEqual(marks, [...['board', 'firmware', 'reset_cause', 'settings', 'servos', 'sensor'].map((name) => `${name}:true`), 'calibration:false']);
  await screenshot(page, 'firmware-checks');

  const firmware = await api(server, 'GET', '/api/firmware');
  assert.equal(firmware.status, 200);
  assert.equal(firmware.json.flash.state, 'succeeded');
  assert.equal(firmware.json.flash.baud, 57600);
  assert.equal(firmware.json.board.version, '1.0.0');
  assert.equal(await pageContractViolations(page), 0);
  assert.deepEqual(visitor.problems, []);
  await page.locator('#lease-release').click();
  await page.locator('#lease-badge', { hasText: 'nobody in control' }).waitFor();
  await visitor.context.close();
});

test('a flash without the lease is refused, and one to a port that is not there says so', async () => {
  const refused = await api(server, 'POST', '/api/firmware/flash', { body: {} });
  assert.equal(refused.status, 403);
  const grant = await api(server, 'POST', '/api/lease', { body: { holder: 'script' } });
  assert.equal(grant.status, 200, grant.text);
  const lease = grant.json.lease_id;
  const missing = await api(server, 'POST', '/api/firmware/flash', { body: { port: '/dev/ttyUSB-none' }, lease });
  assert.equal(missing.status, 422);
  assert.equal(missing.json.error.code, 'no_such_port');
  const badSpeed = await api(server, 'POST', '/api/firmware/flash', { body: { baud: 9600 }, lease });
  assert.equal(badSpeed.status, 400);
  await api(server, 'DELETE', '/api/lease', { lease });
});
