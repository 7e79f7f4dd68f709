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

/** Starts teleop-view with args (plus --port 0); resolves with {proc, url, stderr()} once it serves. */
export function startViewer(exe, args) {
  return new Promise((resolve, reject) => {
    const proc = spawn(exe, [...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    started.add(proc);
    let out = '', err = '';
    const timer = setTimeout(() => reject(new Error(`teleop-view did not start: ${out}${err}`)), 30000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/page at (http:\/\/[^\s]+)/);
      if (m) {
        clearTimeout(timer);
        resolve({ proc, url: m[1], stdout: () => out, stderr: () => err });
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

export async function waitFor(page, predicate, arg, timeoutMs = 30000) {
  await page.waitForFunction(predicate, { timeout: timeoutMs, polling: 50 }, arg);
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
