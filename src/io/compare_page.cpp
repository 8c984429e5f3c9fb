// compare.html (docs/compare.md, "compare.html"): one self-contained page, no network. The
// data (CompareData) sits in a JSON script element; the page's script draws one SVG chart a
// metric, a column an algorithm, a dot a run (a link to that run's report.html), the median as
// a bar, and the tables. Text from the data is only ever set as textContent.
#include <string>
#include <string_view>

#include "triflock/io/compare.hpp"
#include "triflock/io/report.hpp"

namespace triflock::io {

namespace {

constexpr std::string_view kHead = R"html(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>triflock compare</title>
<style>
  body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #1d232a; background: #fbfbfc; }
  h1 { font-size: 22px; margin: 0 0 4px; }
  h2 { font-size: 17px; margin: 28px 0 8px; }
  p.note { color: #555; margin: 4px 0 16px; max-width: 70em; }
  table { border-collapse: collapse; margin: 8px 0; }
  th, td { border: 1px solid #d5d9de; padding: 3px 8px; text-align: right; }
  td { white-space: nowrap; }
  th { background: #eef1f4; }
  td:first-child, th:first-child { text-align: left; }
  tr.failed td { background: #fdecec; }
  #charts { display: flex; flex-wrap: wrap; gap: 16px; }
  figure { margin: 0; background: #fff; border: 1px solid #d5d9de; border-radius: 6px; padding: 8px; }
  figcaption { font-weight: 600; margin-bottom: 4px; }
  figcaption span { font-weight: 400; color: #666; }
  svg text { font: 11px system-ui, sans-serif; fill: #333; }
  svg .axis { stroke: #9aa3ad; stroke-width: 1; }
  svg .grid { stroke: #e6e9ec; stroke-width: 1; }
  svg .median { stroke-width: 3; }
  svg circle.failed { fill: #fff; stroke-width: 1.5; }
  #fatal { color: #b00020; font-weight: 600; }
</style>
</head>
<body>
<h1>triflock compare</h1>
<p class="note" id="what"></p>
<p id="fatal" hidden></p>
<h2>By algorithm</h2>
<table id="summary"></table>
<p class="note">Success: every goal reached and no contact. Failed (errors): the runs that failed, of which
errors did not finish normally (no metrics; they count as failed and add no values). Medians over the runs
with metrics; time to goal over the runs whose team reached it.</p>
<h2>Charts</h2>
<p class="note">A column an algorithm, a dot a run (hollow: the run failed; click it for its report), the bar
the median (success: the share of runs that succeeded).</p>
<div id="charts"></div>
<h2>Runs</h2>
<table id="runs"></table>
)html";

constexpr std::string_view kTail = R"html(
<script>
(() => {
  'use strict';
  const NS = 'http://www.w3.org/2000/svg';
  const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];
  const el = (tag, attrs = {}, text) => {
    const e = tag.startsWith('svg:') ? document.createElementNS(NS, tag.slice(4)) : document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
    if (text !== undefined) e.textContent = String(text);
    return e;
  };
  const fmt = (v, digits) => (v === null || v === undefined ? '–' : Number(v).toFixed(digits));
  const DIGITS = { success: 2, contacts: 0, time_to_goal_s: 2, order: 3, safety: 3, union: 3, fitness: 3, messages: 0 };
  let data;
  try {
    data = JSON.parse(document.getElementById('triflock-compare-data').textContent);
  } catch (error) {
    const fatal = document.getElementById('fatal');
    fatal.textContent = 'the page holds no readable data: ' + error.message;
    fatal.hidden = false;
    return;
  }
  const algorithms = data.algorithms;
  const colour = (a) => COLOURS[algorithms.indexOf(a) % COLOURS.length];
  const scenarios = new Set(data.runs.map((r) => r.scenario));
  const count = (n, noun) => `${n} ${noun}${n === 1 ? '' : 's'}`;
  document.getElementById('what').textContent =
    `${count(scenarios.size, 'scenario')} × ${count(algorithms.length, 'algorithm')} (${algorithms.join(', ')}), ` +
    `${count(data.runs.length, 'run')}.`;

  // the summary table
  const summary = document.getElementById('summary');
  const head = el('tr');
  for (const h of ['algorithm', 'runs', 'success', 'failed (errors)', 'contacts UAV–obstacle / UAV–UAV (runs)',
    'time to goal (s), median', 'goal reached', 'order', 'safety', 'union', 'fitness', 'messages']) head.append(el('th', {}, h));
  summary.append(head);
  for (const s of data.summary) {
    const tr = el('tr', { 'data-algorithm': s.algorithm });
    const rate = s.runs > 0 ? ` (${(100 * s.succeeded / s.runs).toFixed(1)} %)` : '';
    for (const cell of [s.algorithm, s.runs, `${s.succeeded}${rate}`, `${s.runs - s.succeeded} (${s.errors})`,
      `${s.uav_obstacle} / ${s.uav_uav} (${s.runs_with_contacts})`, fmt(s.time_to_goal_s, 2), s.goal_reached,
      fmt(s.order, 3), fmt(s.safety, 3), fmt(s.union, 3), fmt(s.fitness, 3), s.messages === null ? '–' : String(s.messages)]) tr.append(el('td', {}, cell));
    if (s.succeeded < s.runs) tr.className = 'failed';
    summary.append(tr);
  }

  // one chart a metric
  const W = 110 * Math.max(2, algorithms.length) + 70, H = 240, L = 56, R = 12, T = 12, B = 34;
  const charts = [];
  const median = (values) => {
    if (values.length === 0) return null;
    const v = [...values].sort((a, b) => a - b), n = v.length;
    return n % 2 ? v[(n - 1) / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  };
  for (const metric of data.metrics) {
    const key = metric.key;
    const columns = algorithms.map((a) => {
      const runs = data.runs.filter((r) => r.algorithm === a);
      const known = runs.filter((r) => r.values[key] !== null && r.values[key] !== undefined);
      const values = known.map((r) => r.values[key]);
      const bar = key === 'success' ? (runs.length ? values.reduce((x, y) => x + y, 0) / runs.length : null) : median(values);
      return { algorithm: a, runs, known, bar };
    });
    const all = columns.flatMap((c) => c.known.map((r) => r.values[key]));
    let lo = Math.min(0, ...all), hi = Math.max(key === 'success' ? 1 : 0, ...all);
    if (['order', 'safety', 'union', 'fitness'].includes(key)) hi = Math.max(1, hi);
    if (hi === lo) hi = lo + 1;
    const y = (v) => T + (H - T - B) * (1 - (v - lo) / (hi - lo));
    const figure = el('figure', { 'data-metric': key });
    const caption = el('figcaption', {}, metric.title + ' ');
    caption.append(el('span', {}, `(${metric.unit})`));
    figure.append(caption);
    const svg = el('svg:svg', { class: 'chart', 'data-metric': key, width: W, height: H, viewBox: `0 0 ${W} ${H}` });
    // counts get whole-number ticks only
    const ticks = [lo, (lo + hi) / 2, hi].filter((v) => DIGITS[key] !== 0 || Number.isInteger(v));
    for (const v of ticks) {
      svg.append(el('svg:line', { class: 'grid', x1: L, x2: W - R, y1: y(v), y2: y(v) }));
      svg.append(el('svg:text', { x: L - 6, y: y(v) + 4, 'text-anchor': 'end' }, fmt(v, DIGITS[key] === 0 || Math.abs(hi - lo) >= 10 ? 0 : 2)));
    }
    svg.append(el('svg:line', { class: 'axis', x1: L, x2: L, y1: T, y2: H - B }));
    svg.append(el('svg:line', { class: 'axis', x1: L, x2: W - R, y1: H - B, y2: H - B }));
    const step = (W - L - R) / algorithms.length;
    const drawn = [];
    columns.forEach((c, i) => {
      const cx = L + step * (i + 0.5);
      const g = el('svg:g', { class: 'algorithm', 'data-algorithm': c.algorithm });
      const paint = colour(c.algorithm);
      if (key === 'success' && c.bar !== null) {
        g.append(el('svg:rect', { class: 'bar', x: cx - step * 0.3, width: step * 0.6, y: y(c.bar), height: Math.max(1, y(lo) - y(c.bar)),
          fill: paint, 'fill-opacity': 0.75 }));
        g.append(el('svg:text', { x: cx, y: y(c.bar) - 4, 'text-anchor': 'middle' }, `${Math.round(c.bar * c.runs.length)} / ${c.runs.length}`));
      } else {
        // the runs spread across the column in their order, so that equal values stay apart
        c.known.forEach((r, k) => {
          const dx = c.known.length > 1 ? (k / (c.known.length - 1) - 0.5) * step * 0.5 : 0;
          const dot = el('svg:circle', { class: r.success ? 'run' : 'run failed', cx: cx + dx, cy: y(r.values[key]), r: 4,
            fill: paint, stroke: paint, 'fill-opacity': 0.7 });
          dot.append(el('svg:title', {}, `${r.scenario}, seed ${r.seed}: ${fmt(r.values[key], DIGITS[key] ?? 3)}${r.success ? '' : ' (failed)'}`));
          if (r.report) {
            const link = el('svg:a', { href: r.report });
            link.append(dot);
            g.append(link);
          } else {
            g.append(dot);
          }
        });
        if (c.bar !== null) {
          g.append(el('svg:line', { class: 'median', x1: cx - step * 0.32, x2: cx + step * 0.32, y1: y(c.bar), y2: y(c.bar), stroke: paint }));
        }
      }
      const missing = c.runs.length - c.known.length;
      g.append(el('svg:text', { x: cx, y: H - B + 14, 'text-anchor': 'middle' }, c.algorithm));
      if (missing > 0) g.append(el('svg:text', { x: cx, y: H - B + 27, 'text-anchor': 'middle' }, `${missing} without a value`));
      svg.append(g);
      drawn.push({ algorithm: c.algorithm, runs: c.runs.length, values: c.known.length, bar: c.bar });
    });
    figure.append(svg);
    document.getElementById('charts').append(figure);
    charts.push({ metric: key, algorithms: drawn });
  }

  // every run, with a link to its report
  const runs = document.getElementById('runs');
  const runHead = el('tr');
  for (const h of ['scenario', 'algorithm', 'seed', 'exit', 'success', 'contacts', 'time to goal (s)', 'order', 'safety',
    'union', 'fitness', 'messages', 'report']) runHead.append(el('th', {}, h));
  runs.append(runHead);
  for (const r of data.runs) {
    const tr = el('tr', { 'data-algorithm': r.algorithm });
    if (!r.success) tr.className = 'failed';
    const v = r.values;
    for (const cell of [r.scenario, r.algorithm, r.seed, r.exit, r.success ? 'yes' : (r.error ? 'no (error)' : 'no'),
      fmt(v.contacts, 0), fmt(v.time_to_goal_s, 2), fmt(v.order, 3), fmt(v.safety, 3), fmt(v.union, 3),
      fmt(v.fitness, 3), fmt(v.messages, 0)]) tr.append(el('td', {}, cell));
    const td = el('td');
    if (r.report) td.append(el('a', { href: r.report }, 'report')); else td.textContent = '–';
    tr.append(td);
    runs.append(tr);
  }
  window.__triflockCompare = { ready: true, algorithms: [...algorithms], charts, runs: data.runs.length };
})();
</script>
</body>
</html>
)html";

}  // namespace

std::string CompareHtml(const nlohmann::ordered_json& data) {
  std::string page(kHead);
  page += R"(<script type="application/json" id="triflock-compare-data">)";
  page += EscapeJsonForScript(data.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
  page += "</script>";
  page += kTail;
  return page;
}

}  // namespace triflock::io
