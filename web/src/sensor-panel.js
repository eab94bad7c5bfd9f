// Calibrating the IR sensor with the arm as the gauge: one button starts the sweep, each point
// arrives on the `sensor_sweep` topic and is plotted at once against the typical curve, and the
// fitted curve and every point's error through it are drawn when the fit is saved. Then, if the
// operator has one, a gauge block of known height is measured as a sort would measure it.
import uPlot from 'uplot';
import { $, fmt } from './dom.js';
import * as api from './api-client.js';
import { command } from './command.js';
import { refreshControls } from './controls.js';
import { onTopic } from './ws-stream.js';
import { readGaugeCheck, readSensorCalibration, readSweep } from './contract.js';
import { loadPoses } from './teach-panel.js';
import { showError, showInfo } from './notices.js';

const HEIGHT = 240;
let curves = { typical: [], curve: [] };
let curveChart = null;
let errorChart = null;

// uPlot wants one x array for every series: the union of the curves' and the points' distances.
function curveData(points) {
  const xs = [...new Set([...curves.typical, ...curves.curve, ...points].map((p) => p.distance_mm))].sort((a, b) => a - b);
  const at = (list) => {
    const byX = new Map(list.map((p) => [p.distance_mm, p.volts]));
    return xs.map((x) => byX.get(x) ?? null);
  };
  return [xs, at(curves.typical), at(curves.curve), at(points)];
}

function chartOptions(host, yLabel, series) {
  const css = getComputedStyle(document.documentElement);
  const colour = (name) => css.getPropertyValue(name).trim();
  return {
    width: host.clientWidth || 400,
    height: HEIGHT,
    legend: { show: true },
    cursor: { drag: { x: false, y: false } },
    scales: { x: { time: false } },
    axes: [
      { label: 'distance (mm)', stroke: colour('--text-dim'), grid: { stroke: colour('--grid') } },
      { label: yLabel, stroke: colour('--text-dim'), grid: { stroke: colour('--grid') } },
    ],
    series: [{ value: (u, v) => fmt(v, 1, 'mm') }, ...series(colour)],
  };
}

function createCharts() {
  const curveHost = $('#sweep-chart');
  curveChart = new uPlot(chartOptions(curveHost, 'volts', (colour) => [
    { label: 'typical (datasheet)', stroke: colour('--text-dim'), dash: [6, 4], width: 1.5, spanGaps: true, points: { show: false } },
    { label: 'in effect', stroke: colour('--ok'), width: 2, spanGaps: true, points: { show: false } },
    { label: 'measured', stroke: colour('--accent'), width: 0, paths: () => null, points: { show: true, size: 7 } },
  ]), curveData([]), curveHost);
  const errorHost = $('#sweep-errors');
  errorChart = new uPlot(chartOptions(errorHost, 'error (mm)', (colour) => [
    { label: 'error through the fit', stroke: colour('--warn'), width: 0, paths: () => null, points: { show: true, size: 7 } },
  ]), [[], []], errorHost);
  for (const [host, chart] of [[curveHost, curveChart], [errorHost, errorChart]]) {
    new ResizeObserver(() => chart.setSize({ width: host.clientWidth, height: HEIGHT })).observe(host);
  }
}

function sweepWords(sweep) {
  if (sweep.state === 'sweeping') return `sweeping: ${sweep.points.length} of ${sweep.total || '…'} heights read`;
  if (sweep.state === 'failed') return `failed: ${sweep.error?.message ?? 'no reason given'}`;
  if (sweep.state === 'succeeded' && sweep.record) {
    const r = sweep.record;
    const fold = r.fold_mm === null ? 'the fold lies below the lowest height' : `the fold at ${fmt(r.fold_mm, 0)} mm`;
    return `fitted: gain ${fmt(r.gain, 3)}, offset ${fmt(r.offset_v, 3)} V; error ${fmt(r.rms_error_mm, 2)} mm rms, ` +
      `${fmt(r.max_error_mm, 2)} mm at most; ${fold}; ${fmt(r.arm_time_s, 1)} s of arm time; ` +
      `baseline now ${fmt(sweep.baseline_mm, 1)} mm`;
  }
  return '';
}

function showErrors(record) {
  // Only the far branch's: a near-branch point read through the far branch says nothing.
  const points = (record?.points ?? []).filter((p) => p.fitted && p.error_mm !== null);
  errorChart.setData([points.map((p) => p.distance_mm), points.map((p) => p.error_mm)]);
}

function showSweep(sweep) {
  const progress = $('#sweep-progress');
  progress.hidden = sweep.state !== 'sweeping';
  progress.max = sweep.total || 1;
  progress.value = sweep.points.length;
  $('#sweep-state').textContent = sweepWords(sweep);
  $('#sweep-state').dataset.state = sweep.state;
  $('#sweep-start').dataset.idle = String(sweep.state === 'sweeping');
  curveChart.setData(curveData(sweep.record ? sweep.record.points : sweep.points));
  if (sweep.record) showErrors(sweep.record);
  refreshControls();
}

function showCalibration(calibration) {
  curves = { typical: calibration.typical, curve: calibration.curve };
  $('#sensor-summary').textContent = calibration.gain === null
    ? 'never swept: the datasheet\'s typical curve is in effect'
    : `sweep ${calibration.version} in effect: gain ${fmt(calibration.gain, 3)}, offset ${fmt(calibration.offset_v, 3)} V`;
  const last = calibration.history.at(-1) ?? null;
  const check = calibration.checks.at(-1);
  if (check) showCheck(check);
  if (calibration.sweep && calibration.sweep.state !== 'idle') showSweep(calibration.sweep);
  else {
    curveChart.setData(curveData(last ? last.points : []));
    showErrors(last);
  }
}

export async function loadSensorCalibration() {
  try {
    showCalibration(readSensorCalibration(await api.get('/api/calibration/sensor')));
  } catch (error) {
    if (error.status !== 0) showError('Load the sensor calibration', error);
  }
}

function showCheck(check) {
  const sign = check.error_mm >= 0 ? '+' : '−';
  const verdict = check.within_tolerance ? 'within 2 mm' : 'more than 2 mm off: is the block on the middle of the area? Sweep the sensor again';
  $('#gauge-result').textContent = `${fmt(check.height_mm, 1)} mm block measured ${fmt(check.measured_mm, 1)} mm (${sign}${fmt(Math.abs(check.error_mm), 1)} mm): ${verdict}`;
}

async function checkGauge() {
  const height = Number($('#gauge-height').value);
  const answer = await command('Measure the gauge block', 'POST', '/api/calibration/sensor/check', { height_mm: height });
  if (answer) showCheck(readGaugeCheck(answer));
}

async function startSweep() {
  const answer = await command('Sweep the sensor', 'POST', '/api/calibration/sensor/sweep');
  if (answer) showSweep(readSweep(answer, 'POST /api/calibration/sensor/sweep'));
}

export function mountSensorPanel() {
  createCharts();
  $('#sweep-start').addEventListener('click', startSweep);
  $('#gauge-check').addEventListener('click', checkGauge);
  onTopic('sensor_sweep', (data) => {
    const sweep = readSweep(data);
    showSweep(sweep);
    if (sweep.state === 'succeeded') {
      showInfo(`Sensor calibrated: ${sweepWords(sweep)}.`);
      loadSensorCalibration();
      loadPoses();
    }
  });
}
