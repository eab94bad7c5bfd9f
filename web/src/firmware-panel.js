// The board's firmware: what it runs, what this armd ships, flashing it through the bootloader
// with progress from the `firmware` topic, and the board's checks (GET /api/doctor).
import { $, el } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { refreshControls } from './controls.js';
import { onTopic } from './ws-stream.js';
import { readDoctor, readFirmware, readFlash } from './contract.js';
import { showError, showInfo } from './notices.js';

const PHASE_WORDS = { connecting: 'reaching the bootloader', writing: 'writing', verifying: 'verifying' };

function flashWords(flash) {
  if (flash.state === 'flashing') {
    const speed = flash.baud ? ` at ${flash.baud} baud` : '';
    return `${PHASE_WORDS[flash.phase] ?? flash.phase} ${flash.percent} %${speed}`;
  }
  if (flash.state === 'succeeded') {
    const took = flash.avrdude_ms === null ? '' : ` in ${(flash.avrdude_ms / 1000).toFixed(1)} s`;
    return flash.board_version ? `flashed${took}; the board runs ${flash.board_version}` : `flashed${took}`;
  }
  if (flash.state === 'failed') return `failed: ${flash.error?.message ?? 'no reason given'}`;
  return '';
}

function showFlash(flash) {
  const progress = $('#flash-progress');
  progress.hidden = flash.state !== 'flashing';
  // Writing and verifying each take about half of avrdude's time.
  const share = { connecting: 0, writing: 0, verifying: 50 }[flash.phase] ?? 0;
  progress.value = share + flash.percent / 2;
  $('#flash-state').textContent = flashWords(flash);
  $('#flash-state').dataset.state = flash.state;
  $('#flash-start').dataset.idle = String(flash.state === 'flashing');
  refreshControls();
}

function showFirmware(firmware) {
  $('#firmware-board').textContent = firmware.board ? firmware.board.version : 'not known (no banner yet)';
  $('#firmware-shipped').textContent = firmware.shipped
    ? `${firmware.shipped.version ?? 'an image without a version'} (${firmware.shipped.bytes} bytes)`
    : `none: ${firmware.shippedError ?? 'no image'}`;
  if (firmware.flash) showFlash(firmware.flash);
}

export async function loadFirmware() {
  try {
    showFirmware(readFirmware(await api.get('/api/firmware')));
  } catch (error) {
    if (error.status !== 0) showError('Load firmware', error);
  }
}

async function startFlash() {
  const body = {};
  const link = store.get('link');
  const chosen = $('#port-list').value;
  if (!link?.url && chosen) body.port = chosen;
  if ($('#flash-baud').value) body.baud = Number($('#flash-baud').value);
  const answer = await command('Flash the board', 'POST', '/api/firmware/flash', body);
  if (answer) showFlash(readFlash(answer, 'POST /api/firmware/flash'));
}

async function runDoctor() {
  $('#doctor-summary').textContent = 'checking…';
  const answer = await command('Check the arm', 'GET', '/api/doctor');
  if (!answer) {
    $('#doctor-summary').textContent = '';
    return;
  }
  const doctor = readDoctor(answer);
  const failed = doctor.checks.filter((check) => !check.ok).length;
  $('#doctor-summary').textContent = doctor.ok ? 'every check passed' : `${failed} of ${doctor.checks.length} checks failed`;
  $('#doctor-summary').dataset.ok = String(doctor.ok);
  $('#doctor-checks').replaceChildren(...doctor.checks.map((check) => el('li', { dataset: { ok: String(check.ok), name: check.name } },
    el('span', { class: 'check-mark', text: check.ok ? '✓' : '✗' }), ` ${check.name}: ${check.found}`,
    check.fix ? el('div', { class: 'hint', text: `→ ${check.fix}` }) : null)));
}

export function mountFirmwarePanel() {
  $('#flash-start').addEventListener('click', startFlash);
  $('#doctor-run').addEventListener('click', runDoctor);
  // The board's version comes with its banner: asked again each time the link comes up.
  let wasReady = false;
  store.on('link', (link) => {
    const ready = link.state === 'ready';
    if (ready && !wasReady) loadFirmware();
    wasReady = ready;
  });
  onTopic('firmware', (data) => {
    const flash = readFlash(data);
    showFlash(flash);
    if (flash.state === 'succeeded') showInfo(`Firmware flashed: ${flashWords(flash)}.`);
    if (flash.state !== 'flashing') loadFirmware();
  });
}
