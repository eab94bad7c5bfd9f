// The link to the arm and to the server: link state (also in the header), the stream's state,
// the API token, the serial ports, connect and disconnect, who holds the control lease, and the
// MQTT broker's link.
import { $, el } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { connectStream } from './ws-stream.js';
import { loadToken, saveToken, isRemembered } from './token-store.js';
import { takeLease, releaseLease } from './lease.js';
import { readLink, readPorts } from './contract.js';
import { refreshStatus } from './live-state.js';
import { showError, showTokenPrompt } from './notices.js';

const BOARD_NAMES = { botboarduino: 'armd firmware', ssc32u: 'SSC-32U' };

// Which kind of board the URL names, unless its scheme already says (ssc32u:...), and the rate it
// answered at, unless the link's message beside it already says (an SSC-32U's names its rate).
function boardText(link) {
  if (!link.board) return '';
  const parts = link.url?.startsWith(`${link.board}:`) ? [] : [BOARD_NAMES[link.board] ?? link.board];
  if (link.baud && !link.message?.includes(`${link.baud} baud`)) parts.push(`${link.baud} baud`);
  return parts.length ? ` (${parts.join(', ')})` : '';
}

const LINK_TONE = { connected: 'ok', ready: 'ok', online: 'ok', connecting: 'warn', handshake: 'warn', reconnecting: 'warn' };

function linkTone(state) {
  if (state === 'server unreachable') return 'bad';
  return LINK_TONE[state] ?? 'bad';
}

function showLink(link) {
  for (const badge of [$('#link-badge'), $('#link-state')]) {
    badge.textContent = link.state;
    badge.dataset.tone = linkTone(link.state);
  }
  $('#link-url').textContent = link.url ? `at ${link.url}${boardText(link)}` : '';
  $('#link-message').textContent = link.message ?? '';
}

// Whether this cell reaches its MQTT broker, and what waits in the outbox when it does not.
function showMqtt(mqtt) {
  const badge = $('#mqtt-state');
  if (!mqtt) {
    badge.textContent = 'not configured';
    badge.dataset.tone = 'idle';
    $('#mqtt-detail').textContent = '';
    return;
  }
  const waiting = mqtt.outbox?.depth ?? 0;
  badge.textContent = mqtt.connected ? 'connected' : 'unreachable';
  badge.dataset.tone = mqtt.connected ? 'ok' : 'bad';
  const parts = [`cell ${mqtt.cell} at ${mqtt.broker}`];
  if (waiting > 0) parts.push(`${waiting} sorted object${waiting === 1 ? '' : 's'} waiting to be delivered`);
  if (mqtt.outbox?.dropped_total > 0) parts.push(`${mqtt.outbox.dropped_total} dropped past the outbox's bounds`);
  if (!mqtt.connected && mqtt.last_error) parts.push(mqtt.last_error);
  $('#mqtt-detail').textContent = parts.join('; ');
}

function showStream(ws) {
  const words = {
    connecting: 'connecting…',
    live: 'live',
    retrying: `reconnecting in ${ws.retryInS ?? 1} s`,
    refused: `refused: ${ws.message ?? 'check the token'}`,
  };
  $('#ws-state').textContent = words[ws.state] ?? ws.state;
  $('#ws-state').dataset.tone = ws.state === 'live' ? 'ok' : ws.state === 'refused' ? 'bad' : 'warn';
}

// Without a token, or with one the server refused, the page says so once, at the top.
function showAuth(auth) {
  const hasToken = Boolean(loadToken());
  $('#token-message').textContent = auth.refused && hasToken
    ? 'The server refused this API token (401). Enter the token armd printed when it first started.'
    : '';
  let prompt = null;
  if (!hasToken) prompt = 'This page needs the API token to show and move the arm. Open the address armd printed at its first start (page: http://…/#token=…), which `armd token` prints again, or enter the token under Connection.';
  else if (auth.refused) prompt = 'The server refused this API token (401). Open the address `armd token` prints, or enter the right token under Connection.';
  showTokenPrompt(prompt);
}

function showLease() {
  const lease = store.get('lease') ?? { held: false };
  const mine = Boolean(store.get('myLease')?.id);
  let words = 'nobody: the arm is free to take';
  if (mine) words = 'you (this page)';
  else if (lease.held) words = lease.holder ? `another operator (${lease.holder})` : 'another operator';
  $('#lease-holder').textContent = words;
  $('#lease-badge').textContent = mine ? 'you have control' : lease.held ? 'controlled elsewhere' : 'nobody in control';
  $('#lease-badge').dataset.tone = mine ? 'ok' : lease.held ? 'warn' : 'idle';
  $('#lease-take').hidden = mine;
  $('#lease-release').hidden = !mine;
}

async function loadPorts() {
  const select = $('#port-list');
  try {
    const ports = readPorts(await api.get('/api/ports'));
    select.replaceChildren(...ports.map((port) => el('option', { value: port.path, text: port.description ? `${port.path} — ${port.description}` : port.path })));
    if (!ports.length) select.append(el('option', { value: '', text: 'no serial ports found' }));
  } catch (error) {
    showError('List serial ports', error);
  }
}

function saveTokenFromForm(event) {
  event.preventDefault();
  saveToken($('#token').value.trim(), $('#token-remember').checked);
  store.update('auth', { refused: false });
  connectStream();
  refreshStatus().catch(() => {});
  loadPorts();
}

async function connectLink() {
  const url = $('#device-url').value.trim() || $('#port-list').value;
  if (!url) return showError('Connect', { message: 'choose a serial port or enter a device URL' });
  const answer = await command('Connect', 'POST', '/api/connection', { url });
  if (answer) store.set('link', readLink(answer, 'POST /api/connection'));
}

async function disconnectLink() {
  const answer = await command('Disconnect', 'DELETE', '/api/connection');
  if (answer) store.set('link', readLink(answer, 'DELETE /api/connection'));
}

export function mountConnectionPanel() {
  $('#token').value = loadToken();
  $('#token-remember').checked = isRemembered();
  $('#token-form').addEventListener('submit', saveTokenFromForm);
  $('#ports-refresh').addEventListener('click', loadPorts);
  $('#link-connect').addEventListener('click', connectLink);
  $('#link-disconnect').addEventListener('click', disconnectLink);
  $('#lease-take').addEventListener('click', takeLease);
  $('#lease-release').addEventListener('click', releaseLease);
  store.on('link', showLink);
  store.on('mqtt', showMqtt);
  store.on('ws', showStream);
  store.on('auth', showAuth);
  store.on('lease', showLease);
  store.on('myLease', showLease);
  loadPorts();
}
