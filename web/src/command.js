// Sends one operator command and reports its failure in the notice area, so every panel handles
// errors the same way. Resolves to the answer ({} for an empty one), or null when the command failed.
import * as api from './api-client.js';
import { noteLeaseRefusal } from './lease.js';
import { showError } from './notices.js';

export async function command(label, method, path, body) {
  try {
    return (await api.request(method, path, { body })) ?? {};
  } catch (error) {
    noteLeaseRefusal(error);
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
    showError(label, error);
    return { answer: null, error };
  }
}
