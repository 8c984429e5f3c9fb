// Browser test of the report (issue 3): runs the real triflock binary on a scenario, opens each
// report.html from file:// in Debian's headless chromium (driven by playwright-core, never a
// downloaded browser) and checks what a person would see.
//
//   node report.test.mjs --triflock BIN --scenario FILE --work DIR [--large]
//
// Exit status: 0 all passed, 1 a check failed, 77 skipped (no /usr/bin/chromium).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { check, finish, launch, parseArgs, prepare } from './harness.mjs';
import { decodePng, pixelStats } from './png.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const args = parseArgs();
const triflock = args.triflock;
const scenario = resolve(args.scenario ?? join(here, 'scenario.yaml'));
const work = resolve(args.work ?? mkdtempSync('/tmp/triflock-browser-'));
const large = Boolean(args.large);
const XSS_NAME = '<img src=x onerror=alert(1)>';
const MAX_REPORT_BYTES = 25 * 1000 * 1000;

const chromium = await prepare(here, triflock);

// --- checks

function runTriflock(scenarioFile, outDir) {
  rmSync(outDir, { recursive: true, force: true });
  const started = Date.now();
  const run = spawnSync(triflock, ['run', scenarioFile, '-o', outDir], { encoding: 'utf8', timeout: 240_000 });
  // 0: mission accomplished, 1: the run finished but the mission failed; both write a report
  if (run.status !== 0 && run.status !== 1) {
    throw new Error(`triflock run ${scenarioFile} exited ${run.status ?? run.signal}:\n${run.stderr}`);
  }
  const report = join(outDir, 'report.html');
  if (!existsSync(report)) throw new Error(`triflock run wrote no ${report}`);
  return {
    report,
    metrics: JSON.parse(readFileSync(join(outDir, 'metrics.json'), 'utf8')),
    runSeconds: (Date.now() - started) / 1000,
  };
}

// the data block as the page will read it
function embeddedData(report) {
  const html = readFileSync(report, 'utf8');
  const open = '<script type="application/json" id="triflock-data">';
  const begin = html.indexOf(open);
  assert.ok(begin >= 0, 'report holds the data element');
  const text = html.slice(begin + open.length, html.indexOf('</script>', begin));
  assert.ok(!text.includes('<'), 'no raw < inside the data');
  return JSON.parse(text);
}

async function openReport(context, report) {
  const page = await context.newPage();
  const seen = { errors: [], consoleErrors: [], requests: [], dialogs: [] };
  const url = pathToFileURL(report).href;
  page.on('pageerror', (error) => seen.errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') seen.consoleErrors.push(message.text());
  });
  page.on('dialog', (dialog) => {
    seen.dialogs.push(dialog.message());
    dialog.dismiss().catch(() => {});
  });
  page.on('request', (request) => {
    if (request.url() !== url) seen.requests.push(request.url());
  });
  const started = Date.now();
  await page.goto(url, { waitUntil: 'load' });
  seen.gotoSeconds = (Date.now() - started) / 1000;
  await page.waitForFunction(
    () => window.__triflock !== undefined || document.getElementById('fatal')?.hidden === false,
    null,
    { timeout: 60_000 },
  );
  const fatal = await page.evaluate(() => (document.getElementById('fatal').hidden ? '' : document.getElementById('fatal').textContent));
  if (fatal) throw new Error(`the report shows an error: ${fatal}`);
  // one rendered frame at least
  await page.waitForFunction(() => window.__triflock.renderedFrames() > 0, null, { timeout: 30_000 });
  seen.openSeconds = (Date.now() - started) / 1000;
  return { page, seen };
}

function assertClean(seen) {
  assert.deepEqual(seen.errors, [], 'page errors');
  assert.deepEqual(seen.consoleErrors, [], 'console errors');
  assert.deepEqual(seen.requests, [], 'network requests besides the report file itself');
  assert.deepEqual(seen.dialogs, [], 'dialogs');
}

// --- main

mkdirSync(work, { recursive: true });
const browser = await launch(chromium, work);

try {
  if (large) await largeRun();
  else await fullRun();
} finally {
  await browser.close();
}

