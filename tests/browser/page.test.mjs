// The operator page in Chromium against a real `armd serve --sim`: the token prompt and the
// token in the address, waking the limp arm, jogging, the dead-man on a held button, an
// unreachable Cartesian target, a mode 2 job and its history, the CSV, the emergency stop, a
// second operator without the lease, the phone width, and screenshots of the main views. Every
// answer and WebSocket message the pages receive is checked against the server's document.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { startArmd, stopArmd, api, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';

// Chromium logs every non-2xx answer as a console error. These are the refusals the tests provoke
// on purpose (an unreachable pose, a jog without the lease); anything else is a real error.
const PROVOKED = /Failed to load resource: the server responded with a status of (409|422|423|403)/;
// A page without the right token is refused (401) until it has one.
const REFUSED = /Failed to load resource: the server responded with a status of 401/;
const PHONE = { width: 390, height: 844 };
const LIMP_REASON = 'The servos are limp: wake the arm first';

let server;
let browser;
let operator;

function joints(status) {
  const list = Array.isArray(status?.joints) ? status.joints : status?.joints?.joints ?? [];
  return list;
}

async function jointAngle(name) {
  const { json } = await api(server, 'GET', '/api/status');
  const joint = joints(json).find((j) => (j.name ?? j.joint) === name);
  assert.ok(joint, `/api/status has no joint ${name}`);
  return joint.angle_deg;
}

async function pageAngle(page, joint) {
  const text = await page.locator(`#joint-${joint} .joint-angle`).textContent();
  return Number.parseFloat(text);
}

async function jobStatus(id) {
  const { json } = await api(server, 'GET', `/api/jobs/${id}`);
  return json?.status ?? json?.state ?? json?.job?.status;
}

async function currentJobId() {
  const { json } = await api(server, 'GET', '/api/status');
  return json?.job?.id ?? json?.job?.job_id ?? null;
}

// Waits until every servo has a position and none is moving: a manual move still running refuses
// the next one (409 motion_running), and on a loaded host the first move from limp takes a while.
async function armAtRest(timeoutMs = 60000) {
  return until('the arm to come to rest', async () => {
    const { json } = await api(server, 'GET', '/api/status');
    const list = joints(json);
    const resting = json?.device?.moving === false && list.length === 5 &&
      list.every((j) => j.angle_deg !== null && !j.moving) && json?.gripper?.moving === false;
    return resting ? json : null;
  }, timeoutMs);
}

// Waits until the joint has not moved by more than `tolerance` over `quietMs`. A loaded host
// gets 30 s; a failure says what the arm was doing, to tell a slow host from a runaway joint.
async function settled(joint, quietMs = 400, tolerance = 0.2) {
  let previous = await jointAngle(joint);
  try {
    return await until(`${joint} to stop moving`, async () => {
      await new Promise((r) => setTimeout(r, quietMs));
      const now = await jointAngle(joint);
      const still = Math.abs(now - previous) <= tolerance;
      previous = now;
      return still ? now : null;
    }, 30000, 0);
  } catch (error) {
    const { json } = await api(server, 'GET', '/api/status');
    throw new Error(`${error.message}; /api/status: ${JSON.stringify({ device: json?.device, joints: json?.joints, job: json?.job })}`);
  }
}

before(async () => {
  server = await startArmd();
  browser = await launchBrowser();
  operator = await openPage(browser, server);
  const { page } = operator;
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
  await until('the page to show the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok');
});

after(async () => {
  await browser?.close();
  await stopArmd(server);
});

// The notices under the header, as the operator reads them.
function notices(page) {
  return page.locator('#notices li').allTextContents();
}

test('the link line names the board and the rate it answered at, once', async () => {
  const line = await operator.page.locator('#link-url').textContent();
  assert.match(line, /^at \S+ \(armd firmware, 115200 baud\)$/);
});

