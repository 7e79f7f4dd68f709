// Shared by the viewer's browser tests: start teleop-view, start headless Chromium (Debian's
// /usr/bin/chromium through puppeteer-core; nothing is downloaded), read the page's state.
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
// puppeteer-core comes from the page's own node_modules (npm ci of tools/teleop_view/web).
const require = createRequire(join(here, '..', '..', 'tools', 'teleop_view', 'web', 'package.json'));
const puppeteer = require('puppeteer-core');

export const CHROMIUM = process.env.TELEOP_CHROMIUM || '/usr/bin/chromium';
export const SKIP = 77;

export function skipUnlessChromium() {
  if (!existsSync(CHROMIUM)) {
    console.error(`SKIP: no ${CHROMIUM} (Debian package chromium, deploy/install_deps.sh)`);
    process.exit(SKIP);
  }
}

// Every viewer this process started, stopped when it exits however it exits (a failed check too).
const started = new Set();
process.on('exit', () => { for (const proc of started) if (proc.exitCode === null) proc.kill('SIGKILL'); });
// The viewers' output, for the report of a waitFor that timed out.
const viewers = [];

/** Starts teleop-view with args (plus --port 0 unless they name a port); resolves with
 *  {proc, url, stderr()} once it serves. */
export function startViewer(exe, args) {
  return new Promise((resolve, reject) => {
    const proc = spawn(exe, args.includes('--port') ? args : [...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    started.add(proc);
    let out = '', err = '';
    const timer = setTimeout(() => reject(new Error(`teleop-view did not start: ${out}${err}`)), 30000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/page at (http:\/\/[^\s]+)/);
      if (m) {
        clearTimeout(timer);
        const viewer = { proc, url: m[1], stdout: () => out, stderr: () => err };
        viewers.push(viewer);
        resolve(viewer);
      }
    });
    proc.stderr.on('data', (d) => { err += d; });
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error(`teleop-view exited ${code}: ${out}${err}`)); });
  });
}

export async function stopViewer(viewer) {
  if (viewer.proc.exitCode !== null) return viewer.proc.exitCode;
  viewer.proc.removeAllListeners('exit');  // the start-up's 'exited early' handler
  const exited = new Promise((r) => viewer.proc.once('exit', (code) => r(code)));
  viewer.proc.kill('SIGINT');
  return exited;
}

export function launchBrowser({ width = 1280, height = 800 } = {}) {
  return puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    // WebGL on the CPU (no GPU here): SwiftShader.
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', `--window-size=${width},${height}`],
    defaultViewport: { width, height },
    // The test decides when the browser closes (live_pages.mjs reads a last state on SIGTERM).
    handleSIGTERM: false,
  });
}

