// The live stream (/ws): authenticate in the first message, subscribe to every topic, hand each
// message to the panels that asked for its topic, and reconnect with a growing delay.
import * as store from './store.js';
import { loadToken } from './token-store.js';
import { showError } from './notices.js';

const TOPICS = ['ir', 'joints', 'link', 'job', 'object', 'carried_object', 'firmware', 'sensor_sweep', 'supply', 'program_run'];
// Above the GP2Y0A21's ~26 Hz, so the IR chart gets every reading the sensor makes.
const MAX_RATE_HZ = 50;
const FIRST_RETRY_MS = 500;
const LONGEST_RETRY_MS = 10000;

const handlers = new Map();
let socket = null;
let retryMs = FIRST_RETRY_MS;
let retryTimer = null;

export function onTopic(topic, handler) {
  if (!handlers.has(topic)) handlers.set(topic, new Set());
  handlers.get(topic).add(handler);
}

export function isLive() {
  return socket?.readyState === WebSocket.OPEN && store.get('ws')?.state === 'live';
}

export function send(message) {
  if (!isLive()) return false;
  socket.send(JSON.stringify(message));
  return true;
}

export function connectStream() {
  clearTimeout(retryTimer);
  if (socket) {
    socket.onclose = null;
    socket.close();
  }
  const token = loadToken();
  const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
  store.set('ws', { state: 'connecting' });
  socket = new WebSocket(url);
  socket.onopen = () => {
    // No token is not an empty token: the server then grants read access or closes, never counts a bad guess.
    socket.send(JSON.stringify(token ? { type: 'auth', token } : { type: 'auth' }));
    socket.send(JSON.stringify({ type: 'subscribe', topics: TOPICS, max_rate_hz: MAX_RATE_HZ }));
  };
  socket.onmessage = (event) => dispatch(event.data);
  socket.onclose = (event) => scheduleRetry(event);
}

function dispatch(payload) {
  let message;
  try {
    message = JSON.parse(payload);
  } catch {
    return;
  }
  if (message.type === 'auth_ok') {
    store.set('ws', { state: 'live' });
    retryMs = FIRST_RETRY_MS;
    return;
  }
  if (message.type === 'error') {
    showError('Live stream', message);
    return;
  }
  for (const handler of handlers.get(message.topic) ?? []) handler(message.data, message);
}

// The server closes with 1008 (policy) and a reason such as "invalid token" when it refuses us.
function scheduleRetry(event) {
  const refused = event.code === 1008;
  store.set('ws', { state: refused ? 'refused' : 'retrying', retryInS: Math.round(retryMs / 1000), message: event.reason || null });
  retryTimer = setTimeout(connectStream, retryMs);
  retryMs = Math.min(retryMs * 2, LONGEST_RETRY_MS);
}
