// The paper's analysis, live: each joint's holding torque at the present pose against its servo's
// rating and the largest payload the pose can hold (the paper's torque table, asked of the server
// as the arm moves); the supply's draw now, measured by the simulator or estimated from the servos
// moving, and the planned peak of the latest move, against the budget; and the switch for the
// workspace envelope in the 3D view (the paper's workspace figure).
import { $, el, fmt } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { JOINT_LABELS, readStatics } from './contract.js';
import { showError } from './notices.js';

// The arm moves in ramps; one question per this long is enough to follow it.
const STATICS_EVERY_MS = 300;
let staticsTimer = null;
let asking = false;

function knownAngles() {
  const joints = store.get('joints');
  if (!joints || joints.some((joint) => joint.angle_deg === null)) return null;
  return joints.map((joint) => joint.angle_deg);
}

function showStatics(statics) {
  const rows = statics.joints.map((joint) => el('tr', { dataset: { joint: joint.name }, class: joint.within_rating ? null : 'over' },
    el('th', { scope: 'row', text: JOINT_LABELS[joint.name] ?? joint.name }),
    el('td', { class: 'num', text: fmt(Math.abs(joint.torque_kgcm), 2) }),
    el('td', { class: 'num', text: fmt(joint.rated_kgcm, 1) }),
    el('td', {}, el('meter', { min: 0, max: 1, low: 0.7, high: 0.9, optimum: 0, value: Math.min(joint.ratio, 1), 'aria-label': `${joint.name} torque of rating` })),
    el('td', { class: 'num', text: `${fmt(joint.ratio * 100, 0)} %` })));
  $('#analysis-torques').replaceChildren(...rows);
  $('#analysis-payload').textContent = statics.max_payload_g === null
    ? `No payload can be held here: ${statics.overloaded ?? 'a joint is over its rating'}`
    : `Largest payload here: ${fmt(statics.max_payload_g, 0, 'g')}${statics.limiting_joint ? ` (the ${JOINT_LABELS[statics.limiting_joint]?.toLowerCase() ?? statics.limiting_joint} limits it)` : ''}`;
}

async function askStatics() {
  const angles = knownAngles();
  if (!angles || asking) return;
  asking = true;
  try {
    showStatics(readStatics(await api.post('/api/arm/statics', { angles_deg: angles.slice(0, 5), payload_g: 0 })));
  } catch (error) {
    if (error.status !== 0) showError('Torques at the present pose', error);
  } finally {
    asking = false;
  }
}

function scheduleStatics() {
  if (staticsTimer) return;
  staticsTimer = setTimeout(() => {
    staticsTimer = null;
    askStatics();
  }, STATICS_EVERY_MS);
}

function showSupply(supply) {
  if (!supply) return;
  const now = supply.measured_ma ?? supply.moving_ma;
  const meter = $('#supply-now');
  meter.max = supply.budget_ma;
  meter.high = supply.budget_ma * 0.9;
  meter.value = Math.min(now, supply.budget_ma);
  const source = supply.measured_ma === null ? 'estimated from the servos moving' : `measured by the simulator (the planner's figure: ${fmt(supply.moving_ma, 0, 'mA')})`;
  $('#supply-text').textContent = `now ${fmt(now, 0, 'mA')} of ${fmt(supply.budget_ma, 0, 'mA')}, ${source}`;
  $('#supply-planned').textContent = supply.planned_peak_ma === null
    ? 'no move planned yet'
    : `latest move planned to peak at ${fmt(supply.planned_peak_ma, 0, 'mA')} (${fmt(supply.planned_peak_ma / supply.budget_ma * 100, 0)} % of the budget)`;
}

// The typed pose's move, planned by the server from where the arm is now.
function showNextMove(next) {
  const line = $('#supply-next');
  if (!next) {
    line.textContent = 'type a pose in Move to pose to see its move planned';
    return;
  }
  const { check } = next;
  if (check.failure) {
    line.textContent = `the typed pose cannot be moved to: ${check.failure.message} (${check.failure.code})`;
    return;
  }
  if (!check.steps[0]?.exact) {
    line.textContent = 'the typed pose: reachable, but the servos are limp, so its first move goes at once, unplanned';
    return;
  }
  line.textContent = `the typed pose: a ${fmt(check.duration_s, 2, 's')} move planned to peak at ${fmt(check.peak_ma, 0, 'mA')} (${fmt(check.peak_ma / check.budget_ma * 100, 0)} % of the budget)`;
}

export function mountAnalysisPanel() {
  store.on('nextMove', showNextMove);
  showNextMove(null);
  store.on('joints', scheduleStatics);
  store.on('supply', showSupply);
  const toggle = $('#workspace-show');
  store.set('showWorkspace', toggle.checked);
  toggle.addEventListener('change', () => store.set('showWorkspace', toggle.checked));
}
