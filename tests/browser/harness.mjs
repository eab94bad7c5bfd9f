// Starts a real `armd serve --sim` (or `armd serve --device` beside a real armsim) on a free port
// with its own database, and Debian's Chromium through playwright-core, for the page's browser
// tests. Nothing here is mocked.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { copyFile, mkdtemp, mkdir, readFile, rm } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ApiContract } from './api-contract.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const repoRoot = resolve(here, '..', '..');
// playwright-core is a dev dependency of the page, installed by `npm ci` in web/.
const requireFromWeb = createRequire(join(repoRoot, 'web', 'package.json'));
const { chromium } = requireFromWeb('playwright-core');

const STARTUP_DEADLINE_MS = 30000;
const PAGE_DEADLINE_MS = 120000;

function required(name, fallback) {
  const value = process.env[name] ?? fallback;
  if (!value) throw new Error(`${name} is not set: run the browser tests through ctest (label browser), which passes it`);
  return value;
}

// A file of this checkout, by its path from the repository's root.
export const repoPath = (relative) => join(repoRoot, relative);

export const config = {
  armd: () => required('ARMD_BIN'),
  webRoot: () => required('ARMD_WEB_ROOT', join(repoRoot, 'web', 'dist')),
  artifacts: () => required('ARMD_ARTIFACTS', join(repoRoot, 'build', 'default', 'artifacts', 'browser')),
  // Real time by default: a mode 2 job of five objects takes ~20 s, and at --time-factor 10 or more
  // the simulated grasp fails ("still on the sorting area after 2 picks") on a loaded machine.
  timeFactor: () => Number(process.env.ARMD_TIME_FACTOR ?? 1),
};

function freePort() {
  return new Promise((resolvePort, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolvePort(port));
    });
  });
}

// Polls `check` until it returns anything but null, undefined or false (0 is an answer).
export async function until(what, check, deadlineMs = 15000, everyMs = 100) {
  const deadline = Date.now() + deadlineMs;
  let last;
  while (Date.now() < deadline) {
    try {
      last = await check();
      if (last !== null && last !== undefined && last !== false) return last;
    } catch (error) {
      last = error;
    }
    await new Promise((r) => setTimeout(r, everyMs));
  }
  throw new Error(`timed out after ${deadlineMs} ms waiting for ${what}${last instanceof Error ? `: ${last.message}` : ''}`);
}