test('a page without a token shows one prompt, no 401 notices, until the token is entered', async () => {
  const visitor = await openPage(browser, server, { token: null });
  const { page } = visitor;
  await page.locator('#token-prompt', { hasText: 'needs the API token' }).waitFor();
  await page.locator('#link-badge', { hasText: 'token needed' }).waitFor();
  // Every load at start (status, history, statistics, poses, ports, model) has been refused by now.
  await page.waitForLoadState('networkidle');
  const shown = await notices(page);
  assert.equal(shown.length, 1, `one prompt and nothing else: ${JSON.stringify(shown)}`);
  assert.doesNotMatch(shown[0], /401|Load /);
  assert.ok(await page.locator('#lease-take').isDisabled(), 'taking control waits for the token');
  await screenshot(page, 'no-token');
  await page.locator('#token').fill(server.token);
  await page.locator('#token-form button[type=submit]').click();
  await page.locator('#token-prompt').waitFor({ state: 'detached' });
  await until('the page to show the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok');
  await until('the history to load', async () => (await page.locator('#history-total').textContent()) !== '—');
  assert.deepEqual(await notices(page), []);
  assert.deepEqual(visitor.problems.filter((p) => !REFUSED.test(p)), []);
  await visitor.context.close();
});

test('the token in the address logs in, leaves the address bar, and a reload stays logged in', async () => {
  const visitor = await openPage(browser, server, { token: null, path: `/#token=${server.token}` });
  const { page } = visitor;
  await until('the page to show the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok');
  const href = await page.evaluate(() => location.href);
  assert.equal(href, `${server.url}/`, 'the token is gone from the address');
  assert.equal(await page.evaluate(() => sessionStorage.getItem('armd.token')), server.token, 'stored as a typed token is');
  await page.reload();
  await until('the reloaded page to show the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok');
  assert.equal(await page.locator('#token-prompt').count(), 0);
  assert.equal(await page.locator('#mqtt-state').textContent(), 'not configured', 'this armd publishes to no broker');
  assert.deepEqual(await notices(page), []);
  assert.deepEqual(visitor.problems, []);
  await visitor.context.close();
});

test('a fresh start: jog waits for the wake, which brings the arm to the start pose one servo at a time', async () => {
  const { page } = operator;
  const button = page.locator('#jog-base-plus');
  await page.locator('#wake').waitFor({ state: 'visible' });
  await until('the jog to say it waits for the wake', async () => (await button.getAttribute('title')) === LIMP_REASON);
  assert.ok(await button.isDisabled(), 'jog is disabled while the servos are limp');
  assert.match(await page.locator('#wake-reason').textContent(), /servos are limp: wake the arm first/);
  await screenshot(page, 'wake-laptop');
  const { json: poses } = await api(server, 'GET', '/api/poses');
  const start = poses.poses.start;
  await page.locator('#wake-arm').click();
  const status = await until('the arm to reach the start pose', async () => {
    const { json } = await api(server, 'GET', '/api/status');
    const there = joints(json).every((j, i) => j.angle_deg !== null && Math.abs(j.angle_deg - start.joints_deg[i]) < 1) &&
      Math.abs((json.gripper.opening_mm ?? -100) - start.gripper_mm) < 1;
    return there ? json : null;
  }, 60000, 200);
  assert.equal(joints(status).length, 5);
  await until('the jog to be enabled', async () => !(await button.isDisabled()));
  await page.locator('#wake').waitFor({ state: 'hidden' });
  await armAtRest();
});

test('a wrong token is refused with a clear message', async () => {
  const visitor = await openPage(browser, server, { token: 'not-the-token-0000000000' });
  await visitor.page.locator('#token').fill('still-not-the-token-000000');
  await visitor.page.locator('#token-form button[type=submit]').click();
  await visitor.page.locator('#token-message', { hasText: '401' }).waitFor();
  await visitor.context.close();
});