async function fullRun() {
  let run;
  await check('triflock run writes a report', () => {
    run = runTriflock(scenario, join(work, 'run'));
  });
  if (!run) return;
  const data = embeddedData(run.report);
  const { page, seen } = await openReport(browser, run.report);
  const hook = () => page.evaluate(() => ({ ...window.__triflock }));

  await check('the report opens without page errors or network requests', () => assertClean(seen));

  await check('every UAV is drawn: as many as metrics.json uav_count', async () => {
    const h = await hook();
    assert.equal(h.webgl, true, 'WebGL context');
    assert.equal(h.uavCount, run.metrics.uav_count);
    assert.equal(await page.evaluate(() => window.__triflock.drawnUavCount()), run.metrics.uav_count);
  });

  await check('moving the scrubber moves a UAV on screen', async () => {
    const before = await page.evaluate(() => [window.__triflock.frame, window.__triflock.screenPositionOf(0)]);
    assert.equal(before[0], 0);
    const box = await page.locator('#scrubber').boundingBox();
    await page.mouse.click(box.x + box.width * 0.8, box.y + box.height / 2);
    await page.waitForFunction(() => window.__triflock.frame > 0, null, { timeout: 5000 });
    const after = await page.evaluate(() => [window.__triflock.frame, window.__triflock.screenPositionOf(0),
      Number(document.getElementById('time-label').textContent.replace(/[^0-9.]/g, ''))]);
    assert.ok(after[0] > data.frames.count / 2, `frame ${after[0]} after clicking at 80% of the timeline`);
    const moved = Math.hypot(after[1].x - before[1].x, after[1].y - before[1].y);
    assert.ok(moved > 5, `UAV 0 moved ${moved.toFixed(1)} px on screen`);
    assert.ok(Math.abs(after[2] - data.frames.t[after[0]]) < 0.01, 'time label follows the scrubber');
  });

  await check("the charts hold the run's samples", async () => {
    const counts = await page.evaluate(() => window.__triflock.chartSampleCounts());
    const frames = data.frames.count;
    assert.ok(frames > 1, 'more than one frame');
    for (const key of ['x', 'y', 'z', 'separation', 'messages']) assert.equal(counts[key], frames, `${key} chart samples`);
    const defined = (list) => list.filter((v) => v !== null).length;
    assert.deepEqual(counts.separation_series.slice(0, 2),
      [defined(data.series.min_separation_m), defined(data.series.formation_error_m)]);
    assert.deepEqual(counts.messages_series, [defined(data.series.messages_per_s)]);
    // the Fig. 4 UAVs: the leader and two followers, every frame
    const uavs = await page.evaluate(() => window.__triflock.chartUavs());
    assert.equal(uavs[0], 0);
    assert.equal(uavs.length, Math.min(3, run.metrics.uav_count));
    for (const n of counts.x_series) assert.equal(n, frames);
  });

  await check('the metrics and events panels show the run', async () => {
    const rows = await page.locator('#metrics tr').count();
    assert.ok(rows >= 10, `${rows} metric rows`);
    const events = await page.evaluate(() => window.__triflock.eventCount());
    assert.equal(events, data.events.length);
  });

  await check('picking a UAV lights its sensor cones and follows it in the charts', async () => {
    await page.selectOption('#pick', String(run.metrics.uav_count - 1));
    const h = await hook();
    assert.equal(h.selected, run.metrics.uav_count - 1);
    const uavs = await page.evaluate(() => window.__triflock.chartUavs());
    assert.ok(uavs.includes(run.metrics.uav_count - 1));
    const info = await page.locator('#uav-info').innerText();
    assert.match(info, /mode/);
  });

  await check('a screenshot of the 3D view is not blank', async () => {
    const shot = join(work, 'report.png');
    await page.screenshot({ path: join(work, 'report-page.png') });
    await page.locator('#viewport').screenshot({ path: shot });
    const stats = pixelStats(decodePng(readFileSync(shot)));
    assert.ok(stats.distinctColors > 50, `${stats.distinctColors} distinct colours`);
    assert.ok(stats.offBackground > 0.01, `${(stats.offBackground * 100).toFixed(2)}% of pixels drawn`);
  });

  await check('playing advances the timeline', async () => {
    await page.evaluate(() => document.getElementById('scrubber').value = '0');
    await page.locator('#scrubber').dispatchEvent('input');
    await page.click('#play');
    await page.waitForFunction(() => window.__triflock.frame > 0, null, { timeout: 5000 });
    await page.click('#play');
    assert.equal((await hook()).playing, false);
  });

  await check('nothing went wrong while using it', () => assertClean(seen));
  await page.close();

  // a scenario name that is markup is shown as text
  let xss;
  await check('a run whose scenario name is markup writes a report', () => {
    const text = readFileSync(scenario, 'utf8');
    assert.match(text, /^name:.*$/m, 'the test scenario has a name line');
    const file = join(work, 'xss.yaml');
    writeFileSync(file, text.replace(/^name:.*$/m, `name: '${XSS_NAME}'`));
    xss = runTriflock(file, join(work, 'xss'));
  });
  if (!xss) return;
  await check('the scenario name is shown as text, never as markup', async () => {
    assert.equal(embeddedData(xss.report).name, XSS_NAME);
    const { page: p, seen: s } = await openReport(browser, xss.report);
    await p.waitForTimeout(200);
    const shown = await p.evaluate(() => ({
      hook: window.__triflock.name,
      heading: document.getElementById('run-name').textContent,
      title: document.title,
      images: document.querySelectorAll('img').length,
      markup: document.getElementById('run-name').children.length,
    }));
    assert.equal(shown.hook, XSS_NAME);
    assert.equal(shown.heading, XSS_NAME);
    assert.ok(shown.title.includes(XSS_NAME));
    assert.equal(shown.images, 0, 'no <img> element');
    assert.equal(shown.markup, 0, 'the heading holds text only');
    assertClean(s);
    await p.close();
  });

  // planning memory: a goal sealed in a box; the leader's map remembers the faces it saw
  let sealed;
  await check('a run whose leader proved its goal unreachable writes a report', () => {
    sealed = runTriflock(join(here, '..', '..', 'scenarios', 'sealed-goal.yaml'), join(work, 'sealed'));
    assert.deepEqual(sealed.metrics.unreachable, [0]);
  });
  if (!sealed) return;
  await check('picking a UAV with a planning map draws the cells it remembers, and says it is unreachable', async () => {
    const memory = embeddedData(sealed.report).memory;
    assert.equal(memory.length, 1, 'one UAV has a map');
    assert.equal(memory[0].uav, 0);
    assert.ok(memory[0].count >= 8, `${memory[0].count} remembered cells: the box has six faces`);
    const { page: p, seen: s } = await openReport(browser, sealed.report);
    assert.equal(await p.evaluate(() => window.__triflock.rememberedCellsDrawn()), 0, 'nothing before a pick');
    await p.selectOption('#pick', '0');
    assert.equal(await p.evaluate(() => window.__triflock.rememberedCellsDrawn()), memory[0].count);
    const info = await p.locator('#uav-info').innerText();
    assert.match(info, new RegExp(`remembers\\s+${memory[0].held} occupied cells`));
    assert.match(info, /unreachable/);
    const metrics = await p.locator('#metrics').innerText();
    assert.match(metrics, /unreachable/);
    assertClean(s);
    await p.close();
  });
}