// docs/server.md: the start that creates the token prints it once, as `api token: <64 hex>` or as
// the page's address `page: http://<listen>/#token=<64 hex>`, and stores it in `<db>.token`; the
// printed line must agree with the file.
const TOKEN_LINE = /^(?:api token: |page: \S+#token=)([0-9a-f]{64})$/m;

// The one place that knows how armd hands out its API token: ARMD_TOKEN if the caller knows it,
// else the line armd prints on the start that creates it, checked against the file it stores.
async function readApiToken(server) {
  if (process.env.ARMD_TOKEN) return process.env.ARMD_TOKEN;
  const printed = server.output().match(TOKEN_LINE);
  if (!printed) return null;
  const stored = (await readFile(`${server.db}.token`, 'utf8')).trim();
  if (stored !== printed[1]) throw new Error(`armd printed a token that differs from ${server.db}.token`);
  return stored;
}

// A program of ours in its own directory, its output collected and its exit awaitable.
function startProgram(program, args, dir, stdin = 'ignore') {
  const child = spawn(program, args, { cwd: dir, stdio: [stdin, 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (chunk) => { output += chunk; });
  child.stderr.on('data', (chunk) => { output += chunk; });
  const exited = new Promise((r) => child.once('exit', (code, signal) => r({ code, signal })));
  return { child, dir, exited, output: () => output };
}

async function stopProgram(running) {
  if (!running) return;
  if (running.child.exitCode === null) {
    running.child.kill('SIGTERM');
    await running.exited;
  }
  await rm(running.dir, { recursive: true, force: true });
}

// A simulated board as its own program, the way a real one is its own device: `armsim` behind a
// pty whose path is `link`. `args` choose the board (e.g. --bootloader HEX --firmware ELF). Its
// stdin stays open: armsim takes control requests there.
export async function startArmsim(args = []) {
  const dir = await mkdtemp(join(tmpdir(), 'armd-armsim-'));
  const link = join(dir, 'arm');
  const sim = { ...startProgram(required('ARMSIM_BIN'), ['--link', link, ...args], dir, 'pipe'), link };
  await until('armsim to be ready', () => {
    if (sim.child.exitCode !== null) throw new Error(`armsim exited with ${sim.child.exitCode}:\n${sim.output()}`);
    return sim.output().includes('"event":"ready"');
  }, STARTUP_DEADLINE_MS, 100);
  return sim;
}

export const stopArmsim = stopProgram;

// `tls`: { cert, key } serves HTTPS only; Node then trusts the certificate through
// NODE_EXTRA_CA_CERTS, which ctest sets (it is read once, when Node starts). `device`: a port to
// drive instead of armd's own simulator. `args`: more of `armd serve`'s flags (e.g. a unit).
export async function startArmd({ tls, device, args: more = [] } = {}) {
  const dir = await mkdtemp(join(tmpdir(), 'armd-browser-'));
  const port = await freePort();
  const db = join(dir, 'armd.db');
  // Teaching and the baseline calibration save into --config: the tests get their own copy so
  // they never write into the repository's config.
  const armConfig = join(dir, 'al5d.json');
  await copyFile(join(repoRoot, 'config', 'al5d.json'), armConfig);
  const board = device ? ['--device', device] : ['--sim', '--time-factor', String(config.timeFactor())];
  const args = ['serve', ...board, '--listen', `127.0.0.1:${port}`, '--db', db, '--config', armConfig,
    '--web-root', config.webRoot()];
  if (tls) args.push('--tls-cert', tls.cert, '--tls-key', tls.key);
  args.push(...more);
  const server = { ...startProgram(config.armd(), args, dir), db, port, url: `${tls ? 'https' : 'http'}://127.0.0.1:${port}`, token: null };
  const { child } = server;
  await until('armd to answer /api/openapi.json', async () => {
    if (child.exitCode !== null) throw new Error(`armd exited with ${child.exitCode}:\n${server.output()}`);
    const response = await fetch(`${server.url}/api/openapi.json`);
    return response.ok;
  }, STARTUP_DEADLINE_MS, 200);
  server.token = await until('the API token', () => readApiToken(server), 5000);
  server.contract = await ApiContract.load(server.url);
  return server;
}

export const stopArmd = stopProgram;

// A REST call as a script would make it: token, optional lease, the server's own Origin.
export async function api(server, method, path, { body, lease } = {}) {
  const headers = { 'X-Api-Key': server.token, Origin: server.url, Accept: 'application/json' };
  if (lease) headers['X-Lease-Id'] = lease;
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  const response = await fetch(`${server.url}${path}`, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const text = await response.text();
  let json = null;
  try { json = JSON.parse(text); } catch { json = null; }
  return { status: response.status, json, text };
}

export function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.ARMD_CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-dev-shm-usage', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

// A fresh browser context (its own storage, like a second operator's browser) with the page
// open at `path`, the token already entered unless `token` is null, every console error and page
// error recorded, and everything it receives checked against the server's document.
// Chromium does not read NODE_EXTRA_CA_CERTS: a page of a server with a test certificate is
// opened with `ignoreHTTPSErrors`.
export async function openPage(browser, server, { viewport = { width: 1440, height: 1000 }, token = server.token, path = '/', ignoreHTTPSErrors = false } = {}) {
  const context = await browser.newContext({ viewport, acceptDownloads: true, ignoreHTTPSErrors });
  // On a host shared with compilers Chromium has been seen to take 35 s to load and start the
  // page; Playwright's 30 s default then fails a test that is not wrong.
  context.setDefaultTimeout(PAGE_DEADLINE_MS);
  if (token) await context.addInitScript((value) => { if (!sessionStorage.getItem('armd.token')) sessionStorage.setItem('armd.token', value); }, token);
  const page = await context.newPage();
  const problems = [];
  page.on('console', (message) => { if (message.type() === 'error') problems.push(message.text()); });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  server.contract.watch(page);
  await page.goto(`${server.url}${path}`);
  return { context, page, problems };
}

// How many fields the page found missing or of the wrong kind (web/src/contract.js).
export function pageContractViolations(page) {
  return page.evaluate(() => window.armdContract?.violations ?? 0);
}

export async function screenshot(page, name) {
  await mkdir(config.artifacts(), { recursive: true });
  await page.screenshot({ path: join(config.artifacts(), `${name}.png`), fullPage: true });
}
