// Sends one operator command and reports its failure in the notice area, so every panel handles
// errors the same way. Resolves to the answer ({} for an empty one), or null when the command failed.
import * as api from './api-client.js';
import { noteLeaseRefusal } from './lease.js';
import { showError } from './notices.js';
import * as store from './store.js';

// A move refused for a keep-out zone: the 3D view and the zones panel mark the zone it named.
function noteRefusal(error) {
  if (error?.refused) store.set('keepOutRefusal', { ...error.refused, message: error.message });
}

export async function command(label, method, path, body) {
  try {
    return (await api.request(method, path, { body })) ?? {};
  } catch (error) {
    noteLeaseRefusal(error);
    noteRefusal(error);
    showError(label, error);
    return null;
  }
}

// As command(), but the caller also wants the error to show it beside the control that caused it.
export async function commandWithReason(label, method, path, body) {
  try {
    return { answer: (await api.request(method, path, { body })) ?? {}, error: null };
  } catch (error) {
    noteLeaseRefusal(error);
    noteRefusal(error);
    showError(label, error);
    return { answer: null, error };
  }
}