async function largeRun() {
  let run;
  await check('triflock run writes a report for 1,000 UAVs', () => {
    run = runTriflock(scenario, join(work, 'large'));
    console.log(`# run took ${run.runSeconds.toFixed(1)} s`);
  });
  if (!run) return;
  await check('the 1,000-UAV report stays under 25 MB', () => {
    const bytes = statSync(run.report).size;
    console.log(`# report.html: ${(bytes / 1e6).toFixed(2)} MB`);
    assert.ok(bytes < MAX_REPORT_BYTES, `${bytes} bytes`);
  });
  await check('it opens with every UAV drawn and no errors', async () => {
    const { page, seen } = await openReport(browser, run.report);
    const marks = await page.evaluate(() => Object.fromEntries(
      performance.getEntriesByType('mark').map((m) => [m.name.replace('triflock:', ''), Math.round(m.startTime)])));
    console.log(`# opened in ${seen.openSeconds.toFixed(1)} s here (goto ${seen.gotoSeconds.toFixed(1)} s); page times in ms since navigation: ${JSON.stringify(marks)}`);
    assert.equal(await page.evaluate(() => window.__triflock.drawnUavCount()), run.metrics.uav_count);
    const box = await page.locator('#scrubber').boundingBox();
    await page.mouse.click(box.x + box.width * 0.5, box.y + box.height / 2);
    await page.waitForFunction(() => window.__triflock.frame > 0, null, { timeout: 5000 });
    assertClean(seen);
    await page.close();
  });
}

finish();