test('jogging a joint changes it on the page and in /api/status', async () => {
  const { page } = operator;
  const before = await settled('base');
  await page.locator('#jog-step').selectOption('5');
  await page.locator('#jog-base-plus').click();
  const after = await until('base to move one 5° step', async () => {
    const now = await settled('base');
    return Math.abs(now - before) > 1 ? now : null;
  });
  assert.ok(Math.abs(after - before - 5) < 1.5, `base moved ${after - before}°, expected 5°`);
  await until('the page to show the new base angle', async () => Math.abs((await pageAngle(page, 'base')) - after) < 1);
  await screenshot(page, 'jog-laptop');
});

test('a held jog button moves the joint until released, then it stops', async () => {
  const { page } = operator;
  const start = await settled('base');
  const button = page.locator('#jog-base-minus');
  const box = await button.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await until('base to keep moving while held', async () => start - (await jointAngle('base')) > 8, 15000);
  await page.mouse.up();
  const stoppedAt = await settled('base');
  await new Promise((r) => setTimeout(r, 1000));
  const later = await jointAngle('base');
  assert.ok(Math.abs(later - stoppedAt) < 0.5, `base kept moving after release: ${stoppedAt} → ${later}`);
  await until('the page to agree', async () => Math.abs((await pageAngle(page, 'base')) - later) < 1);
});

test('an unreachable Cartesian target shows the server\'s reason', async () => {
  const { page } = operator;
  await page.locator('#pose-x').fill('2000');
  await page.locator('#pose-y').fill('0');
  await page.locator('#pose-z').fill('100');
  await page.locator('#pose-pitch').fill('0');
  await page.locator('#pose-move').click();
  const reason = page.locator('#cartesian-reason');
  await reason.waitFor({ state: 'visible' });
  assert.match(await reason.textContent(), /Not moved: .+/);
  assert.match(await page.locator('#arm-target').textContent(), /unreachable/);
  await screenshot(page, 'cartesian-unreachable');
});

