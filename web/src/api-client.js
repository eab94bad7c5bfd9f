// The REST client of docs/rest.md: the token goes in X-Api-Key, the control lease in X-Lease-Id,
// and every failure becomes an ApiError carrying the server's {"error": {code, message, field?, step?}}.
import * as store from './store.js';
import { loadToken } from './token-store.js';
import { readErrorBody } from './contract.js';

export class ApiError extends Error {
  // `refused`: what a keep_out refusal names, {zone, link}; null otherwise. `step`: the program
  // step a run was refused for.
  constructor(status, code, message, field = null, refused = null, step = null) {
    super(message);
    this.status = status;
    this.code = code;
    this.field = field;
    this.refused = refused;
    this.step = step;
  }
}

let leaseId = null;

export function setLeaseId(id) {
  leaseId = id;
}

export function getLeaseId() {
  return leaseId;
}

export function queryString(params) {
  const search = new URLSearchParams();
  for (const [key, value] of Object.entries(params ?? {})) {
    if (value !== '' && value !== null && value !== undefined) search.set(key, String(value));
  }
  const text = search.toString();
  return text ? `?${text}` : '';
}

function headers(body) {
  const result = { Accept: 'application/json, text/csv' };
  const token = loadToken();
  if (token) result['X-Api-Key'] = token;
  if (leaseId) result['X-Lease-Id'] = leaseId;
  if (body !== undefined) result['Content-Type'] = 'application/json';
  return result;
}

async function errorFrom(response, where) {
  let parsed;
  try {
    parsed = await response.json();
  } catch {
    // A proxy or a crash may answer without the JSON error body; the status line still says why.
    return new ApiError(response.status, `http_${response.status}`, response.statusText || `HTTP ${response.status}`);
  }
  const error = readErrorBody(parsed, where);
  const refused = error.zone ? { zone: error.zone, link: error.link } : null;
  return new ApiError(response.status, error.code ?? `http_${response.status}`, error.message ?? `HTTP ${response.status}`, error.field, refused, error.step);
}

async function send(method, path, { body, query } = {}) {
  let response;
  try {
    response = await fetch(`${path}${queryString(query)}`, {
      method,
      headers: headers(body),
      body: body === undefined ? undefined : JSON.stringify(body),
    });
  } catch {
    store.update('server', { reachable: false });
    throw new ApiError(0, 'unreachable', 'the server cannot be reached');
  }
  store.update('server', { reachable: true });
  if (response.status === 401) store.update('auth', { refused: true });
  if (!response.ok) throw await errorFrom(response, `${method} ${path} ${response.status}`);
  if (response.status !== 401) store.update('auth', { refused: false });
  return response;
}

export async function request(method, path, options) {
  const response = await send(method, path, options);
  if (response.status === 204) return null;
  const type = response.headers.get('Content-Type') ?? '';
  return type.includes('json') ? response.json() : response.text();
}

export async function download(path, query) {
  const response = await send('GET', path, { query });
  return response.blob();
}

export const get = (path, query) => request('GET', path, { query });
export const post = (path, body = {}) => request('POST', path, { body });
export const del = (path) => request('DELETE', path);
