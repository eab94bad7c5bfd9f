// The control lease: one operator at a time moves the arm. The id lives in sessionStorage, so a
// reload keeps control but another tab or browser does not inherit it.
import * as api from './api-client.js';
import * as store from './store.js';
import { showError } from './notices.js';
import { readLeaseGrant } from './contract.js';

const KEY = 'armd.lease';
let renewTimer = null;

function adopt(id, expiresInMs) {
  clearTimeout(renewTimer);
  api.setLeaseId(id);
  if (id) sessionStorage.setItem(KEY, id);
  else sessionStorage.removeItem(KEY);
  store.set('myLease', { id, expiresInMs });
  // Every leased request renews the lease; renewing at half its life keeps an idle operator's too.
  if (id && expiresInMs) renewTimer = setTimeout(renew, expiresInMs / 2);
}

async function renew() {
  try {
    const answer = readLeaseGrant(await api.post('/api/lease'));
    adopt(answer.lease_id, answer.expires_in_ms);
  } catch (error) {
    if (error.status !== 0) {
      adopt(null);
      showError('Control lease lost', error);
    } else {
      renewTimer = setTimeout(renew, 2000);
    }
  }
}

export async function takeLease() {
  try {
    const answer = readLeaseGrant(await api.post('/api/lease'));
    adopt(answer.lease_id, answer.expires_in_ms);
  } catch (error) {
    showError('Take control', error);
  }
}

export async function releaseLease() {
  try {
    await api.del('/api/lease');
  } catch (error) {
    showError('Release control', error);
  }
  adopt(null);
}

export function hasLease() {
  return Boolean(api.getLeaseId());
}

// A leased request refused for the lease means another operator holds it now.
export function noteLeaseRefusal(error) {
  if (error?.status === 409 && /lease/i.test(error.code ?? '') && hasLease()) adopt(null);
}

export function restoreLease() {
  const saved = sessionStorage.getItem(KEY);
  if (saved) adopt(saved, null);
  else store.set('myLease', { id: null });
  if (saved) renew();
}
