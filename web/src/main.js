// Wires the panels to the live state and starts talking to the server.
import './styles.css';
import * as store from './store.js';
import { watchControls, refreshControls } from './controls.js';
import { restoreLease } from './lease.js';
import { takeTokenFromAddress } from './token-store.js';
import { connectStream } from './ws-stream.js';
import { startLiveState } from './live-state.js';
import { mountEstop } from './estop.js';
import { mountConnectionPanel } from './connection-panel.js';
import { mountJogPanel } from './jog-panel.js';
import { mountWakeArm } from './wake-arm.js';
import { mountCartesianPanel } from './cartesian-panel.js';
import { mountIrChart } from './ir-chart.js';
import { mountArmView, loadArmModel } from './arm-view.js';
import { mountSortControls, loadModes } from './sort-controls.js';
import { mountEventLog } from './event-log.js';
import { mountHistoryTable, loadHistory } from './history-table.js';
import { mountStatsPanel } from './stats-panel.js';
import { mountTeachPanel, loadPoses } from './teach-panel.js';
import { mountFirmwarePanel, loadFirmware } from './firmware-panel.js';
import { mountCalibrationPanel, loadCalibration } from './calibration-panel.js';
import { mountSensorPanel, loadSensorCalibration } from './sensor-panel.js';
import { mountKeepOutPanel, loadKeepOut } from './keep-out-panel.js';
import { mountAnalysisPanel } from './analysis-panel.js';
import { mountProgramPanel, loadPrograms } from './program-panel.js';

function loadReferenceData() {
  loadArmModel();
  loadModes();
  loadPoses();
  loadHistory();
  loadFirmware();
  loadCalibration();
  loadSensorCalibration();
  loadKeepOut();
  loadPrograms();
}

// When the server comes back (or the token is corrected) the model, poses and history may have
// been missed, so they are fetched again.
function reloadWhenBack() {
  let wasReachable = true;
  let wasRefused = false;
  store.on('server', (server) => {
    if (server.reachable && !wasReachable) loadReferenceData();
    wasReachable = server.reachable;
  });
  store.on('auth', (auth) => {
    if (!auth.refused && wasRefused) loadReferenceData();
    wasRefused = auth.refused;
  });
}

function start() {
  takeTokenFromAddress();
  store.set('server', { reachable: true });
  store.set('auth', { refused: false });
  mountEstop();
  mountConnectionPanel();
  mountJogPanel();
  mountWakeArm();
  mountCartesianPanel();
  mountIrChart();
  mountArmView();
  mountSortControls();
  mountEventLog();
  mountStatsPanel();
  mountTeachPanel();
  mountCalibrationPanel();
  mountSensorPanel();
  mountKeepOutPanel();
  mountAnalysisPanel();
  mountProgramPanel();
  mountFirmwarePanel();
  mountHistoryTable();
  watchControls();
  restoreLease();
  refreshControls();
  connectStream();
  startLiveState();
  loadArmModel();
  loadModes();
  loadPoses();
  loadFirmware();
  loadCalibration();
  loadSensorCalibration();
  loadKeepOut();
  loadPrograms();
  reloadWhenBack();
}

start();
