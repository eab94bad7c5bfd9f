// The API token lives in sessionStorage by default (gone when the tab closes) or in localStorage
// when the operator asks the browser to remember it on this computer.
const KEY = 'armd.token';

export function loadToken() {
  return sessionStorage.getItem(KEY) ?? localStorage.getItem(KEY) ?? '';
}

export function saveToken(token, remember) {
  sessionStorage.removeItem(KEY);
  localStorage.removeItem(KEY);
  if (!token) return;
  (remember ? localStorage : sessionStorage).setItem(KEY, token);
}

export function isRemembered() {
  return localStorage.getItem(KEY) !== null;
}
