// The live IR distance: a uPlot chart of the last 30 s of readings, with the empty-area
// baseline and the short/tall threshold drawn across it, and the latest distance in large type.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { $, fmt } from './dom.js';
import * as store from './store.js';
import { onTopic, isLive } from './ws-stream.js';

const WINDOW_S = 30;
// Redrawing at most this often keeps a 20–50 Hz stream cheap on a shared CPU.
const REDRAW_EVERY_MS = 100;

const times = [];
const distances = [];
let chart = null;
let redrawPending = false;

function thresholdSeries(value) {
  return times.map(() => value ?? null);
}

function chartData() {
  const thresholds = store.get('thresholds') ?? {};
  return [times, distances, thresholdSeries(thresholds.baseline_mm), thresholdSeries(thresholds.tall_below_mm)];
}

function redraw() {
  redrawPending = false;
  const now = Date.now() / 1000;
  while (times.length && times[0] < now - WINDOW_S) {
    times.shift();
    distances.shift();
  }
  chart.setData(chartData(), false);
  chart.setScale('x', { min: now - WINDOW_S, max: now });
}

function scheduleRedraw() {
  if (redrawPending) return;
  redrawPending = true;
  setTimeout(redraw, REDRAW_EVERY_MS);
}

function classify(distance, thresholds) {
  if (distance === null || thresholds.baseline_mm === null) return '';
  if (thresholds.tall_below_mm !== null && distance < thresholds.tall_below_mm) return 'tall object';
  return distance < thresholds.baseline_mm - 5 ? 'short object' : 'empty area';
}

// What a reading outside the sensor's measuring range means, by the server's `range`.
const RANGE_WORDS = {
  near_ambiguous: 'closer than ~10 cm: the reading is ambiguous',
  beyond_far: "beyond the sensor's far end: nothing within ~80 cm",
  above_peak: "stronger than the sensor's peak: closer than ~6 cm",
};

function showReading(ir) {
  if (!ir) return;
  const thresholds = store.get('thresholds') ?? {};
  $('#ir-distance').textContent = fmt(ir.distance_mm, 1);
  $('#ir-detail').textContent = `${fmt(ir.volts, 3, 'V')} · ADC ${ir.raw ?? '—'}`;
  $('#ir-class').textContent = classify(ir.distance_mm, thresholds);
  $('#ir-ambiguous').hidden = !ir.ambiguous;
  $('#ir-ambiguous').textContent = RANGE_WORDS[ir.range] ?? RANGE_WORDS.near_ambiguous;
}

function addSample(ir) {
  if (ir?.distance_mm === null || ir?.distance_mm === undefined) return;
  times.push(Date.now() / 1000);
  distances.push(ir.distance_mm);
  scheduleRedraw();
}

function showThresholds(thresholds) {
  $('#ir-baseline').textContent = fmt(thresholds.baseline_mm, 1, 'mm');
  $('#ir-threshold').textContent = fmt(thresholds.tall_below_mm, 1, 'mm');
  if (chart) scheduleRedraw();
}

function createChart(host) {
  const css = getComputedStyle(document.documentElement);
  const colour = (name) => css.getPropertyValue(name).trim();
  const options = {
    width: host.clientWidth || 400,
    height: 220,
    legend: { show: true },
    cursor: { drag: { x: false, y: false } },
    scales: { x: { time: true }, y: { range: [0, 400] } },
    axes: [
      { stroke: colour('--text-dim'), grid: { stroke: colour('--grid') } },
      { label: 'distance (mm)', stroke: colour('--text-dim'), grid: { stroke: colour('--grid') } },
    ],
    series: [
      {},
      { label: 'distance', stroke: colour('--accent'), width: 2, points: { show: false }, value: (u, v) => fmt(v, 1, 'mm') },
      { label: 'empty baseline', stroke: colour('--ok'), dash: [6, 4], width: 1.5, points: { show: false }, value: (u, v) => fmt(v, 1, 'mm') },
      { label: 'short / tall', stroke: colour('--warn'), dash: [2, 4], width: 1.5, points: { show: false }, value: (u, v) => fmt(v, 1, 'mm') },
    ],
  };
  chart = new uPlot(options, chartData(), host);
  new ResizeObserver(() => chart.setSize({ width: host.clientWidth, height: 220 })).observe(host);
}

export function mountIrChart() {
  createChart($('#ir-chart'));
  onTopic('ir', addSample);
  store.on('ir', showReading);
  // While the stream is down the status poll's reading is all there is; chart it rather than nothing.
  store.on('ir', (ir) => {
    if (!isLive()) addSample(ir);
  });
  store.on('thresholds', showThresholds);
}
