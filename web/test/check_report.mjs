// SPDX-License-Identifier: GPL-3.0-or-later
// Open a `tiltrotor report` HTML file in real headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core; no browser is downloaded) from file:// with #autoplay, and print what the page did as
// JSON: its own status block, the page errors and console errors, every request that was not file://,
// the replay time read twice 1.5 s apart, the plots drawn (id, series labels, each series' stroke, width, dash and range), the replay's note and the mission's leg timeline. Screenshots: OUT_DIR/page.png (full page) and
// OUT_DIR/scene.png (the WebGL canvas). Used by python/tests/test_report.py.
//   NODE_PATH=build/web/node_modules [HOVER=plot@0.6,...] node check_report.mjs REPORT.html OUT_DIR
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

// playwright-core is installed by `npm ci` in the build tree (a devDependency of web/package.json); an ES
// module ignores NODE_PATH, so resolve it from there explicitly.
const require = createRequire(join(process.env.NODE_PATH || resolve('node_modules'), '..', 'check_report.cjs'));
const { chromium } = require('playwright-core');
const [file, outDir] = process.argv.slice(2);
if (!outDir) { console.error('usage: node check_report.mjs REPORT.html OUT_DIR'); process.exit(2); }
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  // (playwright starts Chromium with a fresh, empty profile directory of its own)
});
const out = { pageErrors: [], consoleErrors: [], externalRequests: [] };
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  page.on('pageerror', (e) => out.pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') out.consoleErrors.push(m.text()); });
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) out.externalRequests.push(r.url()); });
  await page.goto(`${pathToFileURL(resolve(file)).href}#${process.env.REPORT_HASH || 'autoplay'}`);
  await page.waitForFunction(() => document.body.dataset.reportStatus !== 'loading', null, { timeout: 60000 }).catch(() => {});
  const status = () => page.evaluate(() => {
    const s = document.getElementById('report-status');
    return { status: document.body.dataset.reportStatus, ...s.dataset,
      errorList: [...document.querySelectorAll('#report-errors li')].map((li) => li.textContent),
      plotsInDom: document.querySelectorAll('.plot .uplot canvas').length };
  });
  out.firstAtMs = Date.now();  // before the first read and after the second: the replay (1×) cannot advance more
  out.first = await status();
  // Every plot drawn, by id, with the labels of its series (its legend) and, from the uPlot chart itself
  // (plots.js keeps it as the box's `uplot`), each series as drawn, in drawing order: label, stroke colour,
  // line width and dash, and the least and greatest value plotted.
  out.plotList = await page.evaluate(() => [...document.querySelectorAll('.plot[data-plot]')].map((p) => ({
    id: p.dataset.plot, labels: [...p.querySelectorAll('.u-legend .u-series .u-label')].map((l) => l.textContent),
    series: p.uplot.series.slice(1).map((s, k) => {
      const values = p.uplot.data[k + 1].filter((v) => v !== null && Number.isFinite(v));
      return { label: s.label, stroke: typeof s.stroke === 'function' ? s.stroke(p.uplot, k + 1) : s.stroke, width: s.width,
        dash: s.dash || null, min: Math.min(...values), max: Math.max(...values) };
    }) })));
  out.replayNote = await page.evaluate(() => [...document.querySelectorAll('#replay .note')].map((n) => n.textContent).join(' '));
  // The mission's leg timeline, if any: each leg's name, its left edge and width (CSS), its tooltip.
  out.timeline = await page.evaluate(() => [...document.querySelectorAll('.timeline .leg')].map((l) => ({
    leg: l.dataset.leg, left: l.style.left, width: l.style.width, title: l.title })));
  // The summary table's rows: [name, value] (a section heading alone).
  out.summaryRows = await page.evaluate(() => [...document.querySelectorAll('#summary table.metrics tr')].map(
    (tr) => [...tr.children].map((td) => td.textContent)));
  out.modes = await page.evaluate(() => [...document.querySelectorAll('.timeline .mode')].map((l) => ({
    mode: l.dataset.mode, left: l.style.left, width: l.style.width })));
  await page.waitForTimeout(1500);
  out.second = await status();
  out.secondAtMs = Date.now();
  out.title = await page.title();
  // The controls: pause, then scrub to the middle; hover the north position plot and read its legend. A short run may have
  // played to its end already on a loaded machine (the replay stops there, and Play would restart it), so
  // the button is pressed only while it plays; the status is read after two animation frames, when the
  // page has drawn the scrubbed time.
  const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  if ((await status()).replayPlaying === 'true') await page.click('#play');
  await frames();
  out.afterPause = await status();
  await page.locator('#scrub').fill('500');
  await frames();
  out.afterScrub = await status();
  const plot = page.locator('.plot[data-plot="north"] .u-over');
  const box = await plot.boundingBox();
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2);
  out.hoverLegend = await page.locator('.plot[data-plot="north"] .u-legend .u-value').allTextContents();
  // HOVER="plot@fraction,...": the legend values of more plots, hovered at that fraction of their width.
  out.hover = {};
  for (const spec of (process.env.HOVER || '').split(',').filter(Boolean)) {
    const [id, at] = spec.split('@');
    await page.locator(`.plot[data-plot="${id}"] .u-over`).scrollIntoViewIfNeeded();
    const b = await page.locator(`.plot[data-plot="${id}"] .u-over`).boundingBox();
    await page.mouse.move(b.x + b.width * +at, b.y + b.height / 2);
    out.hover[id] = await page.locator(`.plot[data-plot="${id}"] .u-legend .u-value`).allTextContents();
  }
  await page.mouse.move(0, 0);
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.locator('#scrub').fill('0');
  await page.click('#play');  // back to the start and playing, for the screenshot
  await page.screenshot({ path: join(outDir, 'page.png'), fullPage: true });
  await page.locator('#scene').screenshot({ path: join(outDir, 'scene.png') });
} finally {
  await browser.close();
}
console.log(JSON.stringify(out, null, 1));
