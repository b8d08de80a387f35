// Shared by the browser test and the screenshot script: run the CLI, serve a run with
// `swarm-inspect view --port 0`, and drive Debian's Chromium through playwright-core (never a
// downloaded browser).

import { spawn, execFileSync } from 'node:child_process';
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.SI_CHROMIUM ?? '/usr/bin/chromium';

export function runCli(cli, args) {
  return execFileSync(cli, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

// Starts `swarm-inspect view DIR --port 0` and resolves with { url, process, stop() }.
export function startView(cli, runDir, viewerDir) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, ['view', runDir, '--port', '0'], {
      env: { ...process.env, SWARM_INSPECT_VIEWER_DIR: viewerDir },
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error(`view did not print a URL in 10 s: ${out} ${err}`)), 10000);
    child.stderr.on('data', (d) => (err += d));
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: m[0],
          output: out,
          stop: () =>
            new Promise((done) => {
              child.once('exit', (code, signal) => done({ code, signal }));
              child.kill('SIGTERM');
            }),
        });
      }
    });
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`view exited with ${code}: ${out} ${err}`));
    });
  });
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--headless', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
  });
}

// Opens `url` and waits until the viewer is ready or shows an error. Collects console errors.
export async function openViewer(browser, url, viewport = { width: 1280, height: 720 }) {
  const page = await browser.newPage({ viewport });
  const consoleErrors = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') consoleErrors.push(msg.text());
  });
  page.on('pageerror', (e) => consoleErrors.push(`pageerror: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.__viewer && (window.__viewer.ready || window.__viewer.error), null, {
    timeout: 30000,
  });
  return { page, consoleErrors };
}

// Moves the time slider the way a user does (value + input event).
export async function setSlider(page, frame) {
  await page.$eval(
    '#slider',
    (el, f) => {
      el.value = String(f);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    },
    frame,
  );
}
