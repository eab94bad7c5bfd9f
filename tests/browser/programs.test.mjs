// The program editor on the page: three poses taught by jogging (the Cartesian panel's Move to
// pose, the joint jog buttons, the Cartesian jog) and inserted as steps with a wait added and moved
// in among them, saved, checked (the time, the peak current and the path drawn), run step by step
// with the simulator's arm at each pose in turn, then run whole (paused and resumed on the way); a
// keep-out zone over the second pose then fails the check at that step, and the run is refused. A file with every kind of step is imported, edited (a nested
// field, reordered, duplicated, deleted), refused with the field marked, saved as edited and
// exported in the same shape.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { startArmd, stopArmd, api, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';

// A refused run and a refused document are answered 422, which Chromium logs as a failed load.
const PROVOKED = /Failed to load resource: the server responded with a status of 422/;
// The grip point is back at a taught pose when it is this close to where it was taught.
const AT_POSE_MM = 1.5;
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

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const distance = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

async function truth() {
  return (await api(server, 'GET', '/api/sim')).json;
}

async function settled() {
  await until('the arm to stop', async () => (await truth()).servos.every((servo) => !servo.moving), 30000);
}

// The page's own grip point (what it inserts as a pose comes from the same live state) agrees
// with the simulator's.
async function pageCaughtUp(page) {
  const grip = (await truth()).grip_point_mm;
  await until('the page to show the arm where it is', async () => {
    const numbers = ((await page.locator('#arm-pose').textContent()).match(/-?\d+/g) ?? []).map(Number);
    return numbers.length >= 3 && distance(numbers.slice(0, 3), grip) < 2;
  }, 15000);
  return grip;
}

async function moveTo(page, [x, y, z], pitch = -90) {
  await page.locator('#pose-x').fill(String(x));
  await page.locator('#pose-y').fill(String(y));
  await page.locator('#pose-z').fill(String(z));
  await page.locator('#pose-pitch').fill(String(pitch));
  await page.locator('#pose-move').click();
  await until(`the grip point at ${x}, ${y}, ${z}`, async () => distance((await truth()).grip_point_mm, [x, y, z]) < 1.5, 30000);
  await settled();
}

async function tap(page, selector, times) {
  for (let i = 0; i < times; i += 1) {
    await page.locator(selector).click();
    await sleep(300);
    await settled();
  }
}

async function insertPose(page, taught) {
  taught.push(await pageCaughtUp(page));
  await page.locator('#program-insert-pose').click();
  await page.locator(`#program-steps li[data-step="${taught.length}"][data-kind="move_joints"]`).waitFor();
}

function leaseOf(page) {
  return page.evaluate(() => sessionStorage.getItem('armd.lease'));
}

async function takeControlAndWake(page) {
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#program-list', { hasText: 'No programs saved yet.' }).waitFor();
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
  await page.locator('#wake-arm').click();
  await page.locator('#wake').waitFor({ state: 'hidden', timeout: 60000 });
  await settled();
}

async function noProblems(visitor) {
  assert.equal(await pageContractViolations(visitor.page), 0);
  assert.deepEqual(visitor.problems.filter((p) => !PROVOKED.test(p)), []);
  await server.contract.settle();
  assert.deepEqual(server.contract.violations, []);
}

test('three poses taught by jogging are saved, checked, run, and refused once a zone covers one', async () => {
  const visitor = await openPage(browser, server);
  try {
    await teachCheckAndRun(visitor);
  } finally {
    await releaseAndClose(visitor);
  }
});

// The next test's page takes the lease: this one's must not hold it, passed or failed.
async function releaseAndClose(visitor) {
  await api(server, 'DELETE', '/api/lease', { lease: await leaseOf(visitor.page) });
  await visitor.context.close();
}

