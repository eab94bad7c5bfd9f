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

// armd prints the page's address with the token in the fragment (`/#token=<hex>`; a fragment
// never reaches the server or its logs). The page takes it from there at load, stores it as a
// typed one, and takes it out of the address bar, the history and any bookmark made later.
export function takeTokenFromAddress() {
  const fragment = new URLSearchParams(location.hash.slice(1));
  const token = fragment.get('token');
  if (token === null) return false;
  if (token) saveToken(token, isRemembered());
  history.replaceState(history.state, '', `${location.pathname}${location.search}`);
  return Boolean(token);
}
