// Calibrating a servo from the page, on a simulated arm built unlike the config (a seeded unit):
// the panel draws the reference pose, moves the arm to it, the operator jogs until the arm
// matches (here a script on the page's own lease, reading the simulator's true angle as the eye
// would), records both poses and saves. The joint then goes where it is told. Then, on a unit
// whose elbow stops short of the config's -165°, its end is jogged onto and marked.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startArmd, stopArmd, api, launchBrowser, openPage, pageContractViolations, screenshot, until } from './harness.mjs';

let server;
let browser;

before(async () => {
  server = await startArmd({ args: ['--unit-seed', '11'] });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopArmd(server);
});

const ELBOW = 2;

async function trueElbow() {
  return (await api(server, 'GET', '/api/sim')).json.joints_deg[ELBOW];
}

async function settled() {
  await until('the arm to stop', async () => (await api(server, 'GET', '/api/sim')).json.servos.every((servo) => !servo.moving), 20000);
}

// Jogged by what the eye sees until the elbow stands at `target` to the servo's resolution.
async function jogOnto(target, lease) {
  for (let step = 0; step < 6 && Math.abs(target - await trueElbow()) >= 0.06; step += 1) {
    const jog = await api(server, 'POST', '/api/jog', { body: { joint: 'elbow', step_deg: target - await trueElbow() }, lease });
    assert.equal(jog.status, 200, jog.text);
    await settled();
  }
  assert.ok(Math.abs(target - await trueElbow()) < 0.1, `the elbow stands at ${await trueElbow()}°, not ${target}°`);
}

test('the Calibrate panel walks the elbow through its two reference poses and saves its calibration', async () => {
  const visitor = await openPage(browser, server);
  const { page } = visitor;
  await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
  await page.locator('#lease-take').click();
  await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
  const lease = await page.evaluate(() => sessionStorage.getItem('armd.lease'));

  // Before: sent to -45°, this unit's elbow stands degrees away.
  const away = await api(server, 'POST', '/api/move/joints', { body: { angles_deg: [0, 90, -45, 0, 0] }, lease });
  assert.equal(away.status, 200, away.text);
  await settled();
  const before = Math.abs(await trueElbow() + 45);
  assert.ok(before > 2, `the unit's elbow is only ${before}° off`);

  await page.locator('#calibration-joint').selectOption('elbow');
  await page.locator('#calibration-status', { hasText: "the config's nominal" }).waitFor();
  const references = (await api(server, 'GET', '/api/calibration/servos')).json.joints[ELBOW].references;
  for (const [i, reference] of references.entries()) {
    const n = i + 1;
    await page.locator(`#calibration-go-${n}`).click();
    await page.locator('#arm-reference', { hasText: 'reference pose' }).waitFor();
    // The panel's move, through the present calibration: done when armd has the arm there.
    await until('the arm sent to the drawn pose', async () => {
      const { joints } = (await api(server, 'GET', '/api/status')).json;
      return joints.every((joint, j) => !joint.moving && Math.abs(joint.angle_deg - reference.pose_deg[j]) < 0.2);
    }, 20000);
    await settled();
    await jogOnto(reference.angle_deg, lease);
    if (n === 1) await screenshot(page, 'calibration-reference');
    await page.locator(`#calibration-record-${n}`).click();
    await page.locator(`#calibration-recorded-${n}`, { hasText: /^recorded at \d+ µs$/ }).waitFor();
  }
  await page.locator('#calibration-save').click();
  await page.locator('#calibration-result', { hasText: /^saved as version 1: Elbow / }).waitFor();
  await page.locator('#calibration-status', { hasText: 'measured on this arm' }).waitFor();
  await screenshot(page, 'calibration-saved');

  // After: the same move puts the elbow where it was sent.
  for (const angle of [-45, -120]) {
    const moved = await api(server, 'POST', '/api/move/joints', { body: { angles_deg: [0, 90, angle, 0, 0] }, lease });
    assert.equal(moved.status, 200, moved.text);
    await settled();
    assert.ok(Math.abs(await trueElbow() - angle) < 0.5, `sent to ${angle}°, the elbow stands at ${await trueElbow()}°`);
  }
  assert.equal((await api(server, 'GET', '/api/calibration/servos')).json.version, 1);
  assert.equal(await pageContractViolations(page), 0);
  assert.deepEqual(visitor.problems, []);
  await visitor.context.close();
});

