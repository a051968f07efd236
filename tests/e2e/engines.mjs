// The three browser engines behind one small interface, for the tests that
// run on each (engines.test.mjs): Chromium (Debian's, by playwright-core),
// Firefox ESR (WebDriver BiDi, by puppeteer-core) and WebKitGTK's
// MiniBrowser (classic W3C WebDriver: WebKitWebDriver, spoken to here over
// plain HTTP). A page offers evaluate(fn, arg) (fn may be async; what it returns
// must be JSON), waitFor(fn, arg, what), screenshot(file) and close();
// open(path, size, base) opens base + path (the suite's server by default).
// Firefox and WebKit draw into an Xvfb display started here (Mesa's
// llvmpipe behind WebGL2, no GPU).
import { spawn } from 'node:child_process';
import { existsSync, writeFileSync } from 'node:fs';
import { request } from 'node:http';
import { launch as launchChromium, url } from './helpers.mjs';

export const ENGINES = ['chromium', 'firefox', 'webkit'];

const FIREFOX = '/usr/bin/firefox-esr';
const WEBKIT_DRIVER = '/usr/bin/WebKitWebDriver';
const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/** Polls `check()` until it gives something truthy; fails after `limitMs` naming `what`. */
async function poll(check, what, limitMs) {
  const start = Date.now();
  let last;
  for (;;) {
    last = await check();
    if (last) return last;
    if (Date.now() - start > limitMs) throw new Error(`${what}: not after ${Math.round(limitMs / 1000)} s`);
    await new Promise((r) => setTimeout(r, 200));
  }
}

let xvfb = null;
/** An X display for the engines that need one: one Xvfb for the whole run. */
async function display() {
  if (xvfb) return xvfb.name;
  for (let n = 90; n < 120; n++) {
    if (existsSync(`/tmp/.X11-unix/X${n}`) || existsSync(`/tmp/.X${n}-lock`)) continue;
    const proc = spawn('Xvfb', [`:${n}`, '-screen', '0', '1600x1200x24', '-nolisten', 'tcp'], { stdio: 'ignore' });
    const ok = await poll(() => existsSync(`/tmp/.X11-unix/X${n}`) || proc.exitCode !== null, `Xvfb :${n}`, 20000);
    if (ok && proc.exitCode === null) {
      xvfb = { name: `:${n}`, proc };
      process.on('exit', () => proc.kill());
      return xvfb.name;
    }
  }
  throw new Error('no X display could be started (Xvfb)');
}

export function stopDisplay() {
  xvfb?.proc.kill();
  xvfb = null;
}

/** Wraps `fn` for an engine whose evaluate takes source: called with `arg`, awaited. */
const call = (fn) => `(${fn})`;

/** A playwright or puppeteer page (the two agree on these calls), opened at `address`. */
async function driven(page, address) {
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(address);
  return {
    errors,
    evaluate: (fn, arg) => page.evaluate(fn, arg),
    waitFor: (fn, arg, what, limitMs = 240000) => poll(() => page.evaluate(fn, arg).catch(() => false), what, limitMs),
    screenshot: (file) => page.screenshot({ path: file }),
    close: () => page.close(),
  };
}

async function chromium() {
  const browser = await launchChromium();
  return {
    version: `Chromium ${browser.version()}`,
    open: async (path, size, base = url) => driven(await browser.newPage({ viewport: size }), base + path),
    close: () => browser.close(),
  };
}

/**
 * The page's viewport. puppeteer sends a screen-orientation override beside
 * it, which Firefox ESR 140's WebDriver BiDi does not know (ESR 153's does):
 * there, the viewport alone.
 */
async function firefoxViewport(page, size) {
  try {
    await page.setViewport(size);
  } catch (e) {
    if (!/unknown command|unsupported operation/.test(String(e?.message))) throw e;
    await page.mainFrame().browsingContext.setViewport({
      viewport: { width: size.width, height: size.height },
      devicePixelRatio: size.deviceScaleFactor ?? null,
    });
  }
}

async function firefox() {
  const puppeteer = (await import('puppeteer-core')).default;
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: true,
    env: { ...process.env, DISPLAY: await display() },
    // Firefox refuses software GL for WebGL unless told otherwise.
    extraPrefsFirefox: { 'webgl.force-enabled': true },
  });
  return {
    version: `Firefox ${(await browser.version()).replace(/^firefox\//, '')}`,
    async open(path, size, base = url) {
      const page = await browser.newPage();
      await firefoxViewport(page, size);
      return driven(page, base + path);
    },
    close: () => browser.close(),
  };
}

/** Thrown where an engine stops answering: its process is stuck, not the page's test. */
export class EngineHung extends Error {}

