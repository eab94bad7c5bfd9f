// The store's filters as the operator sets them in the history form, turned into the query that
// the table, the statistics and the CSV download all share.
import { $ } from './dom.js';

const FIELDS = {
  class: '#filter-class',
  mode: '#filter-mode',
  job: '#filter-job',
  min_height_mm: '#filter-min-height',
  max_height_mm: '#filter-max-height',
  outcome: '#filter-outcome',
  order: '#filter-order',
};

// datetime-local values are the operator's local time; the server gets ISO 8601 in UTC.
function isoTime(selector) {
  const value = $(selector).value;
  return value ? new Date(value).toISOString() : '';
}

export function currentFilters() {
  const filters = { from: isoTime('#filter-from'), to: isoTime('#filter-to') };
  for (const [name, selector] of Object.entries(FIELDS)) filters[name] = $(selector).value.trim();
  return filters;
}

export function onFiltersChanged(listener) {
  const form = $('#history-form');
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    listener();
  });
  form.addEventListener('reset', () => setTimeout(listener));
}