async function teachCheckAndRun(visitor) {
  const { page } = visitor;
  await takeControlAndWake(page);

  const taught = [];
  await moveTo(page, [200, -80, 120]);
  await insertPose(page, taught);
  await page.locator('#jog-step').selectOption('10');
  await tap(page, '#jog-base-plus', 4);
  await tap(page, '#cart-z-minus', 2);
  await insertPose(page, taught);
  await moveTo(page, [220, -30, 150], -45);
  await insertPose(page, taught);
  const status = (await api(server, 'GET', '/api/status')).json;
  const base = status.joints.find((joint) => joint.name === 'base').angle_deg;
  assert.ok(Math.abs(Number(await page.locator('[data-field="steps[2].move_joints.angles_deg[0]"]').inputValue()) - base) < 0.2, 'the third step holds the base angle the arm stands at');
  // A pause after the first pose, added last and moved into place: the run's moves take a few
  // tenths of a second each, and this is when it can be paused in the test's own time.
  await page.locator('#program-add-kind').selectOption('wait');
  await page.locator('#program-add').click();
  await page.locator('[data-field="steps[3].wait.duration_s"]').fill('2');
  await page.getByRole('button', { name: 'Move step 4 up', exact: true }).click();
  await page.getByRole('button', { name: 'Move step 3 up', exact: true }).click();
  await page.locator('#program-steps li[data-step="2"][data-kind="wait"]').waitFor();

  await page.locator('#program-name').fill('three-poses');
  await page.locator('#program-description').fill('Teach-by-jogging demo');
  await page.locator('#program-save').click();
  await page.locator('#program-status', { hasText: '“three-poses”: version 1' }).waitFor();
  await page.locator('#program-list li[data-program="three-poses"]', { hasText: '4 steps' }).waitFor();
  const saved = (await api(server, 'GET', '/api/programs/three-poses')).json;
  assert.equal(saved.description, 'Teach-by-jogging demo');
  assert.deepEqual(saved.steps.map((step) => Object.keys(step)), [['move_joints'], ['wait'], ['move_joints'], ['move_joints']]);
  assert.equal(saved.steps[1].wait.duration_s, 2);

  await page.locator('#program-check').click();
  await page.locator('#program-check-summary[data-ok="true"]', { hasText: /^Checked: \d+\.\d s in all; peak \d+ mA of the \d+ mA budget \(\d+ %\), \d+ % of the [a-z ]+ servo's rating\.$/ }).waitFor();
  for (const step of ['1', '2', '3', '4']) {
    await page.locator(`#program-steps li[data-step="${step}"] > .step-check`, { hasText: /^\d+\.\d s · peak \d+ mA · \d+ % of the [a-z ]+ servo's rating$/ }).waitFor();
  }
  const points = Number((await page.locator('#arm-program').textContent()).match(/\((\d+) points\)/)?.[1]);
  assert.ok(points > 3, `the path has its points drawn (${points})`);
  await page.locator('#arm-legend', { hasText: 'checked program' }).waitFor();
  await page.locator('#arm-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'program-checked');

  // Step by step the run waits before each step and one resume runs one: the simulated arm stands
  // at the first and the second taught pose in turn.
  await page.locator('#program-step-mode').check();
  await page.locator('#program-run').click();
  await page.locator('#program-run-state[data-state="paused"]', { hasText: 'step by step' }).waitFor();
  for (const [i, pose] of [taught[0], null, taught[1]].entries()) {
    await page.locator('#program-resume', { hasText: 'Run the next step' }).click();
    await page.locator('#program-run-state[data-state="paused"]', { hasText: `${i + 1} of 4 steps done` }).waitFor({ timeout: 30000 });
    await settled();
    if (pose) assert.ok(distance((await truth()).grip_point_mm, pose) < AT_POSE_MM, `after step ${i + 1} the arm is at its pose`);
  }
  await page.locator('#program-abort').click();
  await page.locator('#program-run-state[data-state="aborted"]').waitFor();
  await page.locator('#program-step-mode').uncheck();

  // A whole run, paused during the wait, with the running step marked as it goes.
  await page.locator('#program-run').click();
  await page.locator('#program-steps li.running[data-step="2"]').waitFor();
  await page.locator('#program-pause').click();
  await page.locator('#program-run-state[data-state="paused"]', { hasText: '2 of 4 steps done' }).waitFor({ timeout: 30000 });
  await page.locator('#program-steps li.running').waitFor();
  await page.locator('#program-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'program-running');
  await page.locator('#program-resume', { hasText: 'Resume' }).click();
  await page.locator('#program-run-state[data-state="completed"]', { hasText: '4 of 4 steps done' }).waitFor({ timeout: 60000 });
  await settled();
  assert.ok(distance((await truth()).grip_point_mm, taught[2]) < AT_POSE_MM, 'the run ends at the third pose');
  const end = (await truth()).joints_deg;
  saved.steps[3].move_joints.angles_deg.forEach((angle, i) => assert.ok(Math.abs(end[i] - angle) < 1, `joint ${i} ends at ${angle}° (${end[i]}°)`));
  assert.equal(await page.locator('#program-steps li.running').count(), 0);

  // A zone over the second pose: the check fails at its step, naming the zone, and the run is
  // refused.
  const zone = { min_mm: taught[1].map((v) => Math.round(v - 30)), max_mm: taught[1].map((v) => Math.round(v + 30)) };
  const put = await api(server, 'PUT', '/api/keep-out/zones/over-pose-2', { body: zone, lease: await leaseOf(page) });
  assert.equal(put.status, 200, put.text);
  await page.locator('#program-check').click();
  await page.locator('#program-check-summary[data-ok="false"]', { hasText: /^Fails at step 3: .*\(keep_out\)/ }).waitFor();
  await page.locator('#program-steps li.failing[data-step="3"] > .step-failure', { hasText: /^Fails: .*\(keep_out\) — keep-out zone “over-pose-2”$/ }).waitFor();
  assert.equal(await page.locator('#program-steps li.failing').count(), 1);
  await page.locator('#keepout-zones li[data-zone="over-pose-2"]').waitFor();
  await page.locator('#arm-legend', { hasText: 'keep-out zone' }).waitFor();
  for (const step of ['1', '2']) await page.locator(`#program-steps li[data-step="${step}"] > .step-check`, { hasText: / s · peak / }).waitFor();
  await page.locator('#program-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'program-check-keep-out');

  const before = (await truth()).grip_point_mm;
  await page.locator('#program-run').click();
  await page.locator('#notices', { hasText: /Run program “three-poses”: .*\(keep_out, step 3\)/ }).waitFor();
  await page.locator('#program-error', { hasText: 'keep_out' }).waitFor();
  await page.locator('#program-steps li.failing[data-step="3"]').waitFor();
  await sleep(1000);
  assert.ok(distance((await truth()).grip_point_mm, before) < 0.5, 'the refused run did not move the arm');
  assert.equal(await page.locator('#program-run-state').getAttribute('data-state'), 'completed');

  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#program-export').click()]);
  assert.equal(download.suggestedFilename(), 'three-poses.json');
  assert.deepEqual(JSON.parse(await readFile(await download.path(), 'utf8')), { name: 'three-poses', description: saved.description, steps: saved.steps });
  await noProblems(visitor);
}

// Every kind of step, each optional field given (sort_cycle's until_empty_s too, which the server
// adds beside the contract's mode), so the stored document is the file as edited.
const ALL_KINDS = {
  name: 'all-kinds',
  description: 'One of each',
  steps: [
    { move_joints: { angles_deg: [0, 60, -60, -45, 0], gripper_mm: 30 }, label: 'over the area' },
    { move_pose: { x_mm: 200, y_mm: 0, z_mm: 120, pitch_deg: -90, roll_deg: 0, path: 'line' } },
    { gripper: { action: 'close' } },
    { gripper: { opening_mm: 20 } },
    { wait: { duration_s: 1.5 } },
    { wait_ir: { below_mm: 100, timeout_s: 10 } },
    { repeat: { times: 3, steps: [{ wait: { duration_s: 0.2 } }, { speed: { percent: 80 } }] } },
    { sort_cycle: { mode: 2, until_empty_s: 5 } },
    { speed: { percent: 50 } },
  ],
};

test('a file with every kind of step is imported, edited, refused with its field marked, saved and exported as edited', async () => {
  const visitor = await openPage(browser, server);
  try {
    await importEditAndExport(visitor);
  } finally {
    await releaseAndClose(visitor);
  }
});

async function importEditAndExport(visitor) {
  const { page } = visitor;
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();

  await page.locator('#program-new').click();
  await page.locator('#program-import').setInputFiles({ name: 'all-kinds.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(ALL_KINDS)) });
  await page.locator('#program-steps li[data-step="9"][data-kind="speed"]').waitFor();
  assert.equal(await page.locator('#program-name').inputValue(), 'all-kinds');
  assert.equal(await page.locator('#program-steps li[data-step="7.2"]').getAttribute('data-kind'), 'speed');
  assert.equal(await page.locator('[data-field="steps[0].label"]').inputValue(), 'over the area');
  assert.equal(await page.locator('[data-field="steps[1].move_pose.path"]').inputValue(), 'line');
  assert.equal(await page.locator('[data-field="steps[3].gripper.action"]').inputValue(), 'opening');

  // A wait of no time is refused by the server, which names the field; the editor marks it.
  await page.locator('[data-field="steps[4].wait.duration_s"]').fill('0');
  await page.locator('#program-save').click();
  await page.locator('#program-error', { hasText: 'field steps[4].wait.duration_s' }).waitFor();
  await page.locator('[data-field="steps[4].wait.duration_s"].invalid').waitFor();
  assert.equal((await api(server, 'GET', '/api/programs/all-kinds')).status, 404);

  const expected = structuredClone(ALL_KINDS.steps);
  await page.locator('[data-field="steps[4].wait.duration_s"]').fill('2');
  expected[4].wait.duration_s = 2;
  await page.locator('[data-field="steps[6].repeat.steps[0].wait.duration_s"]').fill('0.3');
  expected[6].repeat.steps[0].wait.duration_s = 0.3;
  await page.locator('#program-steps li[data-step="6"] select[aria-label="Below or above"]').selectOption('above_mm');
  expected[5].wait_ir = { above_mm: 100, timeout_s: 10 };
  await page.getByRole('button', { name: 'Move step 7.2 up', exact: true }).click();
  expected[6].repeat.steps.reverse();
  await page.getByRole('button', { name: 'Move step 2 up', exact: true }).click();
  expected.splice(0, 2, expected[1], expected[0]);
  await page.getByRole('button', { name: 'Duplicate step 3', exact: true }).click();
  expected.splice(3, 0, structuredClone(expected[2]));
  await page.getByRole('button', { name: 'Delete step 10', exact: true }).click();
  expected.pop();
  await page.locator('#program-add-kind').selectOption('wait');
  await page.locator('#program-add').click();
  expected.push({ wait: { duration_s: 1 } });
  await page.locator('[data-field="steps[9].label"]').fill('last');
  expected[9].label = 'last';

  await page.locator('#program-save').click();
  await page.locator('#program-status', { hasText: '“all-kinds”: version 1' }).waitFor();
  assert.equal(await page.locator('#program-error').textContent(), '');
  const saved = (await api(server, 'GET', '/api/programs/all-kinds')).json;
  assert.deepEqual(saved.steps, expected);
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#program-export').click()]);
  assert.deepEqual(JSON.parse(await readFile(await download.path(), 'utf8')), { name: 'all-kinds', description: 'One of each', steps: expected });
  await page.locator('#program-panel').scrollIntoViewIfNeeded();
  await screenshot(page, 'program-editor');

  // Opened again from the list, it is the document as saved.
  await page.locator('#program-new').click();
  await page.getByRole('button', { name: 'Open program all-kinds' }).click();
  await page.locator('#program-steps li[data-step="10"]').waitFor();
  assert.equal(await page.locator('[data-field="steps[9].label"]').inputValue(), 'last');
  await noProblems(visitor);
}
