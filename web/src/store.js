// One place for the live state every panel reads: the latest status, the arm model, the link to
// the server. Panels subscribe to a key and re-render when it changes.

const values = new Map();
const listeners = new Map();

export function get(key) {
  return values.get(key);
}

export function set(key, value) {
  values.set(key, value);
  for (const listener of listeners.get(key) ?? []) listener(value);
}

export function update(key, patch) {
  set(key, { ...(values.get(key) ?? {}), ...patch });
}

export function on(key, listener) {
  if (!listeners.has(key)) listeners.set(key, new Set());
  listeners.get(key).add(listener);
  if (values.has(key)) listener(values.get(key));
  return () => listeners.get(key).delete(listener);
}
