// The page served over HTTPS (docs/server.md "HTTPS"), in Chromium against a real
// `armd serve --sim --tls-cert --tls-key`: it loads, its live stream runs (as wss:, the only
// WebSocket an https: page may open and the only one that port accepts), its emergency stop
// reaches the server, and an old http: address is sent on to https:. The certificate is made by
// ctest's browser.tls-certificate step; Node trusts it through NODE_EXTRA_CA_CERTS.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startArmd, stopArmd, api, launchBrowser, openPage, screenshot, until } from './harness.mjs';

const tls = { cert: process.env.ARMD_TLS_CERT, key: process.env.ARMD_TLS_KEY };
let server;
let browser;

before(async () => {
  assert.ok(tls.cert && tls.key, 'ARMD_TLS_CERT and ARMD_TLS_KEY are set by ctest');
  server = await startArmd({ tls });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopArmd(server);
});

test('armd prints the https: address of its page', () => {
  assert.match(server.output(), new RegExp(`^page: https://127\\.0\\.0\\.1:${server.port}/#token=[0-9a-f]{64}$`, 'm'));
});

test('over HTTPS the page runs its live stream and its emergency stop reaches the arm', async () => {
  const visitor = await openPage(browser, server, { ignoreHTTPSErrors: true });
  const { page } = visitor;
  assert.equal(await page.evaluate(() => location.protocol), 'https:');
  await until('the page to show the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok');
  await until('the live stream', async () => (await page.locator('#ws-state').getAttribute('data-tone')) === 'ok');
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
  await page.locator('body').press('Escape');
  await page.locator('#estop-banner').waitFor({ state: 'visible' });
  const status = await api(server, 'GET', '/api/status');
  assert.equal(status.status, 200);
  assert.equal(status.json.device.estop, true, JSON.stringify(status.json.device));
  await screenshot(page, 'tls-estop');
  await page.locator('#estop-reset').click();
  await page.locator('#estop-banner').waitFor({ state: 'hidden' });
  assert.deepEqual(visitor.problems, []);
  await visitor.context.close();
});

test('an http: address of the page is redirected to https:, and a plain API call is refused', async () => {
  const visitor = await openPage(browser, server, { ignoreHTTPSErrors: true, token: null });
  const { page } = visitor;
  await page.goto(`http://127.0.0.1:${server.port}/`);
  assert.equal(page.url(), `${server.url}/`);
  await visitor.context.close();
  const plain = await fetch(`http://127.0.0.1:${server.port}/api/estop`, { method: 'POST', headers: { 'X-Api-Key': server.token } });
  assert.equal(plain.status, 400);
  assert.equal((await plain.json()).error.code, 'https_required');
});
