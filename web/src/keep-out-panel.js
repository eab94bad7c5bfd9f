// The keep-out zones: the list with each zone's corners and a button to remove it, a form to add
// one (or replace one of the same name), prefilled around the grip point on request, and the
// last refusal a zone caused. The 3D view draws the same zones from the store.
import { $, el, fmt } from './dom.js';
import * as api from './api-client.js';
import * as store from './store.js';
import { command } from './command.js';
import { readKeepOut } from './contract.js';
import { showError, showInfo } from './notices.js';
import { refreshControls } from './controls.js';

const AXES = ['x', 'y', 'z'];
// The box "around the grip point" offers: the gripper's size and a little more.
const AROUND_GRIP_MM = 30;

const corner = (point) => point.map((v) => fmt(v, 0)).join(', ');

function showKeepOut(keepOut) {
  if (!keepOut) return;
  const body = keepOut.body;
  $('#keepout-summary').textContent = `margin ${fmt(keepOut.margin_mm, 0, 'mm')} around the body (radii: upper arm ${fmt(body?.upper_arm, 0)}, forearm ${fmt(body?.forearm, 0)}, hand ${fmt(body?.hand, 0)} mm); ${keepOut.table ? 'the links are kept off the table' : 'the table is not checked'}`;
  const refused = store.get('keepOutRefusal');
  const rows = keepOut.zones.map((zone) => el('li', { dataset: { zone: zone.name }, class: refused?.zone === zone.name ? 'refused' : null },
    el('strong', { text: zone.name }), ` from (${corner(zone.min_mm)}) to (${corner(zone.max_mm)}) mm `,
    el('button', { type: 'button', class: 'small', dataset: { needs: 'lease' }, onclick: () => removeZone(zone.name), text: 'Remove', 'aria-label': `Remove zone ${zone.name}` })));
  $('#keepout-zones').replaceChildren(...(rows.length ? rows : [el('li', { class: 'muted', text: 'No zones: only the table is kept clear.' })]));
  refreshControls($('#keepout-panel'));
}

function showRefusal(refused) {
  $('#keepout-refusal').textContent = refused ? `Last refused: ${refused.message}` : '';
  showKeepOut(store.get('keepOut'));
}

export async function loadKeepOut() {
  try {
    store.set('keepOut', readKeepOut(await api.get('/api/keep-out')));
  } catch (error) {
    if (error.status !== 0) showError('Load the keep-out zones', error);
  }
}

async function removeZone(name) {
  const answer = await command(`Remove zone “${name}”`, 'DELETE', `/api/keep-out/zones/${encodeURIComponent(name)}`);
  if (!answer) return;
  store.set('keepOut', readKeepOut(answer, 'DELETE /api/keep-out/zones/{name}'));
  if (store.get('keepOutRefusal')?.zone === name) store.set('keepOutRefusal', null);
  showInfo(`Removed keep-out zone “${name}”.`);
}

function readCorner(prefix) {
  return AXES.map((axis) => Number($(`#keepout-${prefix}-${axis}`).value));
}

async function saveZone(event) {
  event.preventDefault();
  const name = $('#keepout-name').value.trim();
  const body = { min_mm: readCorner('min'), max_mm: readCorner('max') };
  const answer = await command(`Save zone “${name}”`, 'PUT', `/api/keep-out/zones/${encodeURIComponent(name)}`, body);
  if (!answer) return;
  store.set('keepOut', readKeepOut(answer, 'PUT /api/keep-out/zones/{name}'));
  showInfo(`Saved keep-out zone “${name}”: moves into it are refused from now on.`);
}

function aroundGrip() {
  const pose = store.get('pose');
  if (!pose) return showError('Box around the grip point', new Error("the grip point is not known: wake the arm first"));
  const centre = [pose.x_mm, pose.y_mm, pose.z_mm];
  AXES.forEach((axis, i) => {
    $(`#keepout-min-${axis}`).value = Math.round(centre[i] - AROUND_GRIP_MM);
    $(`#keepout-max-${axis}`).value = Math.round(centre[i] + AROUND_GRIP_MM);
  });
}

export function mountKeepOutPanel() {
  $('#keepout-form').addEventListener('submit', saveZone);
  $('#keepout-around-grip').addEventListener('click', aroundGrip);
  store.on('keepOut', showKeepOut);
  store.on('keepOutRefusal', showRefusal);
}
