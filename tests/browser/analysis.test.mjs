// The paper's analysis on the page, live: the Load and power panel's torque per joint against
// its rating follows the arm from the upright pose to a stretched one (the shoulder's share
// grows), with the largest payload; the supply's meter moves during a move and the move's
// planned peak is shown against the budget; the workspace envelope is drawn and a target is
// said to be inside or outside it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startArmd, stopArmd, api, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';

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

async function shoulderShare(page) {
  const text = await page.locator('#analysis-torques tr[data-joint="shoulder"] td').last().textContent();
  return Number(text.replace(/[^\d.]/g, ''));
}

test('the Load and power panel follows the arm: torques, the payload, the supply and the workspace', async () => {
  const visitor = await openPage(browser, server);
  const { page } = visitor;
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
  await page.locator('#wake-arm').click();
  await page.locator('#wake').waitFor({ state: 'hidden', timeout: 60000 });
  await page.locator('#analysis-torques tr[data-joint="shoulder"]').waitFor();
  assert.equal(await page.locator('#analysis-torques tr').count(), 5);
  await page.locator('#analysis-payload', { hasText: /^Largest payload here: \d+ g/ }).waitFor();
  await page.locator('#supply-planned', { hasText: /^latest move planned to peak at \d+ mA \(\d+ % of the budget\)$/ }).waitFor();
  await page.locator('#workspace-summary', { hasText: /^envelope: the grip point reaches \d+ mm from the base axis/ }).waitFor();
  await page.locator('#arm-legend', { hasText: 'workspace envelope' }).waitFor();
  const upright = await shoulderShare(page);

  // Stretched out level, the shoulder holds the whole arm at arm's length: its share grows,
  // and the supply's meter shows the servos drawing on the way.
  const lease = await page.evaluate(() => sessionStorage.getItem('armd.lease'));
  let drew = 0;
  const watching = (async () => {
    for (let i = 0; i < 100 && drew === 0; i += 1) {
      drew = Number(await page.locator('#supply-now').getAttribute('value'));
      await new Promise((resolve) => setTimeout(resolve, 20));
    }
  })();
  const stretched = await api(server, 'POST', '/api/move/joints', { body: { angles_deg: [0, 30, -30, 0, 0] }, lease });
  assert.equal(stretched.status, 200, stretched.text);
  await watching;
  assert.ok(drew > 0, 'the supply meter moved during the move');
  await until('the shoulder\'s share to grow', async () => (await shoulderShare(page)) > upright + 5, 15000);
  await page.locator('#supply-text', { hasText: /^now \d+ mA of 2250 mA, measured by the simulator/ }).waitFor();

  // A target within reach is inside the envelope; one far beyond it is outside.
  await page.locator('#pose-x').fill('200');
  await page.locator('#pose-y').fill('0');
  await page.locator('#pose-z').fill('100');
  await page.locator('#pose-pitch').fill('-90');
  // Planned before it is asked for: the next move's figure against the budget.
  await page.locator('#supply-next', { hasText: /^the typed pose: a \d+\.\d\d s move planned to peak at \d+ mA \(\d+ % of the budget\)$/ }).waitFor();
  await page.locator('#pose-move').click();
  await page.locator('#arm-target', { hasText: 'inside the workspace' }).waitFor();
  await page.locator('#analysis-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'analysis-panel');
  await page.locator('#pose-x').fill('900');
  await page.locator('#supply-next', { hasText: /^the typed pose cannot be moved to: .*\(out_of_reach\)$/ }).waitFor();
  await page.locator('#pose-move').click();
  await page.locator('#arm-target', { hasText: 'outside the workspace — unreachable' }).waitFor();
  await page.locator('#workspace-show').uncheck();
  await until('the legend without the envelope', async () => !(await page.locator('#arm-legend').textContent()).includes('workspace envelope'));
  assert.equal(await pageContractViolations(page), 0);
  assert.deepEqual(visitor.problems.filter((p) => !PROVOKED.test(p)), []);
  await visitor.context.close();
});