/**
 * One WebDriver command as JSON over plain HTTP, with no time limit but
 * `limitMs`: past it the engine counts as stuck (EngineHung). fetch is not
 * used because its own headers timeout (300 s) would end a long script
 * call with nothing but "fetch failed".
 */
function wdRequest(base, method, path, body, limitMs) {
  return new Promise((resolve, reject) => {
    const data = body === undefined ? undefined : JSON.stringify(body);
    const req = request(base + path, { method, headers: { 'content-type': 'application/json', ...(data ? { 'content-length': Buffer.byteLength(data) } : {}) } }, (res) => {
      let text = '';
      res.setEncoding('utf8');
      res.on('data', (c) => { text += c; });
      res.on('end', () => {
        let j;
        try { j = JSON.parse(text); } catch { return reject(new Error(`WebDriver ${method} ${path}: HTTP ${res.statusCode}, not JSON: ${text.slice(0, 200)}`)); }
        if (res.statusCode >= 400) return reject(new Error(`WebDriver ${method} ${path}: ${j.value?.message || JSON.stringify(j.value)}`));
        resolve(j.value);
      });
    });
    req.setTimeout(limitMs, () => req.destroy(new EngineHung(`WebKit did not answer ${method} ${path.replace(/^\/session\/[^/]+/, '')} in ${Math.round(limitMs / 1000)} s: its web process is stuck`)));
    req.on('error', reject);
    req.end(data);
  });
}

/** The longest one script call may take in WebKit (RAINPANE_WEBKIT_SCRIPT_MS to try the harness); a check's own waits are shorter. */
const SCRIPT_MS = Number(process.env.RAINPANE_WEBKIT_SCRIPT_MS) || 240000;

async function webkit() {
  const port = 4400 + Math.floor(Math.random() * 500);
  // A process group of its own, so that a stuck MiniBrowser and its web
  // process go with the driver.
  const driver = spawn(WEBKIT_DRIVER, [`--port=${port}`], { detached: true, stdio: process.env.RAINPANE_WEBKIT_LOG ? 'inherit' : 'ignore', env: { ...process.env, DISPLAY: await display() } });
  const kill = () => { try { process.kill(-driver.pid, 'SIGKILL'); } catch { /* gone already */ } };
  process.on('exit', kill);
  const base = `http://127.0.0.1:${port}`;
  const wd = (method, path, body, limitMs = 60000) => wdRequest(base, method, path, body, limitMs);
  await poll(() => wd('GET', '/status', undefined, 5000).then(() => true, () => false), 'WebKitWebDriver', 20000);
  const s = await wd('POST', '/session', {
    capabilities: { alwaysMatch: { 'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] } } },
  }, 120000);
  const sid = s.sessionId;
  await wd('POST', `/session/${sid}/timeouts`, { script: SCRIPT_MS, pageLoad: 120000 });
  const evaluate = async (fn, arg) => {
    const script = `const done = arguments[arguments.length - 1];
      Promise.resolve().then(() => ${call(fn)}(arguments[0]))
        .then((v) => done({ ok: v === undefined ? null : v }), (e) => done({ err: String((e && e.message) || e) }));`;
    const r = await wd('POST', `/session/${sid}/execute/async`, { script, args: [arg ?? null] }, SCRIPT_MS + 30000);
    if (r && 'err' in r) throw new Error(r.err);
    return r?.ok;
  };
  return {
    version: `WebKitGTK ${s.capabilities.browserVersion} (MiniBrowser)`,
    async open(path, size, base = url) {
      await wd('POST', `/session/${sid}/window/rect`, { width: size.width, height: size.height }).catch((e) => { if (e instanceof EngineHung) throw e; });
      await wd('POST', `/session/${sid}/url`, { url: base + path }, 150000);
      return {
        errors: [],
        evaluate,
        waitFor: (fn, arg, what, limitMs = 240000) => poll(() => evaluate(fn, arg).catch((e) => { if (e instanceof EngineHung) throw e; return false; }), what, limitMs),
        screenshot: async (file) => writeFileSync(file, Buffer.from(await wd('GET', `/session/${sid}/screenshot`), 'base64')),
        close: () => wd('POST', `/session/${sid}/url`, { url: 'about:blank' }),
      };
    },
    async close() {
      await wd('DELETE', `/session/${sid}`, undefined, 20000).catch(() => {});
      kill();
      process.off('exit', kill);
    },
  };
}

/** Starts `name` (one of ENGINES); throws naming what is missing. */
export async function launchEngine(name) {
  const need = { firefox: [FIREFOX], webkit: [WEBKIT_DRIVER, MINIBROWSER] }[name] || [];
  for (const p of need) if (!existsSync(p)) throw new Error(`${name}: ${p} is missing (cargo xtask test installs it: firefox-esr, webkit2gtk-driver, xvfb)`);
  return { chromium, firefox, webkit }[name]();
}
