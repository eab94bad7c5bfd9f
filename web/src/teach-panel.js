// Teaching: save the arm's current joints as a named pose (the measuring pose, a bucket, an
// area) and run the baseline calibration of the empty sorting area.
import { $, el, fmt } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { readPoses, readBaseline } from './contract.js';
import { showInfo, showError } from './notices.js';

// The paper's poses, offered until the server lists its own.
const PAPER_POSES = ['measure', 'start', 'bucket', 'bucket_short', 'bucket_tall', 'area_short', 'area_tall'];

function showPoseNames(names) {
  const select = $('#teach-pose');
  const chosen = select.value;
  select.replaceChildren(...names.map((name) => el('option', { value: name, text: name.replace(/[._]/g, ' ') })));
  if (names.includes(chosen)) select.value = chosen;
}

export async function loadPoses() {
  try {
    const { poses, thresholds } = readPoses(await api.get('/api/poses'));
    showPoseNames(poses.length ? poses.map((pose) => pose.name) : PAPER_POSES);
    store.set('thresholds', thresholds);
  } catch (error) {
    if (error.status !== 0) showError('Load taught poses', error);
  }
}

async function teach(event) {
  event.preventDefault();
  const name = $('#teach-pose').value;
  const answer = await command(`Teach pose “${name}”`, 'POST', `/api/poses/${encodeURIComponent(name)}/teach`);
  if (answer) {
    showInfo(`Saved the current pose as “${name}”.`);
    loadPoses();
  }
}

async function calibrate() {
  $('#baseline-result').textContent = 'measuring the empty sorting area…';
  const answer = await command('Baseline calibration', 'POST', '/api/calibration/baseline');
  $('#baseline-result').textContent = answer ? `baseline ${fmt(readBaseline(answer), 1, 'mm')}` : 'not measured';
  if (answer) loadPoses();
}

export function mountTeachPanel() {
  showPoseNames(PAPER_POSES);
  $('#teach-form').addEventListener('submit', teach);
  $('#baseline-run').addEventListener('click', calibrate);
}