test('mode 2 on five objects fills the history and the statistics; the CSV downloads', async () => {
  const { page } = operator;
  await page.locator('#job-mode').selectOption('2');
  await page.locator('#job-by-count').check();
  await page.locator('#job-count').fill('5');
  await page.locator('#job-start').click();
  const id = await until('the job to start', currentJobId);
  await page.locator('#job-summary', { hasText: 'running' }).waitFor();
  await screenshot(page, 'sorting-running');
  await until('job to complete', async () => (await jobStatus(id)) === 'completed', 240000, 500);
  await page.locator('#job-summary', { hasText: 'completed' }).waitFor();
  await until('five history rows', async () => (await page.locator('#history-rows tr').count()) === 5 && (await page.locator('#history-total').textContent()).endsWith('of 5'), 15000);
  const counted = await until('statistics for five objects', async () => {
    const values = await page.locator('#stats-counts dd').allTextContents();
    const names = await page.locator('#stats-counts dt').allTextContents();
    const sum = values.reduce((s, v, i) => (['total'].includes(names[i]) ? s : s + Number(v)), 0);
    return sum === 5 ? names : null;
  });
  assert.ok(counted.some((name) => /short|tall/.test(name)), `counts per class: ${counted}`);
  assert.ok((await page.locator('#event-log li').count()) >= 5, 'the event log shows the job and its objects');
  await page.locator('#history-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'history');

  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#history-csv').click()]);
  const csv = await readFile(await download.path(), 'utf8');
  const lines = csv.trim().split(/\r?\n/);
  assert.equal(lines.length, 6, `CSV has a header and five rows:\n${csv}`);
  assert.match(lines[0], /height/i);
});

test('the emergency stop key stops a running job', async () => {
  const { page } = operator;
  await page.locator('#job-mode').selectOption('2');
  await page.locator('#job-until-empty').check();
  await page.locator('#job-start').click();
  const id = await until('a second job to start', async () => {
    const current = await currentJobId();
    return current && (await jobStatus(current)) === 'running' ? current : null;
  });
  await page.locator('#job-summary', { hasText: 'running' }).waitFor();
  await page.locator('body').press('Escape');
  await until('the job to abort', async () => (await jobStatus(id)) === 'aborted', 10000);
  await page.locator('#estop-banner').waitFor({ state: 'visible' });
  await screenshot(page, 'estop');
  await page.locator('#estop-reset').click();
  await page.locator('#estop-banner').waitFor({ state: 'hidden' });
});

test('a second browser without the lease cannot jog', async () => {
  const second = await openPage(browser, server, { viewport: { width: 820, height: 1180 } });
  const { page } = second;
  await page.locator('#lease-holder', { hasText: 'another operator' }).waitFor();
  assert.ok(await page.locator('#jog-base-plus').isDisabled(), 'jog buttons are disabled without the lease');
  const before = await settled('base');
  await page.locator('body').press('q');
  const refused = await page.evaluate(async () => {
    const response = await fetch('/api/jog', { method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Api-Key': sessionStorage.getItem('armd.token') }, body: JSON.stringify({ joint: 'base', step_deg: 5 }) });
    return response.status;
  });
  assert.ok(refused >= 400, `a jog without the lease was answered ${refused}`);
  await new Promise((r) => setTimeout(r, 800));
  assert.ok(Math.abs((await jointAngle('base')) - before) < 0.5, 'base did not move');
  await screenshot(page, 'second-operator-tablet');
  assert.deepEqual(second.problems.filter((p) => !PROVOKED.test(p)), []);
  await second.context.close();
});

test('at phone width every panel fits and the key controls are on screen', async () => {
  const phone = await openPage(browser, server, { viewport: PHONE });
  const { page } = phone;
  await until('the page to show the joints', async () => (await page.locator('#joint-base .joint-angle').textContent()) !== '—');
  const overflowing = await page.evaluate(() => [...document.querySelectorAll('.panel, .topbar, #notices')]
    .filter((panel) => panel.scrollWidth > panel.clientWidth)
    .map((panel) => `${panel.id || panel.className}: ${panel.scrollWidth} > ${panel.clientWidth}`));
  assert.deepEqual(overflowing, []);
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth), 'the page does not scroll sideways');
  for (const selector of ['#estop', '#jog-base-minus', '#jog-base-plus', '#joint-base .joint-angle', '#joint-base .joint-limits', '#joint-base .joint-meter', '#joint-gripper .joint-meter', '#pose-move', '#job-start', '#history-csv']) {
    const control = page.locator(selector);
    await control.scrollIntoViewIfNeeded();
    assert.ok(await control.isVisible(), `${selector} is visible`);
    const box = await control.boundingBox();
    assert.ok(box.x >= 0 && box.x + box.width <= PHONE.width, `${selector} lies within the width: ${JSON.stringify(box)}`);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  await screenshot(page, 'phone');
  assert.deepEqual(phone.problems, []);
  await phone.context.close();
});

test('the operator\'s page logged no console errors and read every field it needs', async () => {
  assert.deepEqual(operator.problems.filter((p) => !PROVOKED.test(p)), []);
  assert.equal(await pageContractViolations(operator.page), 0);
});

test('every answer and WebSocket message the pages received matches the server\'s document', async () => {
  await server.contract.settle();
  assert.deepEqual(server.contract.violations, []);
  assert.ok(server.contract.checked.responses > 0, 'answers were checked');
});

test('the page says when the server is unreachable and disables the controls', async () => {
  const { page } = operator;
  server.child.kill('SIGTERM');
  await server.exited;
  await page.locator('#link-badge', { hasText: 'server unreachable' }).waitFor({ timeout: 10000 });
  assert.ok(await page.locator('#jog-base-plus').isDisabled());
  await screenshot(page, 'server-unreachable');
});