// The elbow's bracket meets the upper arm at -150°: jogged there from the page's lease in 5°
// steps, then 1° nudges once one falls short, as an operator would, and marked from the panel.
test('the Calibrate panel marks the end stop the elbow is jogged onto', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'armd-stops-'));
  const unit = join(dir, 'unit.json');
  writeFileSync(unit, JSON.stringify({ joints: [{}, {}, { offset_deg: 2, stops_deg: [-150, -5] }, {}, {}] }));
  const stopped = await startArmd({ args: ['--unit', unit] });
  try {
    const visitor = await openPage(browser, stopped);
    const { page } = visitor;
    await until('the link up', async () => (await page.locator('#link-badge').getAttribute('data-tone')) === 'ok', 60000);
    await page.locator('#lease-take').click();
    await page.locator('#lease-badge', { hasText: 'you have control' }).waitFor();
    const lease = await page.evaluate(() => sessionStorage.getItem('armd.lease'));
    const elbow = async () => (await api(stopped, 'GET', '/api/sim')).json.joints_deg[ELBOW];
    const still = async () => {
      let last = null;
      await until('the elbow still', async () => {
        const now = await elbow();
        const done = last !== null && Math.abs(now - last) < 0.01;
        last = now;
        return done;
      }, 20000, 150);
    };
    const jog = async (step) => {
      const answer = await api(stopped, 'POST', '/api/jog', { body: { joint: 'elbow', step_deg: step }, lease });
      assert.equal(answer.status, 200, answer.text);
      await still();
    };
    assert.equal((await api(stopped, 'POST', '/api/move/joints', { body: { angles_deg: [0, 150, -110, 0, 0] }, lease })).status, 200);
    await still();
    for (let step = 5; ;) {
      const seen = await elbow();
      await jog(-step);
      const moved = seen - await elbow();
      if (moved > 0.8 * step) continue;
      if (step === 1) break;
      await jog(step - moved + 1);
      step = 1;
    }
    assert.ok(Math.abs(await elbow() + 150) < 0.3, `the elbow stopped at ${await elbow()}°`);

    await page.locator('#calibration-joint').selectOption('elbow');
    await page.locator('#calibration-range', { hasText: "the config's: no end marked yet" }).waitFor();
    await page.locator('#calibration-mark-end').click();
    await page.locator('#calibration-result', { hasText: /^version 1: Elbow min end at \d+ µs, backed off to \d+ µs; the board holds it$/ }).waitFor();
    await page.locator('#calibration-range', { hasText: 'from its end stops' }).waitFor();
    await screenshot(page, 'calibration-end-marked');
    await still();
    const clear = await elbow() + 150;
    assert.ok(clear > 1.9 && clear < 3.2, `backed off ${clear}° from the stop`);
    const joint = (await api(stopped, 'GET', '/api/calibration/servos')).json.joints[ELBOW];
    assert.equal(joint.range.min_us, joint.calibration.min_us);
    const refused = await api(stopped, 'POST', '/api/jog', { body: { joint: 'elbow', step_deg: -2 }, lease });
    assert.equal(refused.json?.error?.code, 'joint_limit', refused.text);
    assert.equal(await pageContractViolations(page), 0);
    assert.deepEqual(visitor.problems, []);
    await visitor.context.close();
  } finally {
    await stopArmd(stopped);
    rmSync(dir, { recursive: true, force: true });
  }
});
