// Statistics for the history's filters: counts per class, mean and spread of the heights,
// throughput, and a height histogram drawn with uPlot's bar paths.
import uPlot from 'uplot';
import { $, el, fmt } from './dom.js';
import * as api from './api-client.js';
import { readStats } from './contract.js';
import { currentFilters } from './history-filters.js';
import { showError } from './notices.js';

const HEIGHT_PX = 180;
let histogram = null;

function histogramData(stats, binMm) {
  return [stats.histogram.map((bin) => bin.from_mm + ((bin.to_mm ?? bin.from_mm + binMm) - bin.from_mm) / 2), stats.histogram.map((bin) => bin.count)];
}

function createHistogram(host, data, binMm) {
  const css = getComputedStyle(document.documentElement);
  const colour = (name) => css.getPropertyValue(name).trim();
  histogram = new uPlot({
    width: host.clientWidth || 400,
    height: HEIGHT_PX,
    legend: { show: false },
    cursor: { show: false },
    scales: { x: { time: false }, y: { range: (u, min, max) => [0, Math.max(1, max)] } },
    axes: [
      { label: `height (mm), bins of ${binMm} mm`, stroke: colour('--text-dim'), grid: { show: false } },
      { label: 'objects', stroke: colour('--text-dim'), grid: { stroke: colour('--grid') } },
    ],
    series: [{}, { label: 'objects', fill: colour('--accent'), stroke: colour('--accent'), paths: uPlot.paths.bars({ size: [0.9, 80] }), points: { show: false } }],
  }, data, host);
  new ResizeObserver(() => histogram.setSize({ width: host.clientWidth, height: HEIGHT_PX })).observe(host);
}

function showStats(stats, binMm) {
  const counts = Object.entries(stats.counts);
  $('#stats-counts').replaceChildren(...(counts.length ? counts : [['objects', 0]]).map(([name, value]) => el('div', { class: 'count' }, el('dt', { text: name }), el('dd', { text: String(value) }))));
  $('#stats-mean').textContent = `${fmt(stats.mean_mm, 1)} ± ${fmt(stats.stddev_mm, 1)} mm`;
  $('#stats-throughput').textContent = fmt(stats.throughput_per_min, 2, 'per min');
  const data = histogramData(stats, binMm);
  if (!histogram) createHistogram($('#stats-histogram'), data, binMm);
  else histogram.setData(data);
}

export async function loadStats() {
  const binMm = Number($('#stats-bin').value);
  try {
    showStats(readStats(await api.get('/api/objects/stats', { ...currentFilters(), bin_mm: binMm })), binMm);
  } catch (error) {
    if (error.status !== 0) showError('Load statistics', error);
  }
}

export function mountStatsPanel() {
  $('#stats-bin').addEventListener('change', () => {
    histogram?.destroy();
    histogram = null;
    loadStats();
  });
}
