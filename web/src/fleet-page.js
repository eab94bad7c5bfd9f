// The plant view (`armd fleet serve`, docs/fleet.md "Plant view"): every cell on the broker, its
// figures live from the `fleet` topic, each cell's name a link to its own page. Read-only: it
// sends nothing but its subscription.
import './styles.css';
import './fleet.css';
import { readErrorBody, readFleet } from './contract.js';
import { loadToken, takeTokenFromAddress } from './token-store.js';

const TOPIC = 'fleet';
const COUNTS = ['short', 'tall', 'flagged', 'dropped', 'sorted'];
const FIRST_RETRY_MS = 500;
const LONGEST_RETRY_MS = 10000;

const $ = (id) => document.getElementById(id);
let retryMs = FIRST_RETRY_MS;

function setBadge(id, tone, text) {
  const badge = $(id);
  badge.dataset.tone = tone;
  badge.textContent = text;
}

function showNotice(text) {
  const item = document.createElement('li');
  item.className = 'notice notice-error';
  item.textContent = text;
  $('notices').replaceChildren(item);
}

function clearNotice() {
  $('notices').replaceChildren();
}

// A cell's page link comes from what the cell published; only a web address becomes a link.
function pageLink(url) {
  try {
    const parsed = new URL(url);
    return parsed.protocol === 'http:' || parsed.protocol === 'https:' ? parsed.href : null;
  } catch {
    return null;
  }
}

function cellName(cell) {
  const href = cell.page_url && pageLink(cell.page_url);
  if (!href) return document.createTextNode(cell.cell);
  const link = document.createElement('a');
  link.href = href;
  link.rel = 'noopener';
  link.textContent = cell.cell;
  return link;
}

function presence(online) {
  const badge = document.createElement('span');
  badge.className = 'badge';
  badge.dataset.tone = online === null ? 'warn' : online ? 'ok' : 'bad';
  badge.textContent = online === null ? 'not told yet' : online ? 'online' : 'offline';
  return badge;
}

function jobText(job) {
  if (!job) return '—';
  return `#${job.id} ${job.status}${job.step ? ` · ${job.step}` : ''} (mode ${job.mode})`;
}

function cellData(name, content, numeric = false) {
  const td = document.createElement('td');
  td.dataset.field = name;
  if (numeric) td.className = 'num';
  if (content instanceof Node) td.append(content);
  else td.textContent = content;
  return td;
}

function cellRow(cell) {
  const row = document.createElement('tr');
  row.dataset.cell = cell.cell;
  row.append(
    cellData('cell', cellName(cell)),
    cellData('online', presence(cell.online)),
    cellData('link', cell.link ?? '—'),
    cellData('job', jobText(cell.job)),
    cellData('objects_per_minute', String(cell.objects_per_minute ?? '—'), true),
    ...COUNTS.map((name) => cellData(name, cell.counts ? String(cell.counts[name] ?? '—') : '—', true)),
    cellData('last_seen', cell.last_seen ? new Date(cell.last_seen).toLocaleTimeString() : '—'),
  );
  return row;
}

function render(fleet) {
  const { broker, cells } = fleet;
  if (broker) {
    setBadge('broker-state', broker.connected ? 'ok' : 'bad', broker.connected ? 'connected' : `not connected${broker.last_error ? `: ${broker.last_error}` : ''}`);
    $('broker-url').textContent = broker.url ?? '';
  }
  $('cell-rows').replaceChildren(...cells.map(cellRow));
  $('no-cells').hidden = cells.length > 0;
}

function headers() {
  const token = loadToken();
  return token ? { Accept: 'application/json', 'X-Api-Key': token } : { Accept: 'application/json' };
}

// The whole view at once, on every (re)connection: the topic only says what changed since.
async function loadFleet() {
  try {
    const response = await fetch('/api/fleet', { headers: headers() });
    const body = await response.json();
    if (response.status === 401) {
      showNotice('This view needs its API token: open the address armd fleet serve printed (…/#token=…).');
      return;
    }
    if (!response.ok) {
      const { code, message } = readErrorBody(body, 'GET /api/fleet');
      showNotice(`GET /api/fleet: ${message} (${code})`);
      return;
    }
    clearNotice();
    render(readFleet(body));
  } catch {
    setBadge('stream-state', 'bad', 'server unreachable');
  }
}

function dispatch(payload) {
  let message;
  try {
    message = JSON.parse(payload);
  } catch {
    return;
  }
  if (message.type === 'auth_ok') {
    retryMs = FIRST_RETRY_MS;
    setBadge('stream-state', 'ok', 'live');
    loadFleet();
  } else if (message.type === 'error') {
    showNotice(`Live stream: ${message.message} (${message.code})`);
  } else if (message.topic === TOPIC) {
    render(readFleet(message.data, 'ws fleet'));
  }
}

function connect() {
  const token = loadToken();
  const socket = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`);
  socket.onopen = () => {
    socket.send(JSON.stringify(token ? { type: 'auth', token } : { type: 'auth' }));
    socket.send(JSON.stringify({ type: 'subscribe', topics: [TOPIC] }));
  };
  socket.onmessage = (event) => dispatch(event.data);
  socket.onclose = (event) => {
    setBadge('stream-state', 'bad', event.code === 1008 ? `refused: ${event.reason}` : `reconnecting in ${Math.round(retryMs / 1000)} s`);
    setTimeout(connect, retryMs);
    retryMs = Math.min(retryMs * 2, LONGEST_RETRY_MS);
  };
}

takeTokenFromAddress();
connect();
