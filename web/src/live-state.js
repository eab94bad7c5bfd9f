// Keeps the store's view of the arm current: the WebSocket pushes changes as they happen, and a
// slower poll of /api/status fills in whatever the stream does not carry (and notices when the
// server goes away).
import * as api from './api-client.js';
import * as store from './store.js';
import * as stream from './ws-stream.js';
import { loadToken } from './token-store.js';
import { readStatus, readArm, readLink, readJob, readIr, readSupply, readProgramRun } from './contract.js';

const POLL_WHILE_LIVE_MS = 3000;
const POLL_WITHOUT_STREAM_MS = 1000;
// A refused token will not start working by itself: ask again now and then, not every second.
const POLL_WHILE_REFUSED_MS = 10000;

function nextPollMs(refused) {
  if (refused) return POLL_WHILE_REFUSED_MS;
  return stream.isLive() ? POLL_WHILE_LIVE_MS : POLL_WITHOUT_STREAM_MS;
}

function applyStatus(status) {
  for (const [key, value] of Object.entries(status)) {
    if (value !== null || key === 'job' || key === 'mqtt') store.set(key, value);
  }
}

let pollTimer = null;

async function poll() {
  clearTimeout(pollTimer);
  let refused = false;
  try {
    applyStatus(readStatus(await api.get('/api/status')));
  } catch (error) {
    refused = error.status === 401;
    const state = error.status === 0 ? 'server unreachable' : refused ? (loadToken() ? 'token refused' : 'token needed') : 'server error';
    store.set('link', { state, url: null, message: error.status === 0 ? null : error.message });
  } finally {
    clearTimeout(pollTimer);  // a poll started by refreshStatus meanwhile: keep one timer
    pollTimer = setTimeout(poll, nextPollMs(refused));
  }
}

function onJoints(data) {
  const arm = readArm(data, 'topic joints');
  if (arm.joints) store.set('joints', arm.joints);
  if (arm.gripper) store.set('gripper', arm.gripper);
  store.set('pose', arm.pose);
}

// Polls now (a new token was entered) and restarts the poll's rhythm from here.
export function refreshStatus() {
  return poll();
}

export function startLiveState() {
  stream.onTopic('joints', onJoints);
  stream.onTopic('link', (data) => store.set('link', readLink(data, 'topic link')));
  stream.onTopic('job', (data) => store.set('job', readJob(data, 'topic job')));
  stream.onTopic('ir', (data) => store.set('ir', readIr(data, 'topic ir')));
  stream.onTopic('supply', (data) => store.set('supply', readSupply(data, 'topic supply')));
  stream.onTopic('program_run', (data) => store.set('programRun', readProgramRun(data, 'topic program_run')));
  poll();
}