/** Opens url; records console errors, page errors and failed requests in the returned list. */
export async function openPage(browser, url) {
  // A browser still starting (slow, niced) can refuse a new page ("Requesting main frame too
  // early"): try again a few times.
  let page = null;
  for (let attempt = 1; !page; ++attempt) {
    try {
      page = await browser.newPage();
    } catch (e) {
      if (attempt >= 5) throw e;
      await new Promise((r) => setTimeout(r, 500 * attempt));
    }
  }
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} ${r.failure() && r.failure().errorText}`));
  await page.goto(url, { waitUntil: 'load' });
  return { page, errors };
}

export const state = (page) => page.evaluate(() => window.teleopView.state());

/** The page is up: ready, with its first frame received (runs in the page, for waitFor). */
export const pageUp = () => window.teleopView.ready && window.teleopView.state().framesReceived > 0;

/** openPage, then waits until the page is up (PAGE_UP_MS at the most); resolves with {page, errors}. */
export async function openPageUp(browser, url) {
  const opened = await openPage(browser, url);
  await waitFor(opened.page, pageUp, undefined, PAGE_UP_MS);
  return opened;
}

/** Starts teleop-view paused on a recording (startViewer, plus args) and opens its page up;
 *  resolves with {viewer, page, errors}. */
export async function openReplay(browser, exe, recording, args = []) {
  const viewer = await startViewer(exe, ['--replay', recording, '--paused', ...args]);
  return { viewer, ...(await openPageUp(browser, viewer.url)) };
}

/** A recording's clock as the viewer's replay has it: t = 0 at the first master or slave joint
 *  state. seconds(row): a row's t; lastAt(rows, t): the newest row at or before t (null before any). */
export function recordingClock(master, slave) {
  const startNs = [master[0], slave[0]].map((r) => BigInt(r.t_ns)).reduce((a, b) => (a < b ? a : b));
  const seconds = (r) => Number(BigInt(r.t_ns) - startNs) * 1e-9;
  const lastAt = (rows, t) => {
    const limit = startNs + BigInt(Math.trunc(t * 1e9));
    let found = null;
    for (const r of rows) if (BigInt(r.t_ns) <= limit && (!found || BigInt(r.t_ns) >= BigInt(found.t_ns))) found = r;
    return found;
  };
  return { seconds, lastAt };
}

/** A promise that fails outside any check (a page that never comes up) ends the test with exit 1. */
export function exitOnUnhandledRejection() {
  process.on('unhandledRejection', (e) => { console.error(`FAIL: ${e.stack || e}`); process.exit(1); });
}

/** What the page shows of itself, for a failure report: its state, its banner and connection
 *  text, and how long each of its requests took (a page slow to start says where the time went). */
export async function pageReport(page) {
  const read = page.evaluate(() => {
    const text = (id) => (document.getElementById(id) ? document.getElementById(id).textContent : null);
    return {
      ms_since_navigation: Math.round(performance.now()),
      ready: window.teleopView ? window.teleopView.ready : 'no window.teleopView',
      state: window.teleopView ? window.teleopView.state() : null,
      connection: text('connection'),
      banner: text('problems'),
      requests: performance.getEntriesByType('resource').map((r) => `${r.name} start ${Math.round(r.startTime)} ms, ` +
        `took ${Math.round(r.duration)} ms`),
    };
  });
  const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error('the page did not answer in 5 s')), 5000));
  return Promise.race([read, timeout]).catch((e) => ({ unreadable: String(e) }));
}

/** Waits until predicate(arg) is true in the page. On a timeout, prints what the page and every
 *  viewer this process started say (pageReport, the viewers' stderr and stdout tails), then throws;
 *  quiet: throws without the report (a caller that tries again). */
export async function waitFor(page, predicate, arg, timeoutMs = 30000, { quiet = false } = {}) {
  const started = Date.now();
  try {
    await page.waitForFunction(predicate, { timeout: timeoutMs, polling: 50 }, arg);
  } catch (e) {
    if (quiet) throw e;
    const report = await pageReport(page);
    console.error(`waitFor timed out after ${Date.now() - started} ms waiting for ${predicate}` +
      (arg === undefined ? '' : ` (${JSON.stringify(arg)})`) + `\npage: ${JSON.stringify(report, null, 1)}`);
    for (const v of viewers) {
      console.error(`teleop-view ${v.url} (exit code ${v.proc.exitCode}) stderr tail:\n${v.stderr().slice(-3000)}` +
        `\nstdout tail:\n${v.stdout().slice(-1000)}`);
    }
    throw e;
  }
}

/** Canvas pixels, downsampled to w x h RGB, after two rendered frames. */
export async function canvasPixels(page, w = 96, h = 60) {
  return page.evaluate(async (w, h) => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const source = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    const g = c.getContext('2d');
    g.drawImage(source, 0, 0, w, h);
    return Array.from(g.getImageData(0, 0, w, h).data);
  }, w, h);
}

/** Minimal RFC 4180 reader: [{column: text}] of a recording's CSV. */
export function readCsv(path) {
  const text = readFileSync(path, 'utf8');
  const records = [];
  let field = '', fields = [], quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; ++i; } else if (c === '"') quoted = false; else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { fields.push(field); field = ''; } else if (c === '\n') { fields.push(field); records.push(fields); fields = []; field = ''; } else field += c;
  }
  if (field || fields.length) { fields.push(field); records.push(fields); }
  const [header, ...rows] = records;
  return rows.map((r) => Object.fromEntries(header.map((name, i) => [name, r[i]])));
}

export function check(condition, message, failures) {
  if (condition) {
    console.log(`ok: ${message}`);
  } else {
    console.error(`FAIL: ${message}`);
    failures.push(message);
  }
}

/** Ends a test script: exit 1 naming how many checks failed, else 0. */
export function exitWithChecks(failures) {
  if (failures.length) {
    console.error(`${failures.length} check(s) failed`);
    process.exit(1);
  }
  console.log('all checks passed');
}

// A page's first start: Chromium's first page, three.js set up and every shader compiled on the
// CPU (SwiftShader). On two cores with a heavy test next to it that took over 30 s; live_pages.mjs
// gives it 120 s too. A timeout prints the page's state and timing and the viewer's stderr.
export const PAGE_UP_MS = 120000;

// A control message sent while the page's socket is down is lost (the page connects again by itself;
// the viewer closes a client whose browser, starved of CPU, answers no ping within
// --client-timeout-s): the action is done again every 3 s until the page shows its effect.
export async function until(page, action, predicate, arg) {
  const deadline = Date.now() + PAGE_UP_MS;
  for (;;) {
    await action();
    const left = deadline - Date.now();
    try {
      await waitFor(page, predicate, arg, Math.max(1, Math.min(3000, left)), { quiet: left > 3000 });
      return;
    } catch (e) {
      if (Date.now() >= deadline) throw e;
    }
  }
}

/** Seeks the replay to t [s]; resolves with the page's state once it shows t. */
export async function seekTo(page, t) {
  await until(page, () => page.evaluate((t) => window.teleopView.seek(t), t),
    (t) => { const s = window.teleopView.state(); return s.t !== null && Math.abs(s.t - t) < 1e-9; }, t);
  return state(page);
}
