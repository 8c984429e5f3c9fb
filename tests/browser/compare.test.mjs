// Browser test of compare.html (docs/compare.md): runs the real triflock binary (`worlds`, then
// `compare` over two tiny worlds and the given algorithms), opens compare.html from file:// in
// Debian's headless chromium (driven by playwright-core, never a downloaded browser) and checks
// what a person would see: one chart a metric with every algorithm drawn, and links that lead
// to the runs' reports.
//
//   node compare.test.mjs --triflock BIN --work DIR [--algorithms a,b]   (default: all four)
//
// Exit status: 0 all passed, 1 a check failed, 77 skipped (no /usr/bin/chromium).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { check, finish, launch, parseArgs, prepare } from './harness.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const args = parseArgs();
const triflock = args.triflock;
const work = resolve(args.work ?? mkdtempSync('/tmp/triflock-browser-compare-'));
const algorithms = String(args.algorithms ?? 'epbha,reynolds,olfati-saber,vasarhelyi').split(',');
const METRICS = ['success', 'contacts', 'time_to_goal_s', 'order', 'safety', 'union', 'fitness', 'messages'];

const chromium = await prepare(here, triflock);

function triflockRun(argv) {
  const run = spawnSync(triflock, argv, { encoding: 'utf8', timeout: 240_000 });
  return run;
}

mkdirSync(work, { recursive: true });
const worlds = join(work, 'worlds');
const out = join(work, 'compare');
const page = join(out, 'compare.html');
let runs = 0;
await check('triflock compare writes compare.html', () => {
  rmSync(worlds, { recursive: true, force: true });
  rmSync(out, { recursive: true, force: true });
  const w = triflockRun(['worlds', '--count', '2', '--seed', '2', '--uavs', '3', '-o', worlds]);
  assert.equal(w.status, 0, `triflock worlds: ${w.stderr}`);
  const c = triflockRun(['compare', worlds, '--algorithms', algorithms.join(','), '--seeds', '1..2', '-j', '2', '-o', out]);
  // 0: every run succeeded, 1: some did not; both write the page
  assert.ok(c.status === 0 || c.status === 1, `triflock compare exited ${c.status ?? c.signal}:\n${c.stderr}`);
  assert.ok(existsSync(page), `no ${page}`);
  runs = readFileSync(join(out, 'compare.csv'), 'utf8').trim().split('\n').length - 1;
  assert.equal(runs, 2 * algorithms.length * 2);
});

const browser = await launch(chromium, work);

try {
  if (existsSync(page)) await checkPage();
} finally {
  await browser.close();
}

async function checkPage() {
  const tab = await browser.newPage();
  const url = pathToFileURL(page).href;
  const seen = { errors: [], consoleErrors: [], requests: [] };
  tab.on('pageerror', (error) => seen.errors.push(error.message));
  tab.on('console', (message) => {
    if (message.type() === 'error') seen.consoleErrors.push(message.text());
  });
  tab.on('request', (request) => {
    if (request.url() !== url) seen.requests.push(request.url());
  });
  await tab.goto(url, { waitUntil: 'load' });
  await tab.waitForFunction(() => window.__triflockCompare?.ready === true, null, { timeout: 30_000 });

  await check('the page opens without errors or network requests', () => {
    assert.deepEqual(seen.errors, [], 'page errors');
    assert.deepEqual(seen.consoleErrors, [], 'console errors');
    assert.deepEqual(seen.requests, [], 'network requests besides the page itself');
  });

  await check('one chart a metric, each drawing every algorithm side by side', async () => {
    const charts = await tab.evaluate(() => [...document.querySelectorAll('svg.chart')].map((svg) => ({
      metric: svg.dataset.metric,
      width: svg.getBoundingClientRect().width,
      columns: [...svg.querySelectorAll('g.algorithm')].map((g) => ({
        algorithm: g.dataset.algorithm,
        marks: g.querySelectorAll('circle.run, rect.bar').length,
        left: g.getBoundingClientRect().left,
        drawn: [...g.querySelectorAll('circle.run, rect.bar')].filter((m) => {
          const box = m.getBoundingClientRect();
          return box.width > 0 && box.height > 0;
        }).length,
      })),
    })));
    assert.deepEqual(charts.map((c) => c.metric), METRICS);
    for (const chart of charts) {
      assert.ok(chart.width > 100, `${chart.metric}: ${chart.width} px wide`);
      assert.deepEqual(chart.columns.map((c) => c.algorithm), algorithms, `${chart.metric}: the algorithms in order`);
      for (const c of chart.columns) {
        assert.ok(c.marks > 0, `${chart.metric}/${c.algorithm}: nothing drawn`);
        assert.equal(c.drawn, c.marks, `${chart.metric}/${c.algorithm}: every mark on screen`);
        // a dot a run where every run has a value (success: one bar)
        if (chart.metric === 'success') assert.equal(c.marks, 1);
        if (['order', 'safety', 'union', 'fitness', 'messages'].includes(chart.metric)) assert.equal(c.marks, runs / algorithms.length);
      }
      const lefts = chart.columns.map((c) => c.left);
      assert.deepEqual([...lefts].sort((a, b) => a - b), lefts, `${chart.metric}: columns left to right`);
    }
  });

  await check('the tables show a row an algorithm and a row a run', async () => {
    const counts = await tab.evaluate(() => ({
      summary: document.querySelectorAll('#summary tr[data-algorithm]').length,
      runs: document.querySelectorAll('#runs tr[data-algorithm]').length,
      failed: document.querySelectorAll('#runs tr.failed').length,
    }));
    assert.equal(counts.summary, algorithms.length);
    assert.equal(counts.runs, runs);
    const csv = readFileSync(join(out, 'compare.csv'), 'utf8').trim().split('\n').slice(1);
    assert.equal(counts.failed, csv.filter((line) => line.split(',')[4] !== '1').length, 'failed runs marked');
  });

  await check("every link leads to an existing run report", async () => {
    const links = await tab.evaluate(() => [...document.querySelectorAll('a')].map((a) => a.getAttribute('href')));
    assert.ok(links.length >= runs * 2, `${links.length} links (a dot and a table row a run)`);
    for (const href of links) {
      assert.ok(!/^[a-z]+:/i.test(href), `${href}: relative`);
      const file = resolve(out, href);
      assert.ok(existsSync(file) && statSync(file).isFile(), `${href} resolves to ${file}`);
      assert.match(href, /^runs\/[^/]+\/[^/]+\/report\.html$/);
    }
    assert.equal(new Set(links).size, runs, 'one report a run');
  });

  await check('following a link opens that run\'s report', async () => {
    const href = await tab.locator('#runs a').first().getAttribute('href');
    await tab.locator('#runs a').first().click();
    await tab.waitForURL((u) => u.href.endsWith(href), { timeout: 10_000 });
    assert.equal(await tab.locator('#triflock-data').count(), 1, 'the report holds its data');
  });
  await tab.close();
}

finish();
